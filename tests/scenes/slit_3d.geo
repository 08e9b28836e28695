// A slit through the whole thickness of a 22 mm x 10 mm x 4 mm slab: two
// blocks of 10 mm x 10 mm, 2 mm apart, each of 5 x 5 x 2 hexahedra.  The
// skin surface is z = 0 and the base z = -4 mm; the slit's walls
// (x = 10 mm and x = 12 mm) run from the base to the skin surface, so a
// suture's ties through the depth reach the base's nodes.
W = 0.01;
G = 0.002;
H = 0.01;
T = 0.004;
Point(1) = {0, 0, -T};
Point(2) = {W, 0, -T};
Point(3) = {W, H, -T};
Point(4) = {0, H, -T};
Point(5) = {W + G, 0, -T};
Point(6) = {2 * W + G, 0, -T};
Point(7) = {2 * W + G, H, -T};
Point(8) = {W + G, H, -T};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Line(5) = {5, 6};
Line(6) = {6, 7};
Line(7) = {7, 8};
Line(8) = {8, 5};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Curve Loop(2) = {5, 6, 7, 8};
Plane Surface(2) = {2};
Transfinite Curve{1 : 8} = 6;
Transfinite Surface{1, 2};
Recombine Surface{1, 2};
blocks[] = Extrude {0, 0, T} { Surface{1, 2}; Layers{2}; Recombine; };
e = 1e-7;
L = 2 * W + G;
Physical Volume("tissue") = {blocks[1], blocks[7]};
Physical Surface("bottom") = Surface In BoundingBox {-e, -e, -T - e, L + e, H + e, -T + e};
Physical Surface("top") = Surface In BoundingBox {-e, -e, -e, L + e, H + e, e};
Physical Surface("front") = Surface In BoundingBox {-e, -e, -T - e, L + e, e, e};
Physical Surface("left side") = Surface In BoundingBox {-e, -e, -T - e, e, H + e, e};
Physical Surface("right side") = Surface In BoundingBox {L - e, -e, -T - e, L + e, H + e, e};
Physical Surface("left wall") = Surface In BoundingBox {W - e, -e, -T - e, W + e, H + e, e};
Physical Surface("right wall") = Surface In BoundingBox {W + G - e, -e, -T - e, W + G + e, H + e, e};
