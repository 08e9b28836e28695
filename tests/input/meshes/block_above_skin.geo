// A 3D tissue block with a wound whose skin surface is z = 5 mm and whose
// base is z = 0 (issue #41): tissue above z = 0, against the convention
// that the skin surface is z = 0 with the tissue below it.
Point(1) = {0, 0, 0};
Point(2) = {0.01, 0, 0};
Point(3) = {0.01, 0.01, 0};
Point(4) = {0, 0.01, 0};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Transfinite Curve{1 : 4} = 3;
Transfinite Surface{1};
Recombine Surface{1};
out[] = Extrude {0, 0, 0.005} { Surface{1}; Layers{2}; Recombine; };
Physical Surface("bottom") = {1};
Physical Surface("left flank") = {out[5]};
Physical Surface("right flank") = {out[3]};
Physical Volume("tissue") = {out[1]};
