#ifndef suture_mesh_gmsh_session_h
#define suture_mesh_gmsh_session_h

#include <string>

namespace Suture
{
  /**
   * A fresh gmsh (quiet), as every mesher that uses it needs: a gmsh that
   * runs is finalised first, so that no option, script variable or model
   * of an earlier mesh carries over.  A file scene with curved faces keeps
   * its gmsh running after it is read, because refinement asks its model
   * where new points on those faces lie (cad_manifold.h); the next mesh
   * made with gmsh ends that model: one such scene at a time.
   */
  void
  start_gmsh();

  /** gmsh finalised, if it runs (a mesher done with it). */
  void
  stop_gmsh();

  /**
   * After a gmsh call threw: gmsh's own reason (empty if it gives none),
   * with gmsh finalised (the program is about to refuse its input).  For
   * the messages of the gmsh meshers (source/mesh/gmsh_mesh.cc,
   * source/mesh/graded_mesh.cc).
   */
  std::string
  finalize_gmsh_after_error();
} // namespace Suture

#endif
