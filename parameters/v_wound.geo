// V-wound tissue section for the 'gmsh' mesh route of the suture program.
// Units: m.  The program overrides every DefineConstant below from the
// Geometry and Mesh sections of its parameter file (through gmsh's onelab
// parameters "Suture/..."); the values here are the canonical scene, so the
// file also meshes on its own:  gmsh -2 v_wound.geo
//
// Physical curves = the program's boundary ids (see README):
//   1 bottom, 2 left side, 3 right side, 4 top left, 5 top right,
//   6 left flank, 7 right flank.  Every stitch site is a point of the flank
//   curves, hence a mesh vertex.
DefineConstant[
  L   = {0.10,   Name "Suture/L"},
  H   = {0.02,   Name "Suture/H"},
  d   = {0.015,  Name "Suture/d"},
  xc  = {0.05,   Name "Suture/xc"},
  wl  = {0.005,  Name "Suture/wl"},
  wr  = {0.005,  Name "Suture/wr"},
  n   = {10,     Name "Suture/n"},
  lcw = {0.0015, Name "Suture/lc_wound"},
  lcf = {0.005,  Name "Suture/lc_far"}
];

ya = H - d;
Point(1) = {0, 0, 0, lcf};
Point(2) = {L, 0, 0, lcf};
Point(3) = {L, H, 0, lcf};
Point(4) = {xc + wr, H, 0, lcw};
Point(5) = {xc - wl, H, 0, lcw};
Point(6) = {0, H, 0, lcf};
Point(7) = {xc, ya, 0, lcw};

// Stitch sites k = 1..n-1 on each flank (k = n are points 4 and 5).
For k In {1 : n - 1}
  y = ya + k * d / n;
  Point(100 + k) = {xc - wl * k / n, y, 0, lcw};
  Point(200 + k) = {xc + wr * k / n, y, 0, lcw};
EndFor

Line(1) = {1, 2};   // bottom
Line(2) = {2, 3};   // right side
Line(3) = {3, 4};   // top right
Line(4) = {5, 6};   // top left
Line(5) = {6, 1};   // left side

// Right flank from the top corner down to the apex, left flank from the
// apex up to its top corner: segments between consecutive stitch sites.
right[] = {};
left[]  = {};
For k In {n : 1 : -1}
  a = (k == n) ? 4 : 200 + k;
  b = (k == 1) ? 7 : 200 + k - 1;
  Line(1000 + k) = {a, b};
  right[] += {1000 + k};
EndFor
For k In {1 : n}
  a = (k == 1) ? 7 : 100 + k - 1;
  b = (k == n) ? 5 : 100 + k;
  Line(2000 + k) = {a, b};
  left[] += {2000 + k};
EndFor

Curve Loop(1) = {1, 2, 3, right[], left[], 4, 5};
Plane Surface(1) = {1};

Physical Curve("bottom", 1)      = {1};
Physical Curve("left side", 2)   = {5};
Physical Curve("right side", 3)  = {2};
Physical Curve("top left", 4)    = {4};
Physical Curve("top right", 5)   = {3};
Physical Curve("left flank", 6)  = {left[]};
Physical Curve("right flank", 7) = {right[]};
Physical Surface("tissue", 1)    = {1};

// All-quadrilateral mesh: recombine, then split every element into quads.
Mesh.Algorithm = 6;  // Frontal-Delaunay (8 crashes gmsh 4.8.4)
Mesh.RecombineAll = 1;
Mesh.RecombinationAlgorithm = 1;
Mesh.SubdivisionAlgorithm = 1;
Mesh.ElementOrder = 1;
