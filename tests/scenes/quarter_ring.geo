// A quarter of a thick ring, inner radius a = 5 mm, outer b = 10 mm, in
// 64 x 8 quadrilaterals (the arcs as polygons of 64 chords: a radius off
// by at most 1.5e-4 of itself), for the pressure tests
// (scenes/pressure_ring*): 'inner' and 'outer' faces, 'x axis' and
// 'y axis' symmetry lines.  A file that includes this one may set the
// counts along the arcs (n_arc) and through the wall (n_wall) first.
a = 0.005;
b = 0.01;
If (!Exists(n_arc))
  n_arc = 64;
EndIf
If (!Exists(n_wall))
  n_wall = 8;
EndIf
Point(1) = {0, 0, 0};
Point(2) = {a, 0, 0};
Point(3) = {b, 0, 0};
Point(4) = {0, b, 0};
Point(5) = {0, a, 0};
Line(1) = {2, 3};
Circle(2) = {3, 1, 4};
Line(3) = {4, 5};
Circle(4) = {5, 1, 2};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Transfinite Curve{1, 3} = n_wall + 1;
Transfinite Curve{2, 4} = n_arc + 1;
Transfinite Surface{1};
Recombine Surface{1};
Physical Curve("x axis") = {1};
Physical Curve("outer") = {2};
Physical Curve("y axis") = {3};
Physical Curve("inner") = {4};
Physical Surface("tissue") = {1};
