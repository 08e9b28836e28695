// The V-wound's geometry, by the file that includes it.
Include "../../../../parameters/v_wound.geo";
