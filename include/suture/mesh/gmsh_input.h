#ifndef suture_mesh_gmsh_input_h
#define suture_mesh_gmsh_input_h

#include <filesystem>
#include <string>

/**
 * What gmsh may read: every file it would parse is screened first (a .geo
 * is a program).  Both functions throw InputError whose message begins
 * with @p who ("parameter 'entry' = value").
 */
namespace Suture
{
  /**
   * Refuse a file that gmsh opens or merges, @p file: a .msh must be a mesh
   * file by its contents; a CAD file is read as CAD; every other file is a
   * script and checked as one (check_gmsh_script()).
   */
  void
  check_gmsh_input(const std::filesystem::path &file,
                   const std::string           &who,
                   unsigned int                 depth = 0);

  /**
   * Refuse a gmsh script @p file that uses a command reaching outside the
   * mesh, or that includes a file other than by a literal name; the files
   * it includes (scripts, whatever their names) and merges are checked
   * too, @p depth counting the levels of inclusion.
   */
  void
  check_gmsh_script(const std::filesystem::path &file,
                    const std::string           &who,
                    unsigned int                 depth = 0);
} // namespace Suture

#endif
