#ifndef suture_gmsh_error_h
#define suture_gmsh_error_h

#include <string>

namespace Suture
{
  /**
   * After a gmsh call threw: gmsh's own reason (empty if it gives none),
   * with gmsh finalised.  For the messages of the two gmsh meshers
   * (source/gmsh_mesh.cc, source/graded_mesh.cc).
   */
  std::string
  finalize_gmsh_after_error();
} // namespace Suture

#endif
