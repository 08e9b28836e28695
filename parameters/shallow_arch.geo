// A clamped shallow arch, the snap-through benchmark of
// parameters/shallow_arch.prm.  Units: m.  Span L = 100 mm between its
// clamped ends, thickness h = 1 mm, centre line
//   y(x) = e/2 (1 - cos(2 pi x / L)),   e = 5.5 h / sqrt(12) = 1.5877 mm,
// the shape of its first clamped mode, so that the arch's rise is 5.5
// radii of gyration of its section.  The faces are y(x) -/+ h/2.
//
// The mesh is nx columns of ny cells: column i lies between x_i = i L / nx
// and x_i+1, its vertices on the two faces and vertical lines between
// them, so that every vertex lies on the arch (the mapping is bilinear).
// A file that includes this one may set nx (100) and ny (2) first.
//
// Physical groups: curves 'left end' (x = 0), 'right end' (x = L), 'top',
// 'bottom'; surface 'arch'.
If (!Exists(nx))
  nx = 100;
EndIf
If (!Exists(ny))
  ny = 2;
EndIf
L = 0.1;
h = 1e-3;
e = 5.5 * h / Sqrt(12);
For i In {0 : nx}
  x = i * L / nx;
  y = 0.5 * e * (1 - Cos(2 * Pi * x / L));
  Point(1 + i) = {x, y - 0.5 * h, 0};
  Point(1 + nx + 1 + i) = {x, y + 0.5 * h, 0};
EndFor
// vertical lines 1 .. nx+1, bottom lines, top lines
For i In {0 : nx}
  Line(1 + i) = {1 + i, 1 + nx + 1 + i};
  Transfinite Curve {1 + i} = ny + 1;
EndFor
bottom[] = {};
top[] = {};
For i In {0 : nx - 1}
  Line(1000 + i) = {1 + i, 2 + i};
  Line(2000 + i) = {1 + nx + 1 + i, 2 + nx + 1 + i};
  Transfinite Curve {1000 + i, 2000 + i} = 2;
  Curve Loop(1 + i) = {1000 + i, 2 + i, -(2000 + i), -(1 + i)};
  Plane Surface(1 + i) = {1 + i};
  Transfinite Surface {1 + i};
  Recombine Surface {1 + i};
  bottom[] += {1000 + i};
  top[] += {2000 + i};
EndFor
Physical Curve("left end") = {1};
Physical Curve("right end") = {1 + nx};
Physical Curve("bottom") = {bottom[]};
Physical Curve("top") = {top[]};
Physical Surface("arch") = {1 : nx};
