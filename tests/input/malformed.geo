// not a gmsh geometry: a syntax error on the first line
Point(1) = {0, 0, 0
