#ifndef suture_gmsh_session_h
#define suture_gmsh_session_h

#include <string>

namespace Suture
{
  /**
   * gmsh, initialised once for the rest of the program (quiet): the models
   * of a file scene stay loaded, because refinement asks them where the
   * new points of curved faces lie (cad_manifold.h).  Every mesher that
   * uses gmsh starts it through this; none finalises it but the error
   * path below.
   */
  void
  start_gmsh();

  /**
   * After a gmsh call threw: gmsh's own reason (empty if it gives none),
   * with gmsh finalised (the program is about to refuse its input).  For
   * the messages of the gmsh meshers (source/gmsh_mesh.cc,
   * source/graded_mesh.cc).
   */
  std::string
  finalize_gmsh_after_error();
} // namespace Suture

#endif
