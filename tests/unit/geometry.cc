// Geometry and meshes of the V-wound, checked against the exact geometry:
//  - area (2D) / volume (3D) = sum of cell measures equals L H - (w_l + w_r)
//    d / 2 (times the wound length) to 1e-12 relative,
//  - the length of every boundary id equals its exact length,
//  - no boundary face is left without an id,
//  - every stitch site is a vertex of a face of its flank's boundary id,
//    once per flank in 2D (once per z layer in 3D),
// on the built-in mesh at three refinement levels, for the canonical V, a
// non-symmetric off-centre V given by flank angles and another site count,
// and the gmsh route for both (which must agree with the built-in route).
// The graded mesh, for both V's with 0.5 mm bites, at two levels, besides:
//  - a vertex at both ends of every bite on both flanks, at the heights
//    the ties end at (VWound::half_bite_height),
//  - the flank faces at every bite end no longer than 1.5 x 'Graded size at
//    bite ends' (the grading reaches the singular points),
//  - aspect ratio <= 4 away from the wound (2 mm from the flanks), no
//    sliver anywhere (angles within 20 .. 170 degrees),
//  - the symmetric V's mesh is mirror-symmetric (mirror_symmetry_defect),
//  - the cell count within a factor 2 of Mesh::estimate_size().
// The printed numbers are the exact values; the checks print "yes".

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/vector.h>

#include <suture/input/parameters.h>
#include <suture/mesh/geometry.h>
#include <suture/stitches/stitches.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>

using namespace dealii;
using namespace Suture;

namespace
{
  Parameters::AllParameters
  parameters_from(const std::string &text)
  {
    ParameterHandler prm;
    Parameters::AllParameters::declare_parameters(prm);
    prm.parse_input_from_string(text);
    Parameters::AllParameters p;
    p.parse_parameters(prm);
    p.input_directory = SOURCE_DIR "/../../parameters";
    p.validate();
    return p;
  }

  const char *
  yes(const bool b)
  {
    return b ? "yes" : "NO";
  }

  template <int dim>
  std::map<types::boundary_id, double>
  boundary_measures(const Triangulation<dim> &tria, unsigned int &n_unset)
  {
    std::map<types::boundary_id, double> m;
    n_unset = 0;
    for (const auto &cell : tria.active_cell_iterators())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary())
          {
            m[face->boundary_id()] += face->measure();
            if (face->boundary_id() == 0 ||
                face->boundary_id() >= BoundaryIds::n_ids)
              ++n_unset;
          }
    return m;
  }

  template <int dim>
  double
  measure(const Triangulation<dim> &tria)
  {
    double v = 0;
    for (const auto &cell : tria.active_cell_iterators())
      v += cell->measure();
    return v;
  }

  /** Checks of one mesh; returns the boundary measures for comparisons. */
  template <int dim>
  std::map<types::boundary_id, double>
  check(const std::string &label, const Parameters::AllParameters &p)
  {
    Triangulation<dim> tria;
    make_mesh(p, tria);
    const VWound g(p.geometry, p.stitches.n_sites);
    const double extent = dim == 3 ? g.wound_length : 1.0;

    const double exact_area = g.area() * extent;
    const double area_error = std::abs(measure(tria) - exact_area) / exact_area;

    unsigned int n_unset       = 0;
    const auto   bm            = boundary_measures(tria, n_unset);
    double       max_len_error = 0;
    for (types::boundary_id id = BoundaryIds::bottom;
         id <= BoundaryIds::right_flank;
         ++id)
      {
        const double exact = g.boundary_length(id) * extent;
        const auto   it    = bm.find(id);
        const double got   = it == bm.end() ? 0.0 : it->second;
        max_len_error = std::max(max_len_error, std::abs(got - exact) / exact);
      }

    const std::vector<StitchSite> sites = locate_stitch_sites(tria, g.faces());
    const unsigned int            per_site =
      dim == 3 ? p.mesh.elements_along_wound_length + 1 : 1;
    bool sites_ok = sites.size() == g.n_sites;
    for (const StitchSite &s : sites)
      sites_ok = sites_ok && s.left_vertices.size() == per_site &&
                 s.right_vertices.size() == per_site &&
                 s.left_vertices != s.right_vertices;

    std::cout << label << " (" << dim << "D, "
              << (p.mesh.generator == Parameters::MeshGenerator::builtin ?
                    "builtin" :
                  p.mesh.generator == Parameters::MeshGenerator::graded ?
                    "graded" :
                    "gmsh")
              << ", refinements " << p.mesh.global_refinements
              << "): exact measure " << std::setprecision(10) << exact_area
              << "\n  measure matches to 1e-12: " << yes(area_error < 1e-12)
              << "\n  boundary lengths match to 1e-12: "
              << yes(max_len_error < 1e-12)
              << "\n  boundary faces without id: " << n_unset
              << "\n  stitch sites that are flank vertices: " << sites.size()
              << " of " << g.n_sites << ", " << per_site
              << " vertex(es) per flank: " << yes(sites_ok) << std::endl;
    return bm;
  }

  const std::string canonical = "";

  const std::string nonsymmetric = R"(
subsection Geometry
  set Length            = 0.12
  set Height            = 0.025
  set Notch depth       = 0.012
  set Wound centre      = 0.045
  set Flank definition  = angles
  set Left flank angle  = 10
  set Right flank angle = 30
end
subsection Stitches
  set Number of sites   = 6
  set Stitches inserted = 4
end
subsection Mesh
  set Elements along flank       = 12
  set Elements along half-length = 9
  set Grading toward wound       = 2.5
end
)";

  /** The graded mesh's own properties; see the top of the file. */
  void
  check_graded(const std::string &label, const Parameters::AllParameters &p)
  {
    Triangulation<2> tria;
    make_mesh(p, tria);
    const VWound g(p.geometry, p.stitches.n_sites);
    const double tol   = 1e-9 * g.length;
    const double reach = g.half_bite_height(p.stitches.bite_width);
    const double h_end = p.mesh.graded_size_at_bite_ends /
                         std::pow(2.0, p.mesh.global_refinements);
    // the flank faces touching each point of a flank
    std::map<std::pair<int, long>, double> longest;
    const auto                             key = [&](const Point<2> &x) {
      return std::make_pair(x[0] < g.centre ? 0 : 1, std::lround(x[1] / tol));
    };
    for (const auto &cell : tria.active_cell_iterators())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary() &&
            (face->boundary_id() == BoundaryIds::left_flank ||
             face->boundary_id() == BoundaryIds::right_flank))
          for (const unsigned int v : face->vertex_indices())
            {
              double &l = longest[key(face->vertex(v))];
              l         = std::max(l, face->measure());
            }
    bool ends_are_vertices = true, ends_graded = true;
    for (const Flank f : {Flank::left, Flank::right})
      for (unsigned int k = 1; k <= g.n_sites; ++k)
        for (const double y :
             {g.stitch_site(f, k)[1] - reach, g.stitch_site(f, k)[1] + reach})
          if (y < g.height)
            {
              // on the flank within the tolerance in y: the vertex found
              // by its height and flank, then its position checked
              const Point<2> end(g.flank_x(f, y), y);
              const auto     it    = longest.find(key(end));
              bool           found = false;
              for (const Point<2> &v : tria.get_vertices())
                found = found || v.distance(end) < tol;
              ends_are_vertices = ends_are_vertices && found;
              ends_graded =
                ends_graded && it != longest.end() && it->second <= 1.5 * h_end;
            }
    const MeshStatistics stats = compute_mesh_statistics(tria);
    // aspect ratio away from the wound: cells farther than 2 mm from both
    // flanks
    const Vector<double> aspect =
      GridTools::compute_aspect_ratio_of_cells(MappingQ1<2>(),
                                               tria,
                                               QGauss<2>(2));
    double     far_aspect = 0;
    const auto to_flank   = [&](const Point<2> &x, const Flank f) {
      const Point<2>     a  = g.apex(), b(g.flank_x(f, g.height), g.height);
      const Tensor<1, 2> ab = b - a;
      const double t = std::clamp((x - a) * ab / ab.norm_square(), 0.0, 1.0);
      return x.distance(a + t * ab);
    };
    for (const auto &cell : tria.active_cell_iterators())
      if (std::min(to_flank(cell->center(), Flank::left),
                   to_flank(cell->center(), Flank::right)) > 0.002)
        far_aspect = std::max(far_aspect, aspect[cell->active_cell_index()]);
    const double estimate =
      p.mesh.estimate_size(p).cells /
      (p.geometry.domain == Parameters::Domain::left_half ? 0.5 : 1.0);
    const double ratio = tria.n_active_cells() / estimate;
    std::cout << label << " (graded, refinements " << p.mesh.global_refinements
              << ")\n  every bite end a vertex of both flanks: "
              << yes(ends_are_vertices)
              << "\n  flank faces at the bite ends <= 1.5 x their size: "
              << yes(ends_graded)
              << "\n  aspect ratio <= 4 farther than 2 mm from the flanks: "
              << yes(far_aspect <= 4) << "\n  angles within 20 .. 170 deg: "
              << yes(stats.min_angle >= 20 && stats.max_angle <= 170)
              << "\n  cells within a factor 2 of the estimate: "
              << yes(ratio > 0.5 && ratio < 2) << std::endl;
  }

  std::string
  with_mesh(const std::string &base,
            const std::string &generator,
            const unsigned int refinements)
  {
    return base + "subsection Mesh\n  set Generator = " + generator +
           "\n  set Global refinements = " + std::to_string(refinements) +
           "\nend\n";
  }
} // namespace

int
main()
{
  for (unsigned int r = 0; r < 3; ++r)
    check<2>("canonical V",
             parameters_from(with_mesh(canonical, "builtin", r)));
  for (unsigned int r = 0; r < 2; ++r)
    check<2>("non-symmetric V",
             parameters_from(with_mesh(nonsymmetric, "builtin", r)));

  // gmsh route: the same ids and lengths as the built-in route
  for (const std::string &scene : {canonical, nonsymmetric})
    {
      const auto p_b = parameters_from(with_mesh(scene, "builtin", 0));
      const auto p_g = parameters_from(with_mesh(scene, "gmsh", 1));
      const auto b   = check<2>("builtin", p_b);
      const auto g   = check<2>("gmsh", p_g);
      double     d   = 0;
      for (const auto &[id, length] : b)
        d = std::max(d, std::abs(g.at(id) - length) / length);
      std::cout << "gmsh and builtin agree on every boundary length: "
                << yes(d < 1e-12 && b.size() == g.size()) << std::endl;
    }

  // the graded mesh, with 0.5 mm bites: the symmetric V mirrored, the
  // non-symmetric one meshed whole
  const std::string bites =
    "subsection Stitches\n  set Bite width = 0.0005\nend\n";
  for (unsigned int r = 0; r < 2; ++r)
    for (const auto &[label, scene] :
         {std::pair<std::string, std::string>{"canonical V", canonical},
          {"non-symmetric V", nonsymmetric}})
      {
        const auto p = parameters_from(with_mesh(scene + bites, "graded", r));
        check<2>(label, p);
        check_graded(label, p);
      }
  std::cout << "graded canonical V is mirror-symmetric: "
            << yes(mirror_symmetry_defect(parameters_from(
                     with_mesh(canonical + bites, "graded", 0))) == "")
            << std::endl;

  // 3D: the section extruded along z
  check<3>("canonical V",
           parameters_from(with_mesh("subsection Geometry\n set Dimension = "
                                     "3\nend\n",
                                     "builtin",
                                     0)));
  check<3>("non-symmetric V",
           parameters_from(nonsymmetric +
                           "subsection Geometry\n set Dimension = 3\n set "
                           "Wound length = 0.02\nend\n"));

  // a .geo is a program: the program's system() starts no shell, whatever
  // asks for one (gmsh's SystemCall included)
  std::filesystem::remove("shell_ran");
  const int shell = std::system(nullptr);
  const int run   = std::system("touch shell_ran");
  std::cout << "system(): no shell (" << shell << "), command refused (" << run
            << "), nothing run: "
            << yes(shell == 0 && !std::filesystem::exists("shell_ran"))
            << std::endl;
}
