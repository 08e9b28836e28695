#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/trilinos_vector.h>

#include <suture/io/diagnostics.h>
#include <suture/mesh/geometry.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace Suture
{
  using namespace dealii;

  template <int dim, class VectorType>
  std::vector<StitchForce<dim>>
  stitch_forces(const std::vector<TieLine>      &lines,
                const std::vector<unsigned int> &sites,
                const VectorType                &f,
                const VectorType                &u)
  {
    std::vector<StitchForce<dim>> out;
    for (const unsigned int k : sites)
      {
        StitchForce<dim>                                           s;
        std::set<std::pair<unsigned int, types::global_dof_index>> partners;
        s.site = k;
        for (const TieLine &line : lines)
          if (line.site == k)
            {
              s.direction[line.component] += line.reference_gap;
              s.on_left[line.component] += f(line.dof);
              for (const auto &p : line.partners)
                partners.emplace(line.component, p.first);
              s.gap =
                std::max(s.gap, std::abs(line.offset(u) - line.reference_gap));
            }
        for (const auto &[c, j] : partners)
          s.on_right[c] += f(j);
        const double across = s.direction.norm();
        if (across > 0)
          s.direction /= across;
        else
          s.direction[0] = 1;
        s.tension = s.on_left * s.direction;
        out.push_back(s);
      }
    return out;
  }

  template <int dim>
  NodalGeometry<dim>::NodalGeometry(const Mapping<dim>    &mapping,
                                    const DoFHandler<dim> &dof_handler,
                                    const Tensor<1, 2>    &across)
    : NodalGeometry(mapping, dof_handler, std::vector<Tensor<1, 2>>{across})
  {}

  template <int dim>
  NodalGeometry<dim>::NodalGeometry(const Mapping<dim>    &mapping,
                                    const DoFHandler<dim> &dof_handler,
                                    const std::vector<Tensor<1, 2>> &across)
    : across(across)
    , left(std::max<std::size_t>(across.size(), 1))
    , right(std::max<std::size_t>(across.size(), 1))
  {
    if (this->across.empty())
      this->across.push_back(Tensor<1, 2>({1., 0.}));
    for (const Tensor<1, 2> &a : this->across)
      along.push_back(Tensor<1, 2>({-a[1], a[0]}));
    // the nodes of this rank's cells, packed as dim coordinates, dim DoFs
    // and the flanks it is on (bit 2 w: the left face of wound w, bit
    // 2 w + 1 its right face), then gathered from every rank
    const FiniteElement<dim>            &fe = dof_handler.get_fe();
    FEValues<dim>                        fe_values(mapping,
                            fe,
                            Quadrature<dim>(fe.get_unit_support_points()),
                            update_quadrature_points);
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    std::vector<double>                  mine;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          cell->get_dof_indices(dofs);
          std::map<unsigned int, Node> per_base_index;
          for (unsigned int i = 0; i < dofs.size(); ++i)
            {
              const auto [c, b]         = fe.system_to_component_index(i);
              per_base_index[b].X       = fe_values.quadrature_point(i);
              per_base_index[b].dofs[c] = dofs[i];
            }
          std::map<types::global_dof_index, int> flank_of;
          for (const auto f : cell->face_indices())
            if (cell->face(f)->at_boundary() &&
                BoundaryIds::wound_side(cell->face(f)->boundary_id()) != 0 &&
                BoundaryIds::wound_of(cell->face(f)->boundary_id()) <
                  left.size())
              {
                const auto id = cell->face(f)->boundary_id();
                for (unsigned int i = 0; i < fe.n_dofs_per_face(); ++i)
                  if (fe.face_system_to_component_index(i).first == 0)
                    flank_of[dofs[fe.face_to_cell_index(i, f)]] |=
                      1 << (2 * BoundaryIds::wound_of(id) +
                            BoundaryIds::wound_side(id) - 1);
              }
          for (const auto &[b, node] : per_base_index)
            {
              for (unsigned int c = 0; c < dim; ++c)
                mine.push_back(node.X[c]);
              for (unsigned int c = 0; c < dim; ++c)
                mine.push_back(node.dofs[c]);
              const auto it = flank_of.find(node.dofs[0]);
              mine.push_back(it == flank_of.end() ? 0 : it->second);
            }
        }

    std::map<types::global_dof_index, Node> by_first_dof;
    std::map<types::global_dof_index, int>  flank_of;
    double                                  extent = 0;
    for (const auto &theirs :
         Utilities::MPI::all_gather(dof_handler.get_communicator(), mine))
      for (std::size_t k = 0; k + 2 * dim < theirs.size(); k += 2 * dim + 1)
        {
          Node node;
          for (unsigned int c = 0; c < dim; ++c)
            {
              node.X[c]    = theirs[k + c];
              node.dofs[c] = types::global_dof_index(theirs[k + dim + c]);
            }
          const int flank = int(theirs[k + 2 * dim]);
          flank_of[node.dofs[0]] |= flank;
          by_first_dof[node.dofs[0]] = node;
          extent                     = std::max(extent, node.X.norm());
        }
    tolerance = 1e-9 * extent;
    for (const auto &[d, node] : by_first_dof)
      {
        nodes.push_back(node);
        const auto it = flank_of.find(d);
        if (it != flank_of.end())
          for (unsigned int w = 0; w < left.size(); ++w)
            {
              if (it->second & (1 << (2 * w)))
                left[w].push_back(node);
              if (it->second & (1 << (2 * w + 1)))
                right[w].push_back(node);
            }
      }
    std::sort(nodes.begin(), nodes.end(), [](const Node &a, const Node &b) {
      return a.X[0] < b.X[0];
    });
    // per layer, along the wound
    const double tol = tolerance;
    for (unsigned int w = 0; w < left.size(); ++w)
      {
        const Tensor<1, 2> &a        = along[w];
        const auto          by_layer = [&](const Node &p, const Node &q) {
          if (dim == 3 && std::abs(p.X[dim - 1] - q.X[dim - 1]) > tol)
            return p.X[dim - 1] < q.X[dim - 1];
          return p.X[0] * a[0] + p.X[1] * a[1] < q.X[0] * a[0] + q.X[1] * a[1];
        };
        std::sort(left[w].begin(), left[w].end(), by_layer);
        std::sort(right[w].begin(), right[w].end(), by_layer);
      }
  }

  template <int dim>
  const typename NodalGeometry<dim>::Node *
  NodalGeometry<dim>::find(const Point<dim> &p) const
  {
    auto it = std::lower_bound(nodes.begin(),
                               nodes.end(),
                               p[0] - tolerance,
                               [](const Node &n, const double x) {
                                 return n.X[0] < x;
                               });
    for (; it != nodes.end() && it->X[0] <= p[0] + tolerance; ++it)
      if (it->X.distance(p) <= tolerance)
        return &*it;
    return nullptr;
  }

  template <int dim>
  Tensor<1, dim>
  NodalGeometry<dim>::nodal_displacement(const Vector<double> &u,
                                         const Point<dim>     &p) const
  {
    const Node *n = find(p);
    AssertThrow(n != nullptr, ExcMessage("no node at the requested point"));
    Tensor<1, dim> d;
    for (unsigned int c = 0; c < dim; ++c)
      d[c] = u[n->dofs[c]];
    return d;
  }

  template <int dim>
  double
  NodalGeometry<dim>::symmetry_defect(const Vector<double> &u,
                                      const double          x_mirror) const
  {
    double defect = 0, scale = 0;
    for (const Node &n : nodes)
      {
        Point<dim> m      = n.X;
        m[0]              = 2 * x_mirror - n.X[0];
        const Node *image = find(m);
        if (image == nullptr)
          return -1;
        for (unsigned int c = 0; c < dim; ++c)
          {
            const double sign = c == 0 ? 1.0 : -1.0;
            defect =
              std::max(defect,
                       std::abs(u[n.dofs[c]] + sign * u[image->dofs[c]]));
            scale = std::max(scale, std::abs(u[n.dofs[c]]));
          }
      }
    return scale > 0 ? defect / scale : 0.0;
  }

  template <int dim>
  double
  NodalGeometry<dim>::flank_overlap(const Vector<double> &u) const
  {
    double worst = 0;
    for (unsigned int w = 0; w < left.size(); ++w)
      worst = std::max(worst, flank_overlap(u, w));
    return worst;
  }

  template <int dim>
  double
  NodalGeometry<dim>::flank_overlap(const Vector<double> &u,
                                    const unsigned int    wound) const
  {
    const Tensor<1, 2> &across = this->across[wound];
    const Tensor<1, 2> &along  = this->along[wound];
    const auto         &left   = this->left[wound];
    const auto         &right  = this->right[wound];
    // the deformed point in the coordinates (across, along) of the wound
    const auto deformed = [&](const Node &n) {
      Point<dim> x = n.X;
      for (unsigned int c = 0; c < dim; ++c)
        x[c] += u[n.dofs[c]];
      Point<2> w;
      w[0] = x[0] * across[0] + x[1] * across[1];
      w[1] = x[0] * along[0] + x[1] * along[1];
      return w;
    };
    const double tol        = tolerance;
    const auto   same_layer = [tol](const Node &a, const Node &b) {
      return dim == 2 || std::abs(a.X[dim - 1] - b.X[dim - 1]) <= tol;
    };

    // how far the nodes of `a` reach past the polyline of `b`, where
    // `sign` = +1 when b's tissue lies further across
    const auto overlap = [&](const std::vector<Node> &a,
                             const std::vector<Node> &b,
                             const double             sign) {
      double worst = 0;
      for (const Node &na : a)
        {
          const Point<2> p    = deformed(na);
          double         best = std::numeric_limits<double>::max();
          for (unsigned int j = 0; j + 1 < b.size(); ++j)
            {
              if (!same_layer(na, b[j]) || !same_layer(b[j], b[j + 1]))
                continue;
              const Point<2> q0 = deformed(b[j]), q1 = deformed(b[j + 1]);
              const double   lo = std::min(q0[1], q1[1]);
              const double   hi = std::max(q0[1], q1[1]);
              if (p[1] < lo || p[1] > hi || hi - lo <= 0)
                continue;
              const double x =
                q0[0] + (q1[0] - q0[0]) * (p[1] - q0[1]) / (q1[1] - q0[1]);
              const double d = sign * (p[0] - x);
              if (std::abs(d) < std::abs(best))
                best = d;
            }
          if (best != std::numeric_limits<double>::max())
            worst = std::max(worst, best);
        }
      return worst;
    };
    return std::max(overlap(left, right, +1.0), overlap(right, left, -1.0));
  }

  template <int dim>
  double
  NodalGeometry<dim>::mirror_overlap(const Vector<double> &u,
                                     const double          x_mirror) const
  {
    double worst = 0;
    for (const Node &n : left[0])
      worst = std::max(worst, 2 * (n.X[0] + u[n.dofs[0]] - x_mirror));
    return worst;
  }

  template <int dim, class VectorType>
  std::pair<Tensor<1, dim>, double>
  support_reaction(const DoFHandler<dim>           &dof_handler,
                   const AffineConstraints<double> &supports,
                   const VectorType                &f)
  {
    const FiniteElement<dim> &fe    = dof_handler.get_fe();
    const IndexSet           &owned = dof_handler.locally_owned_dofs();
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    std::vector<bool>                    seen(dof_handler.n_dofs(), false);
    Tensor<1, dim>                       sum;
    double                               scale = 0;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(dofs);
          for (unsigned int i = 0; i < dofs.size(); ++i)
            if (!seen[dofs[i]] && owned.is_element(dofs[i]) &&
                supports.is_constrained(dofs[i]))
              {
                seen[dofs[i]] = true;
                sum[fe.system_to_component_index(i).first] += f(dofs[i]);
                scale += std::abs(f(dofs[i]));
              }
        }
    const MPI_Comm comm = dof_handler.get_communicator();
    return {Utilities::MPI::sum(sum, comm), Utilities::MPI::sum(scale, comm)};
  }

  template <int dim, class VectorType>
  Tensor<1, dim>
  boundary_reaction(const DoFHandler<dim>           &dof_handler,
                    const AffineConstraints<double> &supports,
                    const VectorType                &f,
                    const types::boundary_id         id,
                    const std::array<bool, 3>       &held)
  {
    const FiniteElement<dim> &fe    = dof_handler.get_fe();
    const IndexSet           &owned = dof_handler.locally_owned_dofs();
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_face());
    std::set<types::global_dof_index>    seen;
    Tensor<1, dim>                       sum;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned() && cell->at_boundary())
        for (const unsigned int face : cell->face_indices())
          if (cell->face(face)->at_boundary() &&
              cell->face(face)->boundary_id() == id)
            {
              cell->face(face)->get_dof_indices(dofs);
              for (unsigned int i = 0; i < dofs.size(); ++i)
                {
                  const unsigned int c =
                    fe.face_system_to_component_index(i).first;
                  if (held[c] && owned.is_element(dofs[i]) &&
                      supports.is_constrained(dofs[i]) &&
                      seen.insert(dofs[i]).second)
                    sum[c] += f(dofs[i]);
                }
            }
    return Utilities::MPI::sum(sum, dof_handler.get_communicator());
  }

  template class NodalGeometry<2>;
  template class NodalGeometry<3>;
#define SUTURE_INSTANTIATE(dim, VectorType)                                    \
  template std::vector<StitchForce<dim>> stitch_forces(                        \
    const std::vector<TieLine> &,                                              \
    const std::vector<unsigned int> &,                                         \
    const VectorType &,                                                        \
    const VectorType &);                                                       \
  template std::pair<Tensor<1, dim>, double> support_reaction(                 \
    const DoFHandler<dim> &,                                                   \
    const AffineConstraints<double> &,                                         \
    const VectorType &);                                                       \
  template Tensor<1, dim> boundary_reaction(const DoFHandler<dim> &,           \
                                            const AffineConstraints<double> &, \
                                            const VectorType &,                \
                                            const types::boundary_id,          \
                                            const std::array<bool, 3> &);
  SUTURE_INSTANTIATE(2, Vector<double>)
  SUTURE_INSTANTIATE(3, Vector<double>)
  SUTURE_INSTANTIATE(2, TrilinosWrappers::MPI::Vector)
  SUTURE_INSTANTIATE(3, TrilinosWrappers::MPI::Vector)
#undef SUTURE_INSTANTIATE
} // namespace Suture
