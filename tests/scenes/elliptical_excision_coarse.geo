// The 30 x 5 mm elliptical excision of parameters/elliptical_excision.geo
// on a coarse mesh for the scene test (scenes/elliptical_excision): five
// nodes per eighth of the ellipse and outward, one element layer through
// each of dermis and subcutis (256 hexahedra).
n_arc = 5;
n_rad = 5;
grading = 1.3;
nd = 1;
ns = 1;
Include "../../parameters/elliptical_excision.geo";
