#ifndef suture_mesh_mesh_parameters_h
#define suture_mesh_mesh_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <suture/input/input_error.h>
#include <suture/mesh/geometry_parameters.h>

#include <string>

/**
 * The Mesh section: which mesher, its resolution, and the size a run may reach.
 */
namespace Suture
{
  namespace Parameters
  {
    struct AllParameters;

    /** Which mesher builds the coarse quadrilateral mesh. */
    enum class MeshGenerator
    {
      builtin,
      graded,
      gmsh,
      /** a mesh of one's own scene: a gmsh .msh or .geo with named groups */
      file
    };

    /** Mesh of the V-wound: structured mapped blocks, a graded unstructured
     * mesh, or a gmsh .geo file. */
    struct Mesh
    {
      MeshGenerator generator;
      unsigned int  elements_along_flank;
      unsigned int  elements_below_apex;
      unsigned int  elements_along_half_length;
      double        grading;
      std::string   gmsh_file;
      /** Generator = file: the .msh or .geo */
      std::string mesh_file;
      double      gmsh_size_at_wound;
      double      gmsh_size_far;
      /** graded: edge lengths [m] and their growth with distance */
      double       graded_size_at_flank;
      double       graded_size_at_bite_ends;
      double       graded_size_at_apex;
      double       graded_size_far;
      double       graded_growth;
      unsigned int elements_along_wound_length;
      unsigned int global_refinements;
      /** the largest problem a run may set up (its DoFs) */
      double max_dofs;

      /** What the parameters will build, estimated before anything is. */
      struct SizeEstimate
      {
        double cells, dofs;
        /** bytes: a rough per-DoF figure for the direct solvers */
        double bytes;
        /** MemAvailable of this machine [bytes], 0 if unknown */
        double available;
        /** "N cells, M DoFs, about X GB (... available)" */
        std::string
        describe() const;
      };
      /** @p coarse_cells: the cells of a mesh file (Generator = file), 0
       * before it is read. */
      SizeEstimate
      estimate_size(const AllParameters &all,
                    const double         coarse_cells = 0) const;
      /** Throws InputError when the mesh would exceed 'Max DoFs' or the
       * memory available (for Generator = file once its @p coarse_cells
       * are known, or @p estimated from a script before gmsh meshes it). */
      void
      check_size(const AllParameters &all,
                 const double         coarse_cells,
                 const bool           estimated = false) const;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
      /** Check this section's entries, given the few values of other
       * sections they depend on; throws InputError naming the entry, the
       * value and what is allowed. */
      void
      validate(const Geometry    &geometry,
               const unsigned int n_sites,
               const std::string &input_directory) const;
    };
  } // namespace Parameters
} // namespace Suture

#endif
