// Checks of a mesh before a run: every cell proper, no hidden crack, no
// piece of tissue that nothing holds.  Each refusal names where, in mm.

#include <deal.II/base/geometry_info.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/grid/tria.h>

#include <suture/input/input_error.h>
#include <suture/mesh/boundary_ids.h>
#include <suture/mesh/mesh_checks.h>

#include <algorithm>
#include <iomanip>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <vector>

namespace Suture
{
  using namespace dealii;

  namespace
  {
    /** (x, y[, z]) of @p x in mm, for the messages. */
    template <int dim>
    std::string
    in_mm(const Point<dim> &x)
    {
      std::ostringstream s;
      s << std::setprecision(6) << '(';
      for (unsigned int d = 0; d < dim; ++d)
        s << (d ? ", " : "") << 1e3 * x[d];
      s << ") mm";
      return s.str();
    }
  } // namespace

  /**
   * Refuse a mesh whose cells are not all proper: a cell whose (d-linear)
   * Jacobian determinant is not positive at a corner or at a Gauss point
   * of order 2 (inverted, self-intersecting or degenerate), and two
   * distinct vertices at one point (a crack the mesh hides), unless they
   * lie on a left and a right wound face (a wound meshed as a slit).
   * @p who begins the message.
   */
  template <int dim>
  void
  check_cells(const Triangulation<dim> &tria, const std::string &who)
  {
    // the points to check, on the unit cell: its corners and the Gauss
    // points of order 2
    std::vector<Point<dim>> points;
    for (const unsigned int v : GeometryInfo<dim>::vertex_indices())
      points.push_back(GeometryInfo<dim>::unit_cell_vertex(v));
    const double g[2] = {0.5 - 0.5 / std::sqrt(3.0),
                         0.5 + 0.5 / std::sqrt(3.0)};
    for (unsigned int k = 0; k < (1u << dim); ++k)
      {
        Point<dim> p;
        for (unsigned int d = 0; d < dim; ++d)
          p[d] = g[(k >> d) & 1];
        points.push_back(p);
      }
    for (const auto &cell : tria.active_cell_iterators())
      {
        const double h = cell->diameter();
        for (const Point<dim> &xi : points)
          {
            Tensor<2, dim> J;
            for (const unsigned int v : GeometryInfo<dim>::vertex_indices())
              J += outer_product(
                cell->vertex(v),
                GeometryInfo<dim>::d_linear_shape_function_gradient(xi, v));
            const double det = determinant(J);
            if (!(det > 1e-10 * std::pow(h, dim)))
              throw InputError(
                who + " is not allowed: its cell at " + in_mm(cell->center()) +
                " is inverted, self-intersecting or degenerate (the "
                "determinant of its Jacobian is " +
                Utilities::to_string(det, 3) +
                " at a corner or Gauss point, where a proper cell has it "
                "> 0); fix the mesh there");
          }
      }

    // coincident vertices: sorted along x, neighbours within the
    // tolerance compared
    const std::vector<Point<dim>> &vertices = tria.get_vertices();
    const std::vector<bool>       &used     = tria.get_used_vertices();
    double                         size     = 0;
    for (unsigned int i = 0; i < vertices.size(); ++i)
      if (used[i])
        size = std::max(size, vertices[i].distance(vertices[0]));
    const double tol = 1e-10 * size;
    // the sides of the wound faces each vertex lies on (1 left, 2 right)
    std::vector<unsigned char> side(vertices.size(), 0);
    for (const auto &cell : tria.active_cell_iterators())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary() &&
            BoundaryIds::wound_side(face->boundary_id()) > 0)
          for (const unsigned int v : face->vertex_indices())
            side[face->vertex_index(v)] |=
              BoundaryIds::wound_side(face->boundary_id());
    std::vector<unsigned int> order;
    for (unsigned int i = 0; i < vertices.size(); ++i)
      if (used[i])
        order.push_back(i);
    std::sort(order.begin(), order.end(), [&](const auto a, const auto b) {
      return vertices[a][0] < vertices[b][0];
    });
    for (std::size_t a = 0; a < order.size(); ++a)
      for (std::size_t b = a + 1;
           b < order.size() &&
           vertices[order[b]][0] - vertices[order[a]][0] <= tol;
           ++b)
        if (vertices[order[a]].distance(vertices[order[b]]) <= tol &&
            (side[order[a]] | side[order[b]]) != 3)
          throw InputError(
            who + " is not allowed: two of its vertices coincide at " +
            in_mm(vertices[order[a]]) +
            ", so its cells are not joined there (a crack the mesh "
            "hides); merge them ('Coherence;' or 'Coherence Mesh;' in "
            "gmsh), or name the two sides as a wound's faces");
  }

  /**
   * Refuse a scene with a piece of tissue that nothing holds: every
   * connected piece of @p tria (cells sharing a vertex) must touch a
   * boundary of @p held, or be tied by the stitches (@p tied: a left and
   * a right wound face) to a piece that does.
   */
  template <int dim>
  void
  check_held(
    const Triangulation<dim>                                             &tria,
    const std::set<types::boundary_id>                                   &held,
    const std::vector<std::pair<types::boundary_id, types::boundary_id>> &tied,
    const std::string                                                    &who)
  {
    // union-find over the vertices, joined along every cell
    std::vector<unsigned int> root(tria.n_vertices());
    for (unsigned int i = 0; i < root.size(); ++i)
      root[i] = i;
    const auto find = [&](unsigned int i) {
      while (root[i] != i)
        i = root[i] = root[root[i]];
      return i;
    };
    const auto join = [&](const unsigned int a, const unsigned int b) {
      root[find(a)] = find(b);
    };
    std::map<types::boundary_id, unsigned int> a_vertex_of;
    for (const auto &cell : tria.active_cell_iterators())
      {
        for (const unsigned int v : cell->vertex_indices())
          join(cell->vertex_index(0), cell->vertex_index(v));
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary())
            a_vertex_of.emplace(face->boundary_id(), face->vertex_index(0));
      }
    // the stitches join a left face's piece to the right face's
    for (const auto &[left, right] : tied)
      if (a_vertex_of.count(left) > 0 && a_vertex_of.count(right) > 0)
        join(a_vertex_of[left], a_vertex_of[right]);
    std::set<unsigned int> held_pieces;
    for (const auto &cell : tria.active_cell_iterators())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary() && held.count(face->boundary_id()) > 0)
          held_pieces.insert(find(face->vertex_index(0)));
    for (const auto &cell : tria.active_cell_iterators())
      if (held_pieces.count(find(cell->vertex_index(0))) == 0)
        throw InputError(
          who + " is not allowed: the piece of tissue with the cell at " +
          in_mm(cell->center()) +
          " is held by nothing (it touches no boundary of 'Scene/Supports' "
          "or 'Scene/Prescribed displacements', and no stitch ties it to a "
          "piece that does), so it would move freely: hold it, or join it "
          "to the rest of the mesh");
  }

  template void
  check_cells(const Triangulation<2> &, const std::string &);
  template void
  check_cells(const Triangulation<3> &, const std::string &);
  template void
  check_held(
    const Triangulation<2> &,
    const std::set<types::boundary_id> &,
    const std::vector<std::pair<types::boundary_id, types::boundary_id>> &,
    const std::string &);
  template void
  check_held(
    const Triangulation<3> &,
    const std::set<types::boundary_id> &,
    const std::vector<std::pair<types::boundary_id, types::boundary_id>> &,
    const std::string &);
} // namespace Suture
