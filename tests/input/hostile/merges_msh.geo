// The V-wound's geometry with a script hidden in a .msh it merges.
Include "../../../parameters/v_wound.geo";
Merge "script.msh";
