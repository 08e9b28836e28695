// The quarter ring of quarter_ring.geo in 16 x 2 quadrilaterals, for the
// large-strain pressure test under refinement (scenes/pressure_ring_large).
n_arc = 16;
n_wall = 2;
Include "quarter_ring.geo";
