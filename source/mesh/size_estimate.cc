#include <suture/input/parameter_checks.h>
#include <suture/input/parameters.h>
#include <suture/mesh/mesh_parameters.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>

/*
 * What a parameter set will build, estimated before anything is: the
 * cells, DoFs and memory of the mesh the Mesh section describes, from the
 * geometry, the degree and the stitches.  Kept apart from the section's
 * declare/parse/validate because it reads other sections.
 */
namespace Suture
{
  namespace Parameters
  {
    Mesh::SizeEstimate
    Mesh::estimate_size(const AllParameters &all,
                        const double         coarse_cells) const
    {
      const unsigned int dim = all.geometry.dimension;
      const double       p   = all.finite_element.polynomial_degree;
      double             cells;
      if (generator == MeshGenerator::builtin)
        {
          // the builtin blocks: 2 nx columns by (below apex + flank rows),
          // the flank rows with up to two more per bite
          const double rows =
            elements_along_flank +
            (all.stitches.bite_width > 0 ? 2.0 * all.stitches.n_sites : 0.0);
          cells =
            2.0 * elements_along_half_length * (elements_below_apex + rows);
        }
      else if (generator == MeshGenerator::graded)
        {
          // Cells of edge h(r) = h_0 + growth r cover an area h^2 each:
          // the far field at h_far, a band along each flank out to where h
          // reaches h_far (int dr / h^2 per unit length), and a half disc
          // around each bite end and the apex out to where its size
          // reaches the flank's (int pi r dr / h^2).
          const Geometry &geo = all.geometry;
          const double    g   = graded_growth;
          const double    flank =
            std::hypot(geo.left_half_width(), geo.notch_depth) +
            std::hypot(geo.right_half_width(), geo.notch_depth);
          const double n_ends = 2.0 * all.stitches.n_sites *
                                (all.stitches.bite_width > 0 ? 2.0 : 1.0);
          const double hf = graded_size_far, hw = graded_size_at_flank;
          const auto   point_cells = [&](const double h0) {
            return M_PI / (g * g) * (std::log(hw / h0) + h0 / hw - 1.0);
          };
          cells = geo.length * geo.height / (hf * hf) +
                  flank / g * (1.0 / hw - 1.0 / hf) +
                  n_ends * point_cells(graded_size_at_bite_ends) +
                  point_cells(graded_size_at_apex);
        }
      else if (generator == MeshGenerator::file)
        // known once the file is read
        cells = coarse_cells;
      else
        {
          // gmsh: the section's area over the square of the size at the
          // wound (its quadrilaterals split triangles: about that many)
          const double size = gmsh_size_at_wound;
          cells =
            std::max(1.0,
                     all.geometry.length * all.geometry.height / (size * size));
        }
      if (dim == 3 && generator != MeshGenerator::file)
        cells *= elements_along_wound_length;
      if (all.geometry.domain == Domain::left_half)
        cells /= 2;
      cells *= std::pow(2.0, dim * global_refinements);
      SizeEstimate e;
      e.cells = cells;
      e.dofs  = dim * cells * std::pow(p, dim);
      // direct solvers' factors: ~8 kB per DoF in 2D, ~40 kB in 3D
      e.bytes     = e.dofs * (dim == 2 ? 8e3 : 4e4);
      e.available = 0;
      std::ifstream meminfo("/proc/meminfo");
      for (std::string line; std::getline(meminfo, line);)
        if (line.rfind("MemAvailable:", 0) == 0)
          e.available = 1024.0 * std::stod(line.substr(13));
      return e;
    }

    std::string
    Mesh::SizeEstimate::describe() const
    {
      std::ostringstream s;
      if (cells == 0)
        return "known once the mesh file is read";
      s << std::setprecision(3) << "about " << cells << " cells, " << dofs
        << " DoFs and " << bytes / 1e9 << " GB";
      if (available > 0)
        s << " (" << available / 1e9 << " GB available)";
      return s.str();
    }

    void
    Mesh::check_size(const AllParameters &all,
                     const double         coarse_cells,
                     const bool           estimated) const
    {
      const SizeEstimate size = estimate_size(all, coarse_cells);
      // the entries that set the size, with their values
      std::string entries =
        generator == MeshGenerator::builtin ?
          "'Mesh/Elements along flank' = " + to_string(elements_along_flank) +
            ", 'Elements below apex' = " + to_string(elements_below_apex) +
            ", 'Elements along half-length' = " +
            to_string(elements_along_half_length) :
        generator == MeshGenerator::graded ?
          "'Mesh/Graded size at flank' = " + to_string(graded_size_at_flank) +
            ", 'Graded size at bite ends' = " +
            to_string(graded_size_at_bite_ends) +
            ", 'Graded size at apex' = " + to_string(graded_size_at_apex) +
            ", 'Graded size far' = " + to_string(graded_size_far) +
            ", 'Graded growth' = " + to_string(graded_growth) :
        generator == MeshGenerator::gmsh ?
          "'Mesh/Gmsh size at wound' = " + to_string(gmsh_size_at_wound) +
            ", 'Gmsh size far' = " + to_string(gmsh_size_far) :
          "'Mesh/Mesh file' = " + mesh_file + " (" +
            (estimated ? "about " + to_string(std::round(coarse_cells)) +
                           " cells, estimated from its curves' mesh before "
                           "gmsh meshes it" :
                         to_string(coarse_cells) + " cells") +
            ")";
      entries += ", 'Global refinements' = " + to_string(global_refinements) +
                 ", 'Finite element/Polynomial degree' = " +
                 to_string(all.finite_element.polynomial_degree);
      if (size.dofs > max_dofs)
        throw InputError("the mesh of " + entries + " would have " +
                         size.describe() +
                         ", beyond 'Mesh/Max DoFs' = " + to_string(max_dofs) +
                         "; use fewer refinements or elements (or raise "
                         "'Max DoFs' on a machine that holds it)");
      if (size.available > 0 && size.bytes > size.available)
        throw InputError("the mesh of " + entries + " would have " +
                         size.describe() +
                         ": more memory than this machine has available; "
                         "use fewer refinements or elements");
    }
  } // namespace Parameters
} // namespace Suture
