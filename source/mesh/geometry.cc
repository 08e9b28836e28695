#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/grid_tools.h>

#include <suture/input/parameters.h>
#include <suture/mesh/geometry.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>

namespace Suture
{
  using namespace dealii;

  // ---------------------------------------------------------------- VWound
  VWound::VWound(const Parameters::Geometry &g, const unsigned int n_sites)
    : length(g.length)
    , height(g.height)
    , depth(g.notch_depth)
    , centre(g.wound_centre)
    , left_half_width(g.left_half_width())
    , right_half_width(g.right_half_width())
    , wound_length(g.wound_length)
    , n_sites(n_sites)
  {}

  Point<2>
  VWound::apex() const
  {
    return Point<2>(centre, height - depth);
  }

  double
  VWound::flank_x(const Flank flank, const double y) const
  {
    const double s = (y - (height - depth)) / depth; // 0 at apex, 1 at top
    return flank == Flank::left ? centre - s * left_half_width :
                                  centre + s * right_half_width;
  }

  double
  VWound::half_bite_height(const double bite_width) const
  {
    return 0.5 * bite_width * depth / std::hypot(depth, left_half_width);
  }

  Point<2>
  VWound::stitch_site(const Flank flank, const unsigned int k) const
  {
    Assert(k >= 1 && k <= n_sites, ExcIndexRange(k, 1, n_sites + 1));
    const double y = (height - depth) + k * depth / n_sites;
    return Point<2>(flank_x(flank, y), y);
  }

  WoundFaces
  VWound::faces() const
  {
    std::vector<double> fractions;
    for (unsigned int k = 1; k <= n_sites; ++k)
      fractions.push_back(double(k) / n_sites);
    return WoundFaces({apex(), Point<2>(centre - left_half_width, height)},
                      {apex(), Point<2>(centre + right_half_width, height)},
                      fractions,
                      depth / n_sites,
                      1e-9 * length);
  }

  double
  VWound::area() const
  {
    return length * height - 0.5 * (left_half_width + right_half_width) * depth;
  }

  double
  VWound::boundary_length(const types::boundary_id id) const
  {
    switch (id)
      {
        case BoundaryIds::bottom:
          return length;
        case BoundaryIds::left_side:
        case BoundaryIds::right_side:
          return height;
        case BoundaryIds::top_left:
          return centre - left_half_width;
        case BoundaryIds::top_right:
          return length - centre - right_half_width;
        case BoundaryIds::left_flank:
          return std::hypot(left_half_width, depth);
        case BoundaryIds::right_flank:
          return std::hypot(right_half_width, depth);
        case BoundaryIds::centre_line:
          return height - depth;
        default:
          return 0;
      }
  }

  types::boundary_id
  VWound::classify(const Point<2> &p) const
  {
    const double tol = 1e-9 * length;
    if (std::abs(p[1]) < tol)
      return BoundaryIds::bottom;
    if (std::abs(p[0]) < tol)
      return BoundaryIds::left_side;
    if (std::abs(p[0] - length) < tol)
      return BoundaryIds::right_side;
    if (std::abs(p[1] - height) < tol)
      return p[0] < centre ? BoundaryIds::top_left : BoundaryIds::top_right;
    if (p[1] > height - depth - tol)
      {
        if (std::abs(p[0] - flank_x(Flank::left, p[1])) < tol)
          return BoundaryIds::left_flank;
        if (std::abs(p[0] - flank_x(Flank::right, p[1])) < tol)
          return BoundaryIds::right_flank;
      }
    return 0;
  }

  // --------------------------------------------------------- builtin mesh
  namespace
  {
    /**
     * Column positions t_0 = 0 < ... < t_n = 1 whose spacing shrinks
     * geometrically from t = 0 to t = 1 with h_first / h_last = grading.
     */
    std::vector<double>
    graded_columns(const unsigned int n, const double grading)
    {
      std::vector<double> h(n, 1.0);
      if (n > 1)
        for (unsigned int j = 0; j < n; ++j)
          h[j] = std::pow(grading, 1.0 - double(j) / (n - 1));
      std::vector<double> t(n + 1, 0.0);
      for (unsigned int j = 0; j < n; ++j)
        t[j + 1] = t[j] + h[j];
      for (double &x : t)
        x /= t[n];
      return t;
    }

  } // namespace

  void
  assign_boundary_ids(const VWound &geometry, Triangulation<2> &tria)
  {
    for (const auto &cell : tria.active_cell_iterators())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary())
          {
            const types::boundary_id id = geometry.classify(face->center());
            AssertThrow(id != 0,
                        ExcMessage("boundary face at " +
                                   Utilities::to_string(face->center()[0]) +
                                   ", " +
                                   Utilities::to_string(face->center()[1]) +
                                   " lies on no part of the V-wound"));
            face->set_boundary_id(id);
          }
  }

  std::vector<double>
  flank_rows(const VWound &g, const unsigned int m, const double bite_width)
  {
    const double y_apex  = g.height - g.depth;
    const double spacing = g.depth / m;
    // (y, is a stitch site)
    std::vector<std::pair<double, bool>> rows;
    for (unsigned int k = 1; k <= m; ++k)
      rows.emplace_back(y_apex + k * spacing, k % (m / g.n_sites) == 0);
    if (bite_width > 0)
      {
        // the rows the ties of make_tie_lines end at
        const double reach = g.half_bite_height(bite_width);
        for (unsigned int k = 1; k <= g.n_sites; ++k)
          for (const double e : {y_apex + k * g.depth / g.n_sites - reach,
                                 y_apex + k * g.depth / g.n_sites + reach})
            {
              if (e >= g.height)
                continue;
              auto nearest = std::min_element(
                rows.begin(), rows.end(), [e](const auto &a, const auto &b) {
                  return std::abs(a.first - e) < std::abs(b.first - e);
                });
              if (!nearest->second &&
                  std::abs(nearest->first - e) < 0.25 * spacing)
                nearest->first = e; // move a plain row, no sliver
              else
                rows.emplace_back(e, false);
            }
        std::sort(rows.begin(), rows.end());
      }
    std::vector<double> y;
    for (const auto &r : rows)
      y.push_back(r.first);
    return y;
  }

  void
  make_builtin_mesh(const VWound           &g,
                    const Parameters::Mesh &mesh,
                    Triangulation<2>       &tria,
                    const double            bite_width)
  {
    const unsigned int nx = mesh.elements_along_half_length;
    const unsigned int nb = mesh.elements_below_apex;
    AssertThrow(mesh.elements_along_flank % g.n_sites == 0,
                ExcMessage("Elements along flank must be a multiple of the "
                           "number of stitch sites"));

    const std::vector<double> t      = graded_columns(nx, mesh.grading);
    const double              y_apex = g.height - g.depth;
    const std::vector<double> rows =
      flank_rows(g, mesh.elements_along_flank, bite_width);
    const unsigned int m = rows.size();

    std::vector<Point<2>> vertices;
    // lower block: rows j = 0..nb, columns c = 0..2 nx (c = nx: below apex)
    const auto lower = [&](const unsigned int j, const unsigned int c) {
      return j * (2 * nx + 1) + c;
    };
    for (unsigned int j = 0; j <= nb; ++j)
      {
        const double y = y_apex * j / nb;
        for (unsigned int c = 0; c <= 2 * nx; ++c)
          {
            const double x = c <= nx ? t[c] * g.centre :
                                       g.centre + (1.0 - t[2 * nx - c]) *
                                                    (g.length - g.centre);
            vertices.emplace_back(x, y);
          }
      }
    // upper blocks: rows k = 1..m through the flank, columns i = 0..nx;
    // left: i = nx on the flank; right: i = 0 on the flank
    const unsigned int n_lower = vertices.size();
    const auto         upper =
      [&](const Flank f, const unsigned int k, const unsigned int i) {
        if (k == 0)
          return f == Flank::left ? lower(nb, i) : lower(nb, nx + i);
        return n_lower + ((f == Flank::left ? 0 : 1) * m + (k - 1)) * (nx + 1) +
               i;
      };
    for (const Flank f : {Flank::left, Flank::right})
      for (unsigned int k = 1; k <= m; ++k)
        {
          const double y  = rows[k - 1];
          const double xf = g.flank_x(f, y);
          for (unsigned int i = 0; i <= nx; ++i)
            {
              const double x = f == Flank::left ?
                                 t[i] * xf :
                                 xf + (1.0 - t[nx - i]) * (g.length - xf);
              vertices.emplace_back(x, y);
            }
        }

    std::vector<CellData<2>> cells;
    const auto               add_cell = [&](const unsigned int v0,
                              const unsigned int v1,
                              const unsigned int v2,
                              const unsigned int v3) {
      CellData<2> c;
      c.vertices    = {v0, v1, v2, v3};
      c.material_id = 1;
      cells.push_back(c);
    };
    for (unsigned int j = 0; j < nb; ++j)
      for (unsigned int c = 0; c < 2 * nx; ++c)
        add_cell(lower(j, c),
                 lower(j, c + 1),
                 lower(j + 1, c),
                 lower(j + 1, c + 1));
    for (const Flank f : {Flank::left, Flank::right})
      for (unsigned int k = 0; k < m; ++k)
        for (unsigned int i = 0; i < nx; ++i)
          add_cell(upper(f, k, i),
                   upper(f, k, i + 1),
                   upper(f, k + 1, i),
                   upper(f, k + 1, i + 1));

    tria.clear();
    tria.create_triangulation(vertices, cells, SubCellData());
    assign_boundary_ids(g, tria);
  }

  // ------------------------------------------------------------ make_mesh
  namespace
  {
    /** The coarse mesh of the whole section. */
    void
    make_full_coarse(const Parameters::AllParameters &p, Triangulation<2> &tria)
    {
      const VWound g(p.geometry, p.stitches.n_sites);
      switch (p.mesh.generator)
        {
          case Parameters::MeshGenerator::builtin:
            make_builtin_mesh(g, p.mesh, tria, p.stitches.bite_width);
            break;
          case Parameters::MeshGenerator::graded:
            make_graded_mesh(g, p.mesh, p.stitches.bite_width, tria);
            break;
          case Parameters::MeshGenerator::gmsh:
            make_gmsh_mesh(g, p.mesh, p.resolve_path(p.mesh.gmsh_file), tria);
            break;
          case Parameters::MeshGenerator::file:
            Assert(false, ExcInternalError()); // make_file_mesh()
            break;
        }
    }

    void
    make_coarse(const Parameters::AllParameters &p,
                Triangulation<2>                &tria,
                BoundaryNames                   &names)
    {
      if (p.mesh.generator == Parameters::MeshGenerator::file)
        {
          make_file_mesh(p, tria, names);
          return;
        }
      for (types::boundary_id id = 1; id < BoundaryIds::n_ids; ++id)
        names[BoundaryIds::name(id)] = id;
      if (p.geometry.domain == Parameters::Domain::full)
        {
          make_full_coarse(p, tria);
          return;
        }
      const std::string defect = mirror_symmetry_defect(p);
      if (!defect.empty())
        throw InputError("parameter 'Geometry/Domain' = left_half needs a "
                         "mirror-symmetric scene, but " +
                         defect + "; use 'Domain = full'");
      const VWound     g(p.geometry, p.stitches.n_sites);
      Triangulation<2> full;
      make_full_coarse(p, full);
      std::set<Triangulation<2>::active_cell_iterator> right;
      for (const auto &cell : full.active_cell_iterators())
        if (cell->center()[0] > g.centre)
          right.insert(cell);
      GridGenerator::create_triangulation_with_removed_cells(full, right, tria);
      const double tol = 1e-9 * g.length;
      for (const auto &cell : tria.active_cell_iterators())
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary())
            {
              const Point<2> c = face->center();
              if (std::abs(c[0] - g.centre) < tol)
                face->set_boundary_id(BoundaryIds::centre_line);
              else
                face->set_boundary_id(g.classify(c));
            }
    }

    void
    make_coarse(const Parameters::AllParameters &p,
                Triangulation<3>                &tria,
                BoundaryNames                   &names)
    {
      // a scene of one's own in 3D: the file's hexahedra as they are
      if (p.mesh.generator == Parameters::MeshGenerator::file)
        {
          make_file_mesh(p, tria, names);
          return;
        }
      Triangulation<2> section;
      make_coarse(p, section, names);
      GridGenerator::extrude_triangulation(section,
                                           p.mesh.elements_along_wound_length +
                                             1,
                                           p.geometry.wound_length,
                                           tria);
      // The side walls keep the section's ids; name the end caps.
      names[BoundaryIds::name(BoundaryIds::front)] = BoundaryIds::front;
      names[BoundaryIds::name(BoundaryIds::back)]  = BoundaryIds::back;
      const double tol = 1e-9 * p.geometry.wound_length;
      for (const auto &cell : tria.active_cell_iterators())
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary())
            {
              const double z = face->center()[2];
              if (std::abs(z) < tol)
                face->set_boundary_id(BoundaryIds::front);
              else if (std::abs(z - p.geometry.wound_length) < tol)
                face->set_boundary_id(BoundaryIds::back);
            }
    }
  } // namespace

  // ------------------------------------------------------- mirror symmetry
  std::string
  mirror_symmetry_defect(const Parameters::AllParameters &p)
  {
    if (p.mesh.generator == Parameters::MeshGenerator::file)
      return "the scene is read from 'Mesh/Mesh file' (only the built-in "
             "V-wound is checked for its mirror symmetry)";
    const VWound       g(p.geometry, p.stitches.n_sites);
    const double       tol = 1e-9 * g.length;
    std::ostringstream why;
    why << std::setprecision(6);
    if (std::abs(g.centre - 0.5 * g.length) > tol)
      why << "the wound centre x_c = " << g.centre
          << " m is not L / 2 = " << 0.5 * g.length << " m";
    else if (std::abs(g.left_half_width - g.right_half_width) > tol)
      why << "the flanks open by " << g.left_half_width << " m (left) and "
          << g.right_half_width << " m (right)";
    if (!why.str().empty())
      return why.str();
    const auto mirror = [&](const Point<2> &x) {
      return Point<2>(2 * g.centre - x[0], x[1]);
    };
    for (unsigned int k = 1; k <= g.n_sites; ++k)
      if (mirror(g.stitch_site(Flank::left, k))
            .distance(g.stitch_site(Flank::right, k)) > tol)
        return "stitch site " + std::to_string(k) +
               " is not the mirror image of its partner";

    Triangulation<2> full;
    make_full_coarse(p, full);
    // every vertex has a mirror image, and no cell crosses the centre line
    std::vector<Point<2>> sorted = full.get_vertices();
    const auto            by_x   = [](const Point<2> &a, const Point<2> &b) {
      return a[0] < b[0] || (a[0] == b[0] && a[1] < b[1]);
    };
    std::sort(sorted.begin(), sorted.end(), by_x);
    for (const Point<2> &v : sorted)
      {
        const Point<2> m     = mirror(v);
        auto           it    = std::lower_bound(sorted.begin(),
                                   sorted.end(),
                                   Point<2>(m[0] - tol, -1e300),
                                   by_x);
        bool           found = false;
        for (; it != sorted.end() && (*it)[0] <= m[0] + tol && !found; ++it)
          found = it->distance(m) <= tol;
        if (!found)
          {
            why << "the mesh vertex (" << v[0] << ", " << v[1]
                << ") has no mirror image";
            return why.str();
          }
      }
    for (const auto &cell : full.active_cell_iterators())
      {
        bool left = false, right = false;
        for (const unsigned int v : cell->vertex_indices())
          {
            left  = left || cell->vertex(v)[0] < g.centre - tol;
            right = right || cell->vertex(v)[0] > g.centre + tol;
          }
        if (left && right)
          {
            why << "the mesh cell at (" << cell->center()[0] << ", "
                << cell->center()[1] << ") crosses the centre line";
            return why.str();
          }
      }
    return "";
  }


  template <int dim>
  void
  make_coarse_mesh(const Parameters::AllParameters &p,
                   Triangulation<dim>              &tria,
                   BoundaryNames                   *names)
  {
    BoundaryNames ignored;
    make_coarse(p, tria, names != nullptr ? *names : ignored);
  }

  template <int dim>
  void
  make_mesh(const Parameters::AllParameters &p, Triangulation<dim> &tria)
  {
    BoundaryNames names;
    make_coarse(p, tria, names);
    tria.refine_global(p.mesh.global_refinements);
  }

  // ----------------------------------------------------------- statistics
  template <int dim>
  MeshStatistics
  compute_mesh_statistics(const Triangulation<dim> &tria)
  {
    // over the cells of every rank (on a distributed mesh each rank
    // measures its own and the extremes are reduced)
    MeshStatistics s;
    s.n_active_cells = tria.n_global_active_cells();
    // the vertices of the active cells, each once over the ranks: the
    // DoFs of a scalar Q1 space (a vertex on the boundary between two
    // ranks' cells is counted by one of them; GridTools's locally owned
    // vertices counted some twice on a file mesh on 2 ranks)
    {
      DoFHandler<dim> vertices(tria);
      vertices.distribute_dofs(FE_Q<dim>(1));
      s.n_vertices = vertices.n_dofs();
    }

    const Vector<double> ar =
      GridTools::compute_aspect_ratio_of_cells(MappingQ1<dim>(),
                                               tria,
                                               QGauss<dim>(2));
    s.min_aspect_ratio = std::numeric_limits<double>::max();
    s.max_aspect_ratio = 0;
    s.min_angle        = 180;
    s.max_angle        = 0;
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const double a     = ar[cell->active_cell_index()];
          s.min_aspect_ratio = std::min(s.min_aspect_ratio, a);
          s.max_aspect_ratio = std::max(s.max_aspect_ratio, a);
          // Angles between the edges meeting at each vertex of a cell: in
          // the reference hypercube the neighbours of vertex v are
          // v ^ (1 << d).
          for (const unsigned int v : cell->vertex_indices())
            for (unsigned int a = 0; a < dim; ++a)
              for (unsigned int b = a + 1; b < dim; ++b)
                {
                  const Tensor<1, dim> ea =
                    cell->vertex(v ^ (1u << a)) - cell->vertex(v);
                  const Tensor<1, dim> eb =
                    cell->vertex(v ^ (1u << b)) - cell->vertex(v);
                  const double c = ea * eb / (ea.norm() * eb.norm());
                  const double angle =
                    std::acos(std::max(-1.0, std::min(1.0, c))) * 180. / M_PI;
                  s.min_angle = std::min(s.min_angle, angle);
                  s.max_angle = std::max(s.max_angle, angle);
                }
        }
    const MPI_Comm comm = tria.get_communicator();
    s.min_aspect_ratio  = Utilities::MPI::min(s.min_aspect_ratio, comm);
    s.max_aspect_ratio  = Utilities::MPI::max(s.max_aspect_ratio, comm);
    s.min_angle         = Utilities::MPI::min(s.min_angle, comm);
    s.max_angle         = Utilities::MPI::max(s.max_angle, comm);
    return s;
  }

  void
  MeshStatistics::print(std::ostream &out) const
  {
    const auto flags = out.flags();
    out << "Mesh: " << n_active_cells << " cells, " << n_vertices
        << " vertices; aspect ratio " << std::setprecision(3)
        << min_aspect_ratio << " .. " << max_aspect_ratio << "; angles "
        << std::fixed << std::setprecision(3) << min_angle << " .. "
        << max_angle << " deg" << std::endl;
    out.flags(flags);
  }

  template void
  make_coarse_mesh(const Parameters::AllParameters &,
                   Triangulation<2> &,
                   BoundaryNames *);
  template void
  make_coarse_mesh(const Parameters::AllParameters &,
                   Triangulation<3> &,
                   BoundaryNames *);
  template void
  make_mesh(const Parameters::AllParameters &, Triangulation<2> &);
  template void
  make_mesh(const Parameters::AllParameters &, Triangulation<3> &);
  template MeshStatistics
  compute_mesh_statistics(const Triangulation<2> &);
  template MeshStatistics
  compute_mesh_statistics(const Triangulation<3> &);
} // namespace Suture
