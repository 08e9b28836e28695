// A 100 mm x 20 mm section meshed at 10 um (issue #41): about 2e7 cells,
// which the program refuses from its curves' mesh before gmsh meshes the
// surface (minutes of meshing otherwise).
lc = 1e-5;
Point(1) = {0, 0, 0, lc};
Point(2) = {0.1, 0, 0, lc};
Point(3) = {0.1, 0.02, 0, lc};
Point(4) = {0, 0.02, 0, lc};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Recombine Surface{1};
Physical Curve("bottom") = {1};
Physical Surface("tissue") = {1};
