#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/trilinos_vector.h>

#include <suture/diagnostics.h>
#include <suture/geometry.h>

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
    : across(across)
    , along({-across[1], across[0]})
  {
    // the nodes of this rank's cells, packed as dim coordinates, dim DoFs
    // and a flank flag (1 left, 2 right), then gathered from every rank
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
          std::set<types::global_dof_index> on_left, on_right;
          for (const auto f : cell->face_indices())
            if (cell->face(f)->at_boundary() &&
                (cell->face(f)->boundary_id() == BoundaryIds::left_flank ||
                 cell->face(f)->boundary_id() == BoundaryIds::right_flank))
              {
                const bool is_left =
                  cell->face(f)->boundary_id() == BoundaryIds::left_flank;
                for (unsigned int i = 0; i < fe.n_dofs_per_face(); ++i)
                  if (fe.face_system_to_component_index(i).first == 0)
                    (is_left ? on_left : on_right)
                      .insert(dofs[fe.face_to_cell_index(i, f)]);
              }
          for (const auto &[b, node] : per_base_index)
            {
              for (unsigned int c = 0; c < dim; ++c)
                mine.push_back(node.X[c]);
              for (unsigned int c = 0; c < dim; ++c)
                mine.push_back(node.dofs[c]);
              mine.push_back((on_left.count(node.dofs[0]) ? 1 : 0) +
                             (on_right.count(node.dofs[0]) ? 2 : 0));
            }
        }

    std::map<types::global_dof_index, Node> by_first_dof;
    std::set<types::global_dof_index>       on_left, on_right;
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
          if (flank & 1)
            on_left.insert(node.dofs[0]);
          if (flank & 2)
            on_right.insert(node.dofs[0]);
          by_first_dof[node.dofs[0]] = node;
          extent                     = std::max(extent, node.X.norm());
        }
    tolerance = 1e-9 * extent;
    for (const auto &[d, node] : by_first_dof)
      {
        nodes.push_back(node);
        if (on_left.count(d))
          left.push_back(node);
        if (on_right.count(d))
          right.push_back(node);
      }
    std::sort(nodes.begin(), nodes.end(), [](const Node &a, const Node &b) {
      return a.X[0] < b.X[0];
    });
    // per layer, along the wound
    const double tol      = tolerance;
    const auto   by_layer = [&](const Node &a, const Node &b) {
      if (dim == 3 && std::abs(a.X[dim - 1] - b.X[dim - 1]) > tol)
        return a.X[dim - 1] < b.X[dim - 1];
      return a.X[0] * along[0] + a.X[1] * along[1] <
             b.X[0] * along[0] + b.X[1] * along[1];
    };
    std::sort(left.begin(), left.end(), by_layer);
    std::sort(right.begin(), right.end(), by_layer);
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
    for (const Node &n : left)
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
