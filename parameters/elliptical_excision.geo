// An elliptical (fusiform) full-thickness excision in a skin patch, for
// 'Mesh/Generator = file' in 3D (parameters/elliptical_excision_*.prm).
// Units: m.  The skin surface is z = 0; the dermis fills -td < z < 0 and
// the subcutis -(td + ts) < z < -td, over a 2X x 2Y patch.  The wound is an
// ellipse of axes 2a (along x) and 2b through both layers.  The mesh is
// structured: eight four-sided patches between the ellipse and the patch's
// edges, extruded through the layers, so that it is mirror-symmetric about
// x = 0 and y = 0 by construction.  Mesh it on its own with
//   gmsh -3 elliptical_excision_30x5.geo
//
// A file that includes this one may set, before the Include, any of:
//   a, b      semi-axes of the ellipse (15 mm, 2.5 mm: a 30 x 5 mm wound)
//   X, Y      half-length and half-width of the patch (40 mm, 30 mm)
//   td, ts    dermis and subcutis thickness (2 mm, 5 mm)
//   n_arc     nodes on each eighth of the ellipse (9)
//   n_rad     nodes from the ellipse to the patch's edge (9), graded by
//   grading   the ratio of neighbouring cell sizes outward (1.15)
//   nd, ns    element layers through the dermis and the subcutis (2, 2)
//
// Physical groups (the names the .prm uses):
//   surfaces  left face, right face (the wound's walls in the dermis,
//             y > 0 and y < 0), left deep face, right deep face (its walls
//             in the subcutis), top (the skin surface), bottom (the
//             subcutis' base), edges (the patch's four sides)
//   volumes   dermis, subcutis
If (!Exists(a))
  a = 0.015;
EndIf
If (!Exists(b))
  b = 0.0025;
EndIf
If (!Exists(X))
  X = 0.04;
EndIf
If (!Exists(Y))
  Y = 0.03;
EndIf
If (!Exists(td))
  td = 0.002;
EndIf
If (!Exists(ts))
  ts = 0.005;
EndIf
If (!Exists(n_arc))
  n_arc = 9;
EndIf
If (!Exists(n_rad))
  n_rad = 9;
EndIf
If (!Exists(grading))
  grading = 1.15;
EndIf
If (!Exists(nd))
  nd = 2;
EndIf
If (!Exists(ns))
  ns = 2;
EndIf

z0 = -(td + ts);
Point(1) = {0, 0, z0};
// the ellipse at the angles k 45 degrees (points 11..18) and the patch's
// boundary at the same positions (points 21..28): the sides' midpoints
// and the corners
For k In {0 : 7}
  t = k * Pi / 4;
  Point(11 + k) = {a * Cos(t), b * Sin(t), z0};
  sx = (k == 0 || k == 1 || k == 7) ? 1 : ((k == 2 || k == 6) ? 0 : -1);
  sy = (k == 1 || k == 2 || k == 3) ? 1 : ((k == 0 || k == 4) ? 0 : -1);
  Point(21 + k) = {sx * X, sy * Y, z0};
EndFor
For k In {0 : 7}
  k1 = (k + 1) % 8;
  Ellipse(11 + k) = {11 + k, 1, 11, 11 + k1};   // the ellipse's eighths
  Line(21 + k) = {21 + k, 21 + k1};            // the patch's boundary
  Line(31 + k) = {11 + k, 21 + k};             // outward
EndFor
For k In {0 : 7}
  k1 = (k + 1) % 8;
  Curve Loop(41 + k) = {11 + k, 31 + k1, -(21 + k), -(31 + k)};
  Plane Surface(41 + k) = {41 + k};
  Transfinite Curve{11 + k, 21 + k} = n_arc;
  Transfinite Curve{31 + k} = n_rad Using Progression grading;
  Transfinite Surface{41 + k};
  Recombine Surface{41 + k};
EndFor

deep[] = Extrude {0, 0, ts} { Surface{41 : 48}; Layers{ns}; Recombine; };
base[] = {};
For k In {0 : 7}
  base[] += deep[6 * k];
EndFor
skin[] = Extrude {0, 0, td} { Surface{base[]}; Layers{nd}; Recombine; };

e  = 1e-7;
subcutis[] = {};
dermis[] = {};
For k In {0 : 7}
  subcutis[] += deep[6 * k + 1];
  dermis[] += skin[6 * k + 1];
EndFor
Physical Volume("subcutis") = {subcutis[]};
Physical Volume("dermis") = {dermis[]};
Physical Surface("left face") =
  Surface In BoundingBox {-a - e, -e, -td - e, a + e, b + e, e};
Physical Surface("right face") =
  Surface In BoundingBox {-a - e, -b - e, -td - e, a + e, e, e};
Physical Surface("left deep face") =
  Surface In BoundingBox {-a - e, -e, z0 - e, a + e, b + e, -td + e};
Physical Surface("right deep face") =
  Surface In BoundingBox {-a - e, -b - e, z0 - e, a + e, e, -td + e};
Physical Surface("top") =
  Surface In BoundingBox {-X - e, -Y - e, -e, X + e, Y + e, e};
Physical Surface("bottom") =
  Surface In BoundingBox {-X - e, -Y - e, z0 - e, X + e, Y + e, z0 + e};
edges[] = Surface In BoundingBox {-X - e, -Y - e, z0 - e, -X + e, Y + e, e};
edges[] += Surface In BoundingBox {X - e, -Y - e, z0 - e, X + e, Y + e, e};
edges[] += Surface In BoundingBox {-X - e, -Y - e, z0 - e, X + e, -Y + e, e};
edges[] += Surface In BoundingBox {-X - e, Y - e, z0 - e, X + e, Y + e, e};
Physical Surface("edges") = {edges[]};
