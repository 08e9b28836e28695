// The graded coarse mesh (make_graded_mesh): unstructured quadrilaterals
// through gmsh's API, sized by graded_mesh_size(), with a vertex at every
// stitch site and bite end of both flanks.  No row of the mesh has to cross
// the section to put a vertex on the flank, so the cells away from the wound
// stay near square however many bite ends there are.

#include <deal.II/grid/grid_tools.h>

#include <suture/mesh/geometry.h>
#include <suture/mesh/gmsh_session.h>

#include <gmsh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>

namespace Suture
{
  using namespace dealii;

  namespace
  {
    /** Distance from @p p to the segment a-b. */
    double
    distance_to_segment(const Point<2> &p, const Point<2> &a, const Point<2> &b)
    {
      const Tensor<1, 2> ab = b - a;
      const double t = std::clamp((p - a) * ab / ab.norm_square(), 0.0, 1.0);
      return p.distance(a + t * ab);
    }

    /**
     * Heights at which the ties load the flanks (the same on both, those
     * make_tie_lines() ties to): both ends of every bite, or the stitch
     * sites for node-pair ties; below the top surface.
     */
    std::vector<double>
    bite_end_heights(const VWound &g, const double bite_width)
    {
      const double        reach = g.half_bite_height(bite_width);
      std::vector<double> y;
      for (unsigned int k = 1; k <= g.n_sites; ++k)
        {
          const double y_k = g.stitch_site(Flank::left, k)[1];
          for (const double e :
               bite_width > 0 ? std::vector<double>{y_k - reach, y_k + reach} :
                                std::vector<double>{y_k})
            if (e < g.height)
              y.push_back(e);
        }
      return y;
    }

    /** Heights of the vertices on the flanks strictly between the apex
     * and the top: the stitch sites and the bite ends, sorted. */
    std::vector<double>
    flank_vertex_heights(const VWound &g, const double bite_width)
    {
      const double        y_apex = g.height - g.depth;
      const double        tol    = 1e-9 * g.length;
      std::vector<double> y      = bite_end_heights(g, bite_width);
      for (unsigned int k = 1; k <= g.n_sites; ++k)
        y.push_back(g.stitch_site(Flank::left, k)[1]);
      std::sort(y.begin(), y.end());
      std::vector<double> kept;
      for (const double v : y)
        if (v > y_apex + tol && v < g.height - tol &&
            (kept.empty() || v - kept.back() > tol))
          kept.push_back(v);
      return kept;
    }
  } // namespace

  std::function<double(const Point<2> &)>
  graded_mesh_size(const VWound           &g,
                   const Parameters::Mesh &mesh,
                   const double            bite_width)
  {
    const Point<2> top_left(g.flank_x(Flank::left, g.height), g.height);
    const Point<2> top_right(g.flank_x(Flank::right, g.height), g.height);
    const Point<2> apex = g.apex();
    return [apex,
            top_left,
            top_right,
            ends =
              [&] {
                std::vector<Point<2>> points;
                for (const double y : bite_end_heights(g, bite_width))
                  for (const Flank f : {Flank::left, Flank::right})
                    points.emplace_back(g.flank_x(f, y), y);
                return points;
              }(),
            far     = mesh.graded_size_far,
            flank   = mesh.graded_size_at_flank,
            at_end  = mesh.graded_size_at_bite_ends,
            at_apex = mesh.graded_size_at_apex,
            growth  = mesh.graded_growth](const Point<2> &p) {
      const double to_flank = std::min(distance_to_segment(p, apex, top_left),
                                       distance_to_segment(p, apex, top_right));
      double       to_end   = std::numeric_limits<double>::max();
      for (const Point<2> &e : ends)
        to_end = std::min(to_end, p.distance(e));
      return std::min({far,
                       flank + growth * to_flank,
                       at_end + growth * to_end,
                       at_apex + growth * p.distance(apex)});
    };
  }

  void
  make_graded_mesh(const VWound           &g,
                   const Parameters::Mesh &mesh,
                   const double            bite_width,
                   Triangulation<2>       &tria)
  {
    const double tol = 1e-9 * g.length;
    // A mirror-symmetric V is meshed on its left half and mirrored, so
    // that the left-half domain and the full one share their mesh.
    const bool symmetric =
      std::abs(g.centre - 0.5 * g.length) < tol &&
      std::abs(g.left_half_width - g.right_half_width) < tol;
    const std::vector<double> heights = flank_vertex_heights(g, bite_width);
    const double              y_apex  = g.height - g.depth;

    std::vector<Point<2>>    vertices;
    std::vector<CellData<2>> cells;
    start_gmsh();
    try
      {
        gmsh::model::add("graded V-wound");
        namespace geo    = gmsh::model::geo;
        const auto point = [](const double x, const double y) {
          return geo::addPoint(x, y, 0);
        };
        const auto polyline = [](const std::vector<int> &points) {
          std::vector<int> lines;
          for (std::size_t i = 0; i + 1 < points.size(); ++i)
            lines.push_back(geo::addLine(points[i], points[i + 1]));
          return lines;
        };
        const int bottom_centre = point(g.centre, 0);
        const int apex          = point(g.centre, y_apex);
        // a flank from the apex up to its top corner, through its vertices
        const auto flank = [&](const Flank f) {
          std::vector<int> points = {apex};
          for (const double y : heights)
            points.push_back(point(g.flank_x(f, y), y));
          points.push_back(point(g.flank_x(f, g.height), g.height));
          return points;
        };
        const std::vector<int> centre_line = polyline({bottom_centre, apex});

        // left part: bottom, centre line, left flank up, top, left side
        std::vector<int> left_points = flank(Flank::left);
        const int        corner_tl   = point(0, g.height);
        const int        corner_bl   = point(0, 0);
        left_points.push_back(corner_tl);
        left_points.push_back(corner_bl);
        left_points.push_back(bottom_centre);
        std::vector<int> left_loop = centre_line;
        for (const int l : polyline(left_points))
          left_loop.push_back(l);
        std::vector<int> surfaces = {
          geo::addPlaneSurface({geo::addCurveLoop(left_loop)})};
        if (!symmetric)
          {
            // right part: bottom, right side, top, right flank down, centre
            std::vector<int> right_flank = flank(Flank::right);
            std::reverse(right_flank.begin(), right_flank.end());
            std::vector<int> right_points = {bottom_centre,
                                             point(g.length, 0),
                                             point(g.length, g.height)};
            right_points.insert(right_points.end(),
                                right_flank.begin(),
                                right_flank.end());
            std::vector<int> right_loop = polyline(right_points);
            right_loop.push_back(-centre_line[0]);
            surfaces.push_back(
              geo::addPlaneSurface({geo::addCurveLoop(right_loop)}));
          }
        geo::synchronize();
        for (const int s : surfaces)
          gmsh::model::mesh::setRecombine(2, s);

        // Delaunay triangles recombined (Blossom) and every element split
        // into quadrilaterals, which halves the size: gmsh is asked for
        // twice the edge length wanted.
        gmsh::option::setNumber("Mesh.Algorithm", 5);
        gmsh::option::setNumber("Mesh.RecombinationAlgorithm", 1);
        gmsh::option::setNumber("Mesh.SubdivisionAlgorithm", 1);
        gmsh::option::setNumber("Mesh.Smoothing", 5);
        gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
        gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
        gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
        const auto size = graded_mesh_size(g, mesh, bite_width);
        gmsh::model::mesh::setSizeCallback(
          [&size](int, int, double x, double y, double) {
            return 2 * size(Point<2>(x, y));
          });
        gmsh::model::mesh::generate(2);

        std::vector<std::size_t> node_tags;
        std::vector<double>      coordinates, parametric;
        gmsh::model::mesh::getNodes(
          node_tags, coordinates, parametric, -1, -1, false, false);
        std::map<std::size_t, Point<2>> node;
        for (std::size_t i = 0; i < node_tags.size(); ++i)
          node[node_tags[i]] =
            Point<2>(coordinates[3 * i], coordinates[3 * i + 1]);

        std::vector<int>                      types;
        std::vector<std::vector<std::size_t>> element_tags, element_nodes;
        gmsh::model::mesh::getElements(types, element_tags, element_nodes, 2);
        std::map<std::size_t, unsigned int> index;
        for (std::size_t t = 0; t < types.size(); ++t)
          {
            AssertThrow(types[t] == 3,
                        ExcMessage("gmsh left a non-quadrilateral element "
                                   "in the graded mesh"));
            for (std::size_t e = 0; 4 * e < element_nodes[t].size(); ++e)
              {
                std::array<unsigned int, 4> v;
                for (unsigned int i = 0; i < 4; ++i)
                  {
                    const std::size_t tag = element_nodes[t][4 * e + i];
                    const auto [it, fresh] =
                      index.emplace(tag, vertices.size());
                    if (fresh)
                      vertices.push_back(node.at(tag));
                    v[i] = it->second;
                  }
                // gmsh numbers a quadrilateral around its boundary,
                // deal.II lexicographically, counter-clockwise
                const auto  &x = vertices;
                const double twice_area =
                  (x[v[2]] - x[v[0]])[0] * (x[v[3]] - x[v[1]])[1] -
                  (x[v[2]] - x[v[0]])[1] * (x[v[3]] - x[v[1]])[0];
                if (twice_area < 0)
                  std::swap(v[1], v[3]);
                CellData<2> c;
                c.vertices    = {v[0], v[1], v[3], v[2]};
                c.material_id = 1;
                cells.push_back(c);
              }
          }
      }
    catch (...)
      {
        const std::string why = finalize_gmsh_after_error();
        throw InputError("the graded mesh ('Mesh/Generator' = graded) "
                         "cannot be made" +
                         (why.empty() ? std::string() : ": " + why) +
                         "; check the 'Mesh/Graded ...' sizes");
      }
    stop_gmsh();

    if (symmetric)
      {
        // the right half is the mirror image of the left: a vertex off the
        // centre line gets its image, a cell its image with the order of
        // its vertices reflected too (so that it is not inverted)
        const unsigned int        n_half = vertices.size();
        std::vector<unsigned int> image(n_half);
        for (unsigned int i = 0; i < n_half; ++i)
          if (std::abs(vertices[i][0] - g.centre) < tol)
            image[i] = i;
          else
            {
              image[i] = vertices.size();
              vertices.emplace_back(2 * g.centre - vertices[i][0],
                                    vertices[i][1]);
            }
        const std::size_t n_cells = cells.size();
        for (std::size_t c = 0; c < n_cells; ++c)
          {
            CellData<2> m = cells[c];
            const auto &v = cells[c].vertices;
            m.vertices = {image[v[1]], image[v[0]], image[v[3]], image[v[2]]};
            cells.push_back(m);
          }
      }
    // gmsh's mesh checked before it is used: no cell may be degenerate
    for (const CellData<2> &c : cells)
      {
        const auto &v = c.vertices;
        for (unsigned int i = 0; i < 4; ++i)
          {
            // the corners in cyclic order 0 1 3 2
            static const unsigned int ring[4] = {0, 1, 3, 2};
            const Point<2>           &p       = vertices[v[ring[i]]];
            const Point<2>           &a       = vertices[v[ring[(i + 1) % 4]]];
            const Point<2>           &b       = vertices[v[ring[(i + 3) % 4]]];
            const double sn = (a - p)[0] * (b - p)[1] - (a - p)[1] * (b - p)[0];
            if (!(sn > 0.05 * (a - p).norm() * (b - p).norm()))
              throw InputError(
                "the graded mesh ('Mesh/Generator' = graded) has a "
                "degenerate cell at (" +
                Utilities::to_string(p[0]) + ", " + Utilities::to_string(p[1]) +
                ") m (a corner angle below 3 degrees or above 177); "
                "coarsen the 'Mesh/Graded ...' sizes");
          }
      }
    GridTools::consistently_order_cells(cells);
    tria.clear();
    tria.create_triangulation(vertices, cells, SubCellData());
    assign_boundary_ids(g, tria);
  }
} // namespace Suture
