# The U-shaped wound of parameters/u_wound.geo with its first three stitches
# on the floor's arc (sites at 1/7, 2/7 and 3/7 of each face's arc length
# from the floor's lowest point: the first two on the arc, the third at its
# end), 0.5 mm bites, four increments each, neo-Hookean E = 1 MPa, nu = 0.4,
# Q2, without contact: the floor between the stitches folds, and at 57% of
# the third stitch the tangent becomes indefinite near the lowest point
# (a limit point of the load path).  Used by scenes/u_floor_stabilized and
# by scenes/u_floor_unstabilized (failure/u_floor_unstabilized.prm).
subsection Mesh
  set Generator = file
  set Mesh file = ../../parameters/u_wound.geo
end
subsection Scene
  set Left wound face  = left face
  set Right wound face = right face
  set Supports         = bottom: fixed; left side: x; right side: x
end
subsection Finite element
  set Polynomial degree = 2
end
subsection Material
  set Constitutive law = neo_hookean
  set Young's modulus  = 1e6
  set Poisson's ratio  = 0.4
end
subsection Stitches
  set Number of sites       = 3
  set Stitches inserted     = 3
  set Increments per stitch = 4
  set Bite width            = 0.0005
  set Site fractions        = 0.142857142857, 0.285714285714, 0.428571428571
end
