// The part of the tangent's sparsity pattern the contact needs: the pairs
// of faces that may meet, found by an R-tree search over the faces'
// deformed boxes, and the couplings of their DoFs.
#include <deal.II/base/bounding_box.h>
#include <deal.II/numerics/rtree.h>

#include <suture/assembly/contact.h>
#include <suture/solver/linear_algebra.h>

#include <algorithm>
#include <iterator>

namespace Suture
{
  using namespace dealii;

  template <int dim>
  template <class VectorType>
  std::size_t
  ContactPair<dim>::add_nearby_faces(const VectorType &u,
                                     FacePairs        &pairs,
                                     const double      reach) const
  {
    if (pairs.empty())
      pairs.resize(faces.size());
    Assert(pairs.size() == faces.size(), ExcInternalError());
    // each face's deformed nodes' box, widened by reach times the
    // diagonal of its reference nodes' box (a curved Q2 face bulges out of
    // its nodes' box by a fraction of that)
    std::vector<BoundingBox<dim>> boxes;
    boxes.reserve(faces.size());
    std::vector<Point<dim>> x;
    for (const Face &face : faces)
      {
        x.resize(face.X.size());
        for (unsigned int a = 0; a < face.X.size(); ++a)
          for (unsigned int c = 0; c < dim; ++c)
            x[a][c] =
              face.X[a][c] + face.component_sign(c) * u[face.dofs[a][c]];
        const BoundingBox<dim> reference(face.X);
        BoundingBox<dim>       box(x);
        box.extend(reach * reference.get_boundary_points().first.distance(
                             reference.get_boundary_points().second));
        boxes.push_back(box);
      }
    namespace bgi                  = boost::geometry::index;
    const auto                tree = pack_rtree_of_indices(boxes);
    std::vector<unsigned int> found;
    std::size_t               added = 0;
    for (unsigned int f = 0; f < faces.size(); ++f)
      {
        found.clear();
        for (const auto g :
             tree | bgi::adaptors::queried(bgi::intersects(boxes[f])))
          if (g != f && (self_contact || faces[g].surface != faces[f].surface))
            found.push_back(g);
        std::sort(found.begin(), found.end());
        std::vector<unsigned int> &paired = pairs[f], merged;
        std::set_union(paired.begin(),
                       paired.end(),
                       found.begin(),
                       found.end(),
                       std::back_inserter(merged));
        added += merged.size() - paired.size();
        paired.swap(merged);
      }
    return added;
  }

  template <int dim>
  void
  ContactPair<dim>::add_couplings(DynamicSparsityPattern          &dsp,
                                  const AffineConstraints<double> &constraints,
                                  const FacePairs                 &pairs) const
  {
    Assert(pairs.size() == faces.size(), ExcInternalError());
    // distributed: the rows this rank stores (every surface DoF is one)
    const IndexSet                      &rows = dsp.row_index_set();
    std::vector<types::global_dof_index> coupled;
    // the pairs are symmetric: each once
    for (unsigned int f = 0; f < faces.size(); ++f)
      for (const unsigned int g : pairs[f])
        if (g > f)
          {
            coupled.clear();
            for (const Face *face : {&faces[f], &faces[g]})
              for (const auto &node : face->dofs)
                for (const auto d : node)
                  {
                    coupled.push_back(d);
                    if (const auto *entries =
                          constraints.get_constraint_entries(d))
                      for (const auto &e : *entries)
                        coupled.push_back(e.first);
                  }
            std::sort(coupled.begin(), coupled.end());
            coupled.erase(std::unique(coupled.begin(), coupled.end()),
                          coupled.end());
            for (const auto i : coupled)
              if (rows.size() == 0 || rows.is_element(i))
                dsp.add_entries(i, coupled.begin(), coupled.end(), true);
          }
  }

  template void
  ContactPair<2>::add_couplings(DynamicSparsityPattern &,
                                const AffineConstraints<double> &,
                                const FacePairs &) const;
  template void
  ContactPair<3>::add_couplings(DynamicSparsityPattern &,
                                const AffineConstraints<double> &,
                                const FacePairs &) const;
#define SUTURE_INSTANTIATE(dim, LA)                                           \
  template std::size_t ContactPair<dim>::add_nearby_faces(const LA::Vector &, \
                                                          FacePairs &,        \
                                                          const double) const;
  SUTURE_INSTANTIATE(2, SerialAlgebra)
  SUTURE_INSTANTIATE(3, SerialAlgebra)
  SUTURE_INSTANTIATE(2, DistributedAlgebra)
  SUTURE_INSTANTIATE(3, DistributedAlgebra)
#undef SUTURE_INSTANTIATE
} // namespace Suture
