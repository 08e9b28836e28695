// The curved faces of a gmsh file scene as deal.II manifolds (see
// cad_manifold.h).

#include <suture/mesh/cad_manifold.h>

#include <gmsh.h>

#include <array>
#include <atomic>
#include <cmath>
#include <map>

namespace Suture
{
  using namespace dealii;

  namespace
  {
    std::atomic<unsigned int> failed_projections{0};
  }

  unsigned int
  n_failed_projections()
  {
    return failed_projections;
  }

  std::string
  failed_projections_warning(const MPI_Comm comm)
  {
    static unsigned int reported = 0;
    const unsigned int  failed =
      dealii::Utilities::MPI::max(n_failed_projections(), comm);
    std::string warning;
    if (failed > reported)
      warning = "Warning: " + std::to_string(failed - reported) +
                " new points of the mesh file's curved faces could not be "
                "projected onto them (gmsh found no closest point near "
                "them); they stay on the coarse mesh's flat facets, and "
                "refinement there does not approach the file's geometry.";
    reported = failed;
    return warning;
  }

  template <int dim>
  CadManifold<dim>::CadManifold(const std::string &model,
                                const int          entity_dim,
                                const int          tag)
    : model(model)
    , entity_dim(entity_dim)
    , tag(tag)
  {}

  template <int dim>
  std::unique_ptr<Manifold<dim>>
  CadManifold<dim>::clone() const
  {
    return std::make_unique<CadManifold<dim>>(model, entity_dim, tag);
  }

  template <int dim>
  Point<dim>
  CadManifold<dim>::project_to_manifold(
    const ArrayView<const Point<dim>> &surrounding_points,
    const Point<dim>                  &candidate) const
  {
    double spread = 0;
    for (const Point<dim> &p : surrounding_points)
      spread = std::max(spread, p.distance(candidate));
    std::vector<double> x(3, 0.), closest, parameters;
    for (unsigned int d = 0; d < dim; ++d)
      x[d] = candidate[d];
    try
      {
        gmsh::model::setCurrent(model);
        gmsh::model::getClosestPoint(entity_dim, tag, x, closest, parameters);
      }
    catch (...)
      {
        closest.clear();
      }
    Point<dim> out;
    for (unsigned int d = 0; d < dim && closest.size() == 3; ++d)
      out[d] = closest[d];
    if (closest.size() != 3 || !(out.distance(candidate) <= spread))
      {
        ++failed_projections;
        return candidate;
      }
    return out;
  }

  template <int dim>
  unsigned int
  attach_cad_manifolds(const std::string &model, Triangulation<dim> &tria)
  {
    gmsh::model::setCurrent(model);
    // the scene's size, for a tolerance on the faces' centres
    double                size = 0;
    std::array<double, 3> lo, hi;
    gmsh::model::getBoundingBox(
      -1, -1, lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]);
    for (unsigned int d = 0; d < 3; ++d)
      size = std::max(size, hi[d] - lo[d]);
    const double tol = 1e-9 * size;
    using Key        = std::array<long long, 3>;
    const auto key   = [tol](const std::array<double, 3> &x) {
      return Key{{std::llround(x[0] / tol),
                  std::llround(x[1] / tol),
                  std::llround(x[2] / tol)}};
    };

    // the centres of gmsh's boundary elements on each curved entity
    std::map<Key, int> entity_at;
    std::vector<int>   curved;
    gmsh::vectorpair   entities;
    gmsh::model::getEntities(entities, dim - 1);
    const unsigned int n_corners = dim == 2 ? 2 : 4;
    for (const auto &[d, tag] : entities)
      {
        std::string type;
        gmsh::model::getType(d, tag, type);
        if (type == "Line" || type == "Plane" || type.rfind("Discrete", 0) == 0)
          continue;
        std::vector<int>                      types;
        std::vector<std::vector<std::size_t>> elements, nodes;
        gmsh::model::mesh::getElements(types, elements, nodes, d, tag);
        std::vector<std::size_t> node_tags;
        std::vector<double>      coords, parametric;
        gmsh::model::mesh::getNodes(
          node_tags, coords, parametric, d, tag, true, false);
        std::map<std::size_t, std::array<double, 3>> at;
        for (std::size_t i = 0; i < node_tags.size(); ++i)
          at[node_tags[i]] = {
            {coords[3 * i], coords[3 * i + 1], coords[3 * i + 2]}};
        bool any = false;
        for (std::size_t t = 0; t < types.size(); ++t)
          {
            std::string         name;
            int                 element_dim, order, n_nodes, n_primary;
            std::vector<double> local;
            gmsh::model::mesh::getElementProperties(
              types[t], name, element_dim, order, n_nodes, local, n_primary);
            for (std::size_t e = 0; e < elements[t].size(); ++e)
              {
                std::array<double, 3> c{{0, 0, 0}};
                for (unsigned int v = 0; v < n_corners; ++v)
                  for (unsigned int i = 0; i < 3; ++i)
                    c[i] += at[nodes[t][n_nodes * e + v]][i] / n_corners;
                entity_at[key(c)] = curved.size();
                any               = true;
              }
          }
        if (any)
          curved.push_back(tag);
      }
    if (curved.empty())
      return 0;

    for (unsigned int k = 0; k < curved.size(); ++k)
      tria.set_manifold(k, CadManifold<dim>(model, dim - 1, curved[k]));
    for (const auto &cell : tria.active_cell_iterators())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary())
          {
            std::array<double, 3> c{{0, 0, 0}};
            for (unsigned int d = 0; d < dim; ++d)
              c[d] = face->center()[d];
            const Key k = key(c);
            // the centres agree to round-off: look at the neighbouring keys
            for (long long i = -1; i <= 1; ++i)
              for (long long j = -1; j <= 1; ++j)
                for (long long l = -1; l <= 1; ++l)
                  {
                    const auto it =
                      entity_at.find(Key{{k[0] + i, k[1] + j, k[2] + l}});
                    if (it != entity_at.end())
                      face->set_all_manifold_ids(it->second);
                  }
          }
    return curved.size();
  }

  template class CadManifold<2>;
  template class CadManifold<3>;
  template unsigned int
  attach_cad_manifolds(const std::string &, Triangulation<2> &);
  template unsigned int
  attach_cad_manifolds(const std::string &, Triangulation<3> &);
} // namespace Suture
