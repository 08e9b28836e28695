// A skin tensile strip (scenes/skin_strip_goh), 10 mm long (x), 5 mm wide (y), 2 mm thick (z), one
// hexahedron: under uniaxial tension the state is homogeneous, which the
// element holds exactly.
L = 0.010;
W = 0.005;
T = 0.002;
Point(1) = {0, 0, 0};
Point(2) = {L, 0, 0};
Point(3) = {L, W, 0};
Point(4) = {0, W, 0};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Transfinite Curve{1, 2, 3, 4} = 2;
Transfinite Surface{1};
Recombine Surface{1};
strip[] = Extrude {0, 0, T} { Surface{1}; Layers{1}; Recombine; };
Physical Surface("z0") = {1};
Physical Surface("z1") = {strip[0]};
Physical Surface("y0") = {strip[2]};
Physical Surface("x1") = {strip[3]};
Physical Surface("y1") = {strip[4]};
Physical Surface("x0") = {strip[5]};
Physical Volume("dermis") = {strip[1]};
