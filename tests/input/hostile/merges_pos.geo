// The V-wound's geometry merging a post-processing view, which gmsh parses
// as a script.
Include "../../../parameters/v_wound.geo";
Merge "script.pos";
