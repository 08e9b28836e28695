// The state carried to a refined mesh made admissible where it is not
// (admissible_state.h).
#include <deal.II/base/geometry_info.h>
#include <deal.II/base/mpi.h>
#include <deal.II/fe/fe_values.h>

#include <suture/adaptivity/admissible_state.h>
#include <suture/solver/linear_algebra.h>

#include <algorithm>

namespace Suture
{
  using namespace dealii;

  template <int dim, class VectorType>
  Flattening
  flatten_inverted_cells(const Mapping<dim>                        &mapping,
                         const DoFHandler<dim>                     &dofs,
                         const Quadrature<dim>                     &quadrature,
                         const AffineConstraints<double>           &held,
                         const AffineConstraints<double>           &hanging,
                         const std::function<const VectorType &()> &read,
                         VectorType                                &u,
                         const unsigned int                         max_rounds)
  {
    const FiniteElement<dim> &fe = dofs.get_fe();
    FEValues<dim>             values(mapping, fe, quadrature, update_gradients);
    const FEValuesExtractors::Vector     displacement(0);
    std::vector<Tensor<2, dim>>          grad_u(quadrature.size());
    std::vector<types::global_dof_index> local(fe.n_dofs_per_cell());
    std::vector<bool> flat(dofs.get_triangulation().n_active_cells());
    const MPI_Comm    comm = dofs.get_communicator();
    // the owned cells flattened so far
    unsigned int flat_owned = 0;
    Flattening   result;
    for (unsigned int round = 0;; ++round)
      {
        const VectorType &g = read();
        // the inverted cells, owned and ghost
        unsigned int inverted = 0;
        for (const auto &cell : dofs.active_cell_iterators())
          if (cell->is_locally_owned() || cell->is_ghost())
            {
              values.reinit(cell);
              values[displacement].get_function_gradients(g, grad_u);
              const bool bad =
                std::any_of(grad_u.begin(),
                            grad_u.end(),
                            [](const Tensor<2, dim> &H) {
                              Tensor<2, dim> F = H;
                              for (unsigned int d = 0; d < dim; ++d)
                                F[d][d] += 1;
                              return !(determinant(F) > 0);
                            });
              if (bad && cell->is_locally_owned())
                {
                  ++inverted;
                  if (!flat[cell->active_cell_index()])
                    ++flat_owned;
                }
              if (bad)
                flat[cell->active_cell_index()] = true;
            }
        inverted = Utilities::MPI::sum(inverted, comm);
        if (inverted == 0)
          return result;
        if (round == max_rounds)
          {
            result.admissible = false;
            return result;
          }
        // every flattened cell's DoFs from its vertex values (the FE_Q
        // base's first 2^dim DoFs)
        std::vector<std::pair<types::global_dof_index, double>> set;
        for (const auto &cell : dofs.active_cell_iterators())
          if ((cell->is_locally_owned() || cell->is_ghost()) &&
              flat[cell->active_cell_index()])
            {
              cell->get_dof_indices(local);
              for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
                {
                  if (!u.locally_owned_elements().is_element(local[i]) ||
                      held.is_constrained(local[i]))
                    continue;
                  const unsigned int c = fe.system_to_component_index(i).first;
                  const Point<dim>   p = fe.unit_support_point(i);
                  double             v = 0;
                  for (const unsigned int vertex :
                       GeometryInfo<dim>::vertex_indices())
                    v += GeometryInfo<dim>::d_linear_shape_function(p, vertex) *
                         g[local[fe.component_to_system_index(c, vertex)]];
                  set.emplace_back(local[i], v);
                }
            }
        for (const auto &[dof, v] : set)
          u[dof] = v;
        u.compress(VectorOperation::insert);
        hanging.distribute(u);
        result.cells  = Utilities::MPI::sum(flat_owned, comm);
        result.rounds = round + 1;
      }
  }

#define SUTURE_INSTANTIATE(dim, LA)                            \
  template Flattening flatten_inverted_cells<dim, LA::Vector>( \
    const Mapping<dim> &,                                      \
    const DoFHandler<dim> &,                                   \
    const Quadrature<dim> &,                                   \
    const AffineConstraints<double> &,                         \
    const AffineConstraints<double> &,                         \
    const std::function<const LA::Vector &()> &,               \
    LA::Vector &,                                              \
    const unsigned int);
  SUTURE_INSTANTIATE(2, SerialAlgebra)
  SUTURE_INSTANTIATE(3, SerialAlgebra)
  SUTURE_INSTANTIATE(2, DistributedAlgebra)
  SUTURE_INSTANTIATE(3, DistributedAlgebra)
#undef SUTURE_INSTANTIATE
} // namespace Suture
