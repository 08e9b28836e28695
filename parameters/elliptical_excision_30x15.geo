// The 30 x 15 mm elliptical excision (Capek et al. 2012's widest wound) of
// parameters/elliptical_excision.geo.
b = 0.0075;
Include "elliptical_excision.geo";
