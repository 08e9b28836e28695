// The 30 x 5 mm elliptical excision (Capek et al. 2012's narrowest wound)
// of parameters/elliptical_excision.geo.
b = 0.0025;
Include "elliptical_excision.geo";
