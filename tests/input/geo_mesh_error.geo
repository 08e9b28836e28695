// A quadrilateral mesh gmsh cannot make: two lines embedded in the square
// from its top edge's midpoint, recombined by the Blossom algorithm
lc = 0.1;
Point(1) = {0, 0, 0, lc};
Point(2) = {1, 0, 0, lc};
Point(3) = {1, 1, 0, lc};
Point(4) = {0, 1, 0, lc};
Point(5) = {0.5, 1, 0, lc};
Point(6) = {0.6, 0.8, 0, lc};
Point(7) = {0.4, 0.8, 0, lc};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 5};
Line(4) = {5, 4};
Line(5) = {4, 1};
Line(6) = {5, 6};
Line(7) = {5, 7};
Curve Loop(1) = {1, 2, 3, 4, 5};
Plane Surface(1) = {1};
Line{6, 7} In Surface{1};
Physical Curve("bottom") = {1};
Physical Curve("top") = {3, 4};
Physical Surface("tissue") = {1};
Mesh.Algorithm = 6;
Mesh.RecombineAll = 1;
Mesh.RecombinationAlgorithm = 1;
Mesh.SubdivisionAlgorithm = 1;
