// The V-wound's geometry with a script hidden in a .msh it includes.
Include "../../../parameters/v_wound.geo";
Include "script.msh";
