// A U-shaped wound in a 10 cm x 2 cm tissue section: vertical flanks from
// the top surface down into a semicircular floor (radius = half the
// opening), an ordinary file of the 'Mesh/Generator = file' route.  Units:
// m.  Mesh it on its own with:  gmsh -2 u_wound.geo
//
// Physical curves (the names u_wound.prm refers to): bottom, left side,
// right side, top, left face, right face.  Each face runs from the floor's
// lowest point up to its top corner: the stitches are placed along them at
// fractions of their arc length, measured from that point.
L   = 0.10;    // section length
H   = 0.02;    // section height
d   = 0.015;   // wound depth
w   = 0.01;    // opening width
xc  = 0.05;    // wound centre
lcw = 0.001;   // element size at the wound
lcf = 0.005;   // element size far from it

r  = w / 2;
yc = H - d + r;   // centre of the floor's arc
Point(1) = {0, 0, 0, lcf};
Point(2) = {L, 0, 0, lcf};
Point(3) = {L, H, 0, lcf};
Point(4) = {xc + r, H, 0, lcw};
Point(5) = {xc + r, yc, 0, lcw};
Point(6) = {xc, H - d, 0, lcw};
Point(7) = {xc - r, yc, 0, lcw};
Point(8) = {xc - r, H, 0, lcw};
Point(9) = {0, H, 0, lcf};
Point(10) = {xc, yc, 0, lcw};   // the arc's centre

Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 5};
Circle(5) = {5, 10, 6};
Circle(6) = {6, 10, 7};
Line(7) = {7, 8};
Line(8) = {8, 9};
Line(9) = {9, 1};

Curve Loop(1) = {1, 2, 3, 4, 5, 6, 7, 8, 9};
Plane Surface(1) = {1};

Physical Curve("bottom")     = {1};
Physical Curve("right side") = {2};
Physical Curve("left side")  = {9};
Physical Curve("top")        = {3, 8};
Physical Curve("right face") = {4, 5};
Physical Curve("left face")  = {6, 7};
Physical Surface("tissue")   = {1};

// All quadrilaterals: recombine the triangles, then split every element.
Mesh.Algorithm = 6;
Mesh.RecombineAll = 1;
Mesh.RecombinationAlgorithm = 1;
Mesh.SubdivisionAlgorithm = 1;
Mesh.ElementOrder = 1;
