// parameters/shallow_arch.geo as shipped (scenes/shallow_arch).
Include "../../parameters/shallow_arch.geo";
