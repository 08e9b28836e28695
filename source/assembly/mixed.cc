#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>
#include <deal.II/physics/elasticity/standard_tensors.h>

#include <suture/assembly/mixed.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace Suture
{
  using namespace dealii;

  template <>
  double
  volume_change(const Tensor<2, 2> &G)
  {
    return G[0][0] + G[1][1] + G[0][0] * G[1][1] - G[0][1] * G[1][0];
  }

  template <>
  double
  volume_change(const Tensor<2, 3> &G)
  {
    const double t = trace(G);
    return t + 0.5 * (t * t - scalar_product(G, transpose(G))) + determinant(G);
  }

  template <int dim>
  DilatationProjection<dim>::DilatationProjection(
    const unsigned int displacement_degree,
    const double       bulk_modulus)
    : DilatationProjection(displacement_degree,
                           std::vector<double>{bulk_modulus})
  {}

  template <int dim>
  DilatationProjection<dim>::DilatationProjection(
    const unsigned int         displacement_degree,
    const std::vector<double> &bulk_moduli)
    : kappas(bulk_moduli)
  {
    AssertThrow(!kappas.empty(), ExcInternalError());
    AssertThrow(displacement_degree >= 1, ExcInternalError());
    const unsigned int p = displacement_degree - 1;
    // every exponent tuple of total degree <= p, ordered by total degree
    std::array<unsigned int, dim> e{};
    const unsigned int            n = Utilities::pow(p + 1, dim);
    for (unsigned int index = 0; index < n; ++index)
      {
        unsigned int rest = index, total = 0;
        for (unsigned int d = 0; d < dim; ++d)
          {
            e[d] = rest % (p + 1);
            rest /= p + 1;
            total += e[d];
          }
        if (total <= p)
          exponents.push_back(e);
      }
    std::stable_sort(exponents.begin(),
                     exponents.end(),
                     [](const auto &a, const auto &b) {
                       return std::accumulate(a.begin(), a.end(), 0u) <
                              std::accumulate(b.begin(), b.end(), 0u);
                     });
  }

  template <int dim>
  unsigned int
  DilatationProjection<dim>::n_modes() const
  {
    return exponents.size();
  }

  template <int dim>
  double
  DilatationProjection<dim>::bulk_modulus(const types::material_id id) const
  {
    // one modulus: every cell's, whatever its id (the V's meshers set ids)
    if (kappas.size() == 1)
      return kappas[0];
    AssertIndexRange(id, kappas.size());
    return kappas[id];
  }

  template <int dim>
  void
  DilatationProjection<dim>::modes(const Point<dim> &unit,
                                   Vector<double>   &psi) const
  {
    psi.reinit(exponents.size());
    for (unsigned int k = 0; k < exponents.size(); ++k)
      {
        double v = 1;
        for (unsigned int d = 0; d < dim; ++d)
          v *= std::pow(unit[d] - 0.5, static_cast<int>(exponents[k][d]));
        psi[k] = v;
      }
  }

  template <int dim>
  FullMatrix<double>
  DilatationProjection<dim>::modes(const Quadrature<dim> &quadrature) const
  {
    FullMatrix<double> psi(quadrature.size(), n_modes());
    Vector<double>     at_point;
    for (unsigned int q = 0; q < quadrature.size(); ++q)
      {
        modes(quadrature.point(q), at_point);
        for (unsigned int k = 0; k < at_point.size(); ++k)
          psi(q, k) = at_point[k];
      }
    return psi;
  }

  template <int dim>
  void
  DilatationProjection<dim>::project(const std::vector<double> &J_minus_1,
                                     const std::vector<double> &JxW,
                                     const FullMatrix<double>  &psi,
                                     FullMatrix<double>        &mass_inverse,
                                     Vector<double>            &pressure,
                                     const types::material_id   id) const
  {
    const unsigned int n = n_modes();
    FullMatrix<double> mass(n, n);
    Vector<double>     b(n);
    for (unsigned int q = 0; q < J_minus_1.size(); ++q)
      for (unsigned int k = 0; k < n; ++k)
        {
          b[k] += psi(q, k) * J_minus_1[q] * JxW[q];
          for (unsigned int l = 0; l < n; ++l)
            mass(k, l) += psi(q, k) * psi(q, l) * JxW[q];
        }
    mass_inverse.reinit(n, n);
    mass_inverse.invert(mass);
    pressure.reinit(n);
    mass_inverse.vmult(pressure, b); // Pi_h (J - 1)
    pressure *= bulk_modulus(id);
  }

  template <int dim>
  template <class VectorType>
  PressureField<dim>::PressureField(const DilatationProjection<dim> &projection,
                                    const Mapping<dim>              &mapping,
                                    const DoFHandler<dim> &dof_handler,
                                    const Quadrature<dim> &quadrature,
                                    const VectorType      &u)
    : projection(projection)
    , coefficients(dof_handler.get_triangulation().n_active_cells())
  {
    FEValues<dim>                    fe_values(mapping,
                            dof_handler.get_fe(),
                            quadrature,
                            update_gradients | update_JxW_values);
    const unsigned int               n_q = quadrature.size();
    const FullMatrix<double>         psi = projection.modes(quadrature);
    FullMatrix<double>               mass_inverse;
    std::vector<Tensor<2, dim>>      grad(n_q);
    std::vector<double>              J(n_q), JxW(n_q);
    const FEValuesExtractors::Vector displacement(0);
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          fe_values[displacement].get_function_gradients(u, grad);
          for (unsigned int q = 0; q < n_q; ++q)
            {
              J[q]   = volume_change(grad[q]);
              JxW[q] = fe_values.JxW(q);
            }
          projection.project(J,
                             JxW,
                             psi,
                             mass_inverse,
                             coefficients[cell->active_cell_index()],
                             cell->material_id());
        }
  }

  template <int dim>
  double
  PressureField<dim>::value(const unsigned int active_cell_index,
                            const Point<dim>  &unit) const
  {
    Vector<double> psi;
    projection.modes(unit, psi);
    return psi * coefficients[active_cell_index];
  }

  template class DilatationProjection<2>;
  template class DilatationProjection<3>;
  template class PressureField<2>;
  template class PressureField<3>;
#define SUTURE_INSTANTIATE(dim, VectorType)   \
  template PressureField<dim>::PressureField( \
    const DilatationProjection<dim> &,        \
    const Mapping<dim> &,                     \
    const DoFHandler<dim> &,                  \
    const Quadrature<dim> &,                  \
    const VectorType &);
  SUTURE_INSTANTIATE(2, Vector<double>)
  SUTURE_INSTANTIATE(3, Vector<double>)
  SUTURE_INSTANTIATE(2, TrilinosWrappers::MPI::Vector)
  SUTURE_INSTANTIATE(3, TrilinosWrappers::MPI::Vector)
#undef SUTURE_INSTANTIATE
} // namespace Suture
