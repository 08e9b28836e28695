#include <deal.II/base/mpi.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/physics/elasticity/standard_tensors.h>

#include <suture/postprocess.h>

#include <cmath>
#include <limits>

namespace Suture
{
  using namespace dealii;

  template <int dim>
  StressPostprocessor<dim>::StressPostprocessor(
    const Material<dim>      &material,
    const PressureField<dim> *pressure)
    : material(material)
    , pressure(pressure)
  {}

  template <int dim>
  std::vector<std::string>
  StressPostprocessor<dim>::get_names() const
  {
    std::vector<std::string> names = {"J", "displacement_magnitude"};
    for (unsigned int i = 0; i < dim * dim; ++i)
      names.emplace_back("cauchy_stress");
    names.emplace_back("first_principal_stress");
    for (unsigned int i = 0; i < dim; ++i)
      names.emplace_back("first_principal_direction");
    names.emplace_back("von_mises_stress");
    for (unsigned int i = 0; i < dim * dim; ++i)
      names.emplace_back("green_lagrange_strain");
    return names;
  }

  template <int dim>
  std::vector<DataComponentInterpretation::DataComponentInterpretation>
  StressPostprocessor<dim>::get_data_component_interpretation() const
  {
    using namespace DataComponentInterpretation;
    std::vector<DataComponentInterpretation::DataComponentInterpretation> i = {
      component_is_scalar, component_is_scalar};
    i.insert(i.end(), dim * dim, component_is_part_of_tensor);
    i.push_back(component_is_scalar);
    i.insert(i.end(), dim, component_is_part_of_vector);
    i.push_back(component_is_scalar);
    i.insert(i.end(), dim * dim, component_is_part_of_tensor);
    return i;
  }

  template <int dim>
  UpdateFlags
  StressPostprocessor<dim>::get_needed_update_flags() const
  {
    return update_values | update_gradients |
           (pressure != nullptr ? update_quadrature_points : update_default);
  }

  template <int dim>
  void
  StressPostprocessor<dim>::evaluate_vector_field(
    const DataPostprocessorInputs::Vector<dim> &inputs,
    std::vector<Vector<double>>                &computed) const
  {
    const unsigned int n_points = inputs.solution_gradients.size();
    for (unsigned int q = 0; q < n_points; ++q)
      {
        Tensor<2, dim> F = Physics::Elasticity::StandardTensors<dim>::I;
        for (unsigned int i = 0; i < dim; ++i)
          F[i] += inputs.solution_gradients[q][i];
        const double J = determinant(F);

        Vector<double> &out = computed[q];
        out                 = 0;
        out[0]              = J;
        double u2           = 0;
        for (unsigned int i = 0; i < dim; ++i)
          u2 += inputs.solution_values[q][i] * inputs.solution_values[q][i];
        out[1] = std::sqrt(u2);

        const unsigned int            e = 3 + dim * dim + dim;
        const SymmetricTensor<2, dim> E =
          0.5 * (symmetrize(transpose(F) * F) -
                 Physics::Elasticity::StandardTensors<dim>::I);
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = 0; j < dim; ++j)
            out[e + 1 + i * dim + j] = E[i][j];
        if (J <= 0)
          continue; // stress undefined on an inverted element: left at 0

        MaterialState<dim> state = material.evaluate(F);
        if (pressure != nullptr)
          {
            const auto cell = inputs.template get_cell<dim>();
            add_pressure(state,
                         F,
                         pressure->value(cell->active_cell_index(),
                                         mapping.transform_real_to_unit_cell(
                                           cell, inputs.evaluation_points[q])));
          }
        const SymmetricTensor<2, dim> sigma =
          symmetrize(F * Tensor<2, dim>(state.S) * transpose(F)) / J;
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = 0; j < dim; ++j)
            out[2 + i * dim + j] = sigma[i][j];

        const auto eig     = eigenvectors(sigma); // sorted, largest first
        out[2 + dim * dim] = eig[0].first;
        for (unsigned int i = 0; i < dim; ++i)
          out[3 + dim * dim + i] = eig[0].first * eig[0].second[i];

        // von Mises of the 3D stress; in 2D plane strain sigma_33 = S33 / J
        SymmetricTensor<2, 3> s3;
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = i; j < dim; ++j)
            s3[i][j] = sigma[i][j];
        if (dim == 2)
          s3[2][2] = state.S33 / J;
        const SymmetricTensor<2, 3> dev = deviator(s3);
        out[e]                          = std::sqrt(1.5 * (dev * dev));
      }
  }

  template <int dim, class VectorType>
  double
  max_first_principal_stress(const Mapping<dim>            &mapping,
                             const DoFHandler<dim>         &dof_handler,
                             const Quadrature<dim>         &quadrature,
                             const Material<dim>           &material,
                             const VectorType              &u,
                             const std::vector<Point<dim>> &excluded,
                             const double                   radius,
                             const PressureField<dim>      *pressure)
  {
    FEValues<dim>                    fe_values(mapping,
                            dof_handler.get_fe(),
                            quadrature,
                            update_gradients | update_quadrature_points);
    const FEValuesExtractors::Vector displacement(0);
    std::vector<Tensor<2, dim>>      grad(quadrature.size());
    double max_stress = -std::numeric_limits<double>::infinity();
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          fe_values[displacement].get_function_gradients(u, grad);
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            {
              const Point<dim> &X    = fe_values.quadrature_point(q);
              bool              near = false;
              for (const Point<dim> &p : excluded) // in the x-y plane
                near = near || std::hypot(X[0] - p[0], X[1] - p[1]) <= radius;
              const Tensor<2, dim> F =
                Physics::Elasticity::StandardTensors<dim>::I + grad[q];
              const double J = determinant(F);
              if (near || J <= 0)
                continue;
              MaterialState<dim> state = material.evaluate(F);
              if (pressure != nullptr)
                add_pressure(state,
                             F,
                             pressure->value(cell->active_cell_index(),
                                             quadrature.point(q)));
              const SymmetricTensor<2, dim> sigma =
                symmetrize(F * Tensor<2, dim>(state.S) * transpose(F)) / J;
              max_stress = std::max(max_stress, eigenvalues(sigma)[0]);
            }
        }
    return Utilities::MPI::max(max_stress, dof_handler.get_communicator());
  }

#define SUTURE_INSTANTIATE(dim, VectorType)                                   \
  template double max_first_principal_stress(const Mapping<dim> &,            \
                                             const DoFHandler<dim> &,         \
                                             const Quadrature<dim> &,         \
                                             const Material<dim> &,           \
                                             const VectorType &,              \
                                             const std::vector<Point<dim>> &, \
                                             double,                          \
                                             const PressureField<dim> *);
  SUTURE_INSTANTIATE(2, Vector<double>)
  SUTURE_INSTANTIATE(3, Vector<double>)
  SUTURE_INSTANTIATE(2, TrilinosWrappers::MPI::Vector)
  SUTURE_INSTANTIATE(3, TrilinosWrappers::MPI::Vector)
#undef SUTURE_INSTANTIATE
  template class StressPostprocessor<2>;
  template class StressPostprocessor<3>;
} // namespace Suture
