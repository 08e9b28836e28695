// Viscous stabilisation of the quasi-static load steps (stabilization.h).
#include <deal.II/base/mpi.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <suture/solver/linear_algebra.h>
#include <suture/solver/stabilization.h>

namespace Suture
{
  using namespace dealii;

  namespace
  {
    template <class VectorType>
    MPI_Comm
    communicator_of(const VectorType &v)
    {
      if constexpr (std::is_same_v<VectorType, Vector<double>>)
        {
          (void)v;
          return MPI_COMM_SELF;
        }
      else
        return v.get_mpi_communicator();
    }
  } // namespace

  template <class VectorType>
  template <class MatrixType>
  double
  ViscousDamping<VectorType>::add_to(const VectorType                &u,
                                     const AffineConstraints<double> &c,
                                     VectorType                      &rhs,
                                     MatrixType *tangent) const
  {
    double potential = 0;
    for (const auto i : u.locally_owned_elements())
      {
        const double m = (*mass)(i);
        if (m == 0 || c.is_constrained(i))
          continue;
        const double d = u(i) - (*start)(i);
        rhs(i) -= coefficient * m * d;
        potential += 0.5 * coefficient * m * d * d;
        if (tangent != nullptr)
          tangent->add(i, i, coefficient * m);
      }
    rhs.compress(VectorOperation::add);
    if (tangent != nullptr)
      tangent->compress(VectorOperation::add);
    return Utilities::MPI::sum(potential, communicator_of(u));
  }

  template <class VectorType>
  double
  ViscousDamping<VectorType>::dissipation(const VectorType &u) const
  {
    VectorType d = u;
    d -= *start;
    return coefficient * mass_norm_squared(*mass, d);
  }

  template <int dim, class VectorType>
  void
  diagonal_mass(const Mapping<dim>    &mapping,
                const DoFHandler<dim> &dofs,
                const Quadrature<dim> &quadrature,
                VectorType            &mass)
  {
    const FiniteElement<dim>            &fe = dofs.get_fe();
    FEValues<dim>                        values(mapping,
                         fe,
                         quadrature,
                         update_values | update_JxW_values);
    const FEValuesExtractors::Vector     displacement(0);
    std::vector<types::global_dof_index> local(fe.n_dofs_per_cell());
    Vector<double>                       cell_mass(fe.n_dofs_per_cell());
    // every owned DoF from all of its cells, the ghost cells included
    // (each rank sums its own entries: no communication)
    const IndexSet owned = mass.locally_owned_elements();
    mass                 = 0;
    for (const auto &cell : dofs.active_cell_iterators())
      if (!cell->is_artificial())
        {
          values.reinit(cell);
          cell_mass = 0;
          for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
            for (unsigned int q = 0; q < quadrature.size(); ++q)
              {
                const Tensor<1, dim> phi = values[displacement].value(i, q);
                cell_mass(i) += (phi * phi) * values.JxW(q);
              }
          cell->get_dof_indices(local);
          for (unsigned int i = 0; i < local.size(); ++i)
            if (owned.is_element(local[i]))
              mass(local[i]) += cell_mass(i);
        }
    mass.compress(VectorOperation::add);
  }

  template <class VectorType>
  double
  mass_norm_squared(const VectorType &mass, const VectorType &v)
  {
    double s = 0;
    for (const auto i : v.locally_owned_elements())
      s += mass(i) * v(i) * v(i);
    return Utilities::MPI::sum(s, communicator_of(v));
  }

#define SUTURE_INSTANTIATE(LA)                                        \
  template struct ViscousDamping<LA::Vector>;                         \
  template double ViscousDamping<LA::Vector>::add_to<LA::Matrix>(     \
    const LA::Vector &,                                               \
    const AffineConstraints<double> &,                                \
    LA::Vector &,                                                     \
    LA::Matrix *) const;                                              \
  template void   diagonal_mass<2, LA::Vector>(const Mapping<2> &,    \
                                             const DoFHandler<2> &, \
                                             const Quadrature<2> &, \
                                             LA::Vector &);         \
  template void   diagonal_mass<3, LA::Vector>(const Mapping<3> &,    \
                                             const DoFHandler<3> &, \
                                             const Quadrature<3> &, \
                                             LA::Vector &);         \
  template double mass_norm_squared(const LA::Vector &, const LA::Vector &);
  SUTURE_INSTANTIATE(SerialAlgebra)
  SUTURE_INSTANTIATE(DistributedAlgebra)
#undef SUTURE_INSTANTIATE
} // namespace Suture
