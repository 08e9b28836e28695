// A 3D scene meshed with tetrahedra: a box of gmsh's default volume mesh.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, -0.01, 0.02, 0.02, 0.01};
Physical Surface("all") = {1, 2, 3, 4, 5, 6};
Physical Volume("tissue") = {1};
Mesh.MeshSizeMax = 0.01;
