#include <deal.II/base/exceptions.h>

#include <suture/stitches.h>

#include <algorithm>
#include <set>

namespace Suture
{
  using namespace dealii;

  template <int dim>
  std::vector<StitchSite>
  locate_stitch_sites(const Triangulation<dim> &tria, const VWound &g)
  {
    const double                        tol = 1e-9 * g.length;
    std::vector<StitchSite>             sites(g.n_sites);
    std::vector<std::set<unsigned int>> left(g.n_sites), right(g.n_sites);
    for (unsigned int k = 1; k <= g.n_sites; ++k)
      {
        sites[k - 1].k              = k;
        sites[k - 1].left_position  = g.stitch_site(Flank::left, k);
        sites[k - 1].right_position = g.stitch_site(Flank::right, k);
      }

    const auto in_plane = [](const Point<dim> &p) {
      return Point<2>(p[0], p[1]);
    };
    for (const auto &cell : tria.active_cell_iterators())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary() &&
            (face->boundary_id() == BoundaryIds::left_flank ||
             face->boundary_id() == BoundaryIds::right_flank))
          {
            const bool is_left = face->boundary_id() == BoundaryIds::left_flank;
            for (const unsigned int v : face->vertex_indices())
              {
                const Point<2> p = in_plane(face->vertex(v));
                for (unsigned int k = 0; k < g.n_sites; ++k)
                  {
                    const Point<2> &s = is_left ? sites[k].left_position :
                                                  sites[k].right_position;
                    if (p.distance(s) < tol)
                      (is_left ? left : right)[k].insert(face->vertex_index(v));
                  }
              }
          }

    const auto sorted_by_z = [&](const std::set<unsigned int> &vs) {
      std::vector<unsigned int> out(vs.begin(), vs.end());
      if (dim == 3)
        std::sort(out.begin(), out.end(), [&](unsigned int a, unsigned int b) {
          return tria.get_vertices()[a][dim - 1] <
                 tria.get_vertices()[b][dim - 1];
        });
      return out;
    };
    for (unsigned int k = 0; k < g.n_sites; ++k)
      {
        AssertThrow(!left[k].empty() && !right[k].empty(),
                    ExcMessage("stitch site " + std::to_string(k + 1) +
                               " is not a vertex of both flanks of the mesh"));
        AssertThrow(left[k].size() == right[k].size(),
                    ExcMessage("stitch site " + std::to_string(k + 1) +
                               " has different vertex counts on the flanks"));
        sites[k].left_vertices  = sorted_by_z(left[k]);
        sites[k].right_vertices = sorted_by_z(right[k]);
      }
    return sites;
  }

  template std::vector<StitchSite>
  locate_stitch_sites(const Triangulation<2> &, const VWound &);
  template std::vector<StitchSite>
  locate_stitch_sites(const Triangulation<3> &, const VWound &);
} // namespace Suture
