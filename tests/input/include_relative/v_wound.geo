// The decoy: not a geometry gmsh can mesh.
Point(1) = {
