#include <deal.II/base/mpi.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/physics/elasticity/standard_tensors.h>

#include <suture/io/postprocess.h>

#include <cmath>
#include <limits>

namespace Suture
{
  using namespace dealii;

  template <int dim>
  StressPostprocessor<dim>::StressPostprocessor(
    const Material<dim>                      &material,
    const PressureField<dim>                 *pressure,
    const std::vector<const Material<dim> *> *laws)
    : material(material)
    , pressure(pressure)
    , laws(laws)
  {}

  namespace
  {
    using namespace DataComponentInterpretation;

    /** The output fields in order: name and number of components (in 2D
     * the out-of-plane sigma_zz is a field of its own: the VTU writer pads
     * a 2D tensor with zeros). */
    template <int dim>
    std::vector<std::pair<std::string, unsigned int>>
    fields()
    {
      std::vector<std::pair<std::string, unsigned int>> f = {
        {"J", 1}, {"displacement_magnitude", 1}, {"cauchy_stress", dim * dim}};
      if (dim == 2)
        f.emplace_back("cauchy_stress_zz", 1);
      f.insert(f.end(),
               {{"first_principal_stress", 1},
                {"first_principal_stress_vector", dim},
                {"von_mises_stress", 1},
                {"green_lagrange_strain", dim * dim},
                {"deformation_gradient", dim * dim},
                {"principal_stretches", dim}});
      return f;
    }
  } // namespace

  template <int dim>
  std::vector<std::string>
  StressPostprocessor<dim>::get_names() const
  {
    std::vector<std::string> names;
    for (const auto &[name, n] : fields<dim>())
      names.insert(names.end(), n, name);
    return names;
  }

  template <int dim>
  std::vector<DataComponentInterpretation::DataComponentInterpretation>
  StressPostprocessor<dim>::get_data_component_interpretation() const
  {
    std::vector<DataComponentInterpretation::DataComponentInterpretation> i;
    for (const auto &[name, n] : fields<dim>())
      i.insert(i.end(),
               n,
               n == 1   ? component_is_scalar :
               n == dim ? component_is_part_of_vector :
                          component_is_part_of_tensor);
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
        // the components of each field, in the order of fields()
        const unsigned int sigma_at = 2, sigma_zz_at = 2 + dim * dim,
                           s1_at = sigma_zz_at + (dim == 2 ? 1 : 0),
                           vm_at = s1_at + 1 + dim, E_at = vm_at + 1,
                           F_at       = E_at + dim * dim,
                           stretch_at = F_at + dim * dim;
        out[0]                        = J;
        double u2                     = 0;
        for (unsigned int i = 0; i < dim; ++i)
          u2 += inputs.solution_values[q][i] * inputs.solution_values[q][i];
        out[1] = std::sqrt(u2);

        // a deformation beyond what the output holds (or not finite):
        // NaN, which OutputSeries refuses to write
        if (!(F.norm() < 1e15))
          {
            for (unsigned int k = 2; k < out.size(); ++k)
              out[k] = std::numeric_limits<double>::quiet_NaN();
            continue;
          }
        const SymmetricTensor<2, dim> C = symmetrize(transpose(F) * F);
        const SymmetricTensor<2, dim> E =
          0.5 * (C - Physics::Elasticity::StandardTensors<dim>::I);
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = 0; j < dim; ++j)
            {
              out[E_at + i * dim + j] = E[i][j];
              out[F_at + i * dim + j] = F[i][j];
            }
        // principal stretches: square roots of the eigenvalues of C,
        // largest first
        const auto c = eigenvalues(C);
        for (unsigned int i = 0; i < dim; ++i)
          out[stretch_at + i] = std::sqrt(std::max(c[i], 0.0));
        if (J <= 0)
          continue; // stress undefined on an inverted element: left at 0

        const auto         cell  = inputs.template get_cell<dim>();
        MaterialState<dim> state = law_of(material, laws, cell).evaluate(F);
        if (pressure != nullptr)
          {
            add_pressure(state,
                         F,
                         pressure->value(cell->active_cell_index(),
                                         mapping.transform_real_to_unit_cell(
                                           cell, inputs.evaluation_points[q])));
          }
        const SymmetricTensor<2, dim> sigma =
          symmetrize(F * Tensor<2, dim>(state.S) * transpose(F)) / J;
        // beyond what a VTU's 32-bit floats hold: NaN, which the output
        // refuses to write (and no eigen-solve of a non-finite tensor)
        if (!(sigma.norm() < 1e37))
          {
            for (unsigned int k = sigma_at; k < E_at; ++k)
              out[k] = std::numeric_limits<double>::quiet_NaN();
            continue;
          }
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = 0; j < dim; ++j)
            out[sigma_at + i * dim + j] = sigma[i][j];
        // in 2D plane strain sigma_zz = S33 / J (0 in plane stress)
        if (dim == 2)
          out[sigma_zz_at] = state.S33 / J;

        const auto eig = eigenvectors(sigma); // sorted, largest first
        out[s1_at]     = eig[0].first;
        for (unsigned int i = 0; i < dim; ++i)
          out[s1_at + 1 + i] = eig[0].first * eig[0].second[i];

        // von Mises of the 3D stress
        SymmetricTensor<2, 3> s3;
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = i; j < dim; ++j)
            s3[i][j] = sigma[i][j];
        if (dim == 2)
          s3[2][2] = out[sigma_zz_at];
        const SymmetricTensor<2, 3> dev = deviator(s3);
        out[vm_at]                      = std::sqrt(1.5 * (dev * dev));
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
                             const PressureField<dim>      *pressure,
                             const std::vector<const Material<dim> *> *laws)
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
              MaterialState<dim> state =
                law_of(material, laws, cell).evaluate(F);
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

#define SUTURE_INSTANTIATE(dim, VectorType)   \
  template double max_first_principal_stress( \
    const Mapping<dim> &,                     \
    const DoFHandler<dim> &,                  \
    const Quadrature<dim> &,                  \
    const Material<dim> &,                    \
    const VectorType &,                       \
    const std::vector<Point<dim>> &,          \
    double,                                   \
    const PressureField<dim> *,               \
    const std::vector<const Material<dim> *> *);
  SUTURE_INSTANTIATE(2, Vector<double>)
  SUTURE_INSTANTIATE(3, Vector<double>)
  SUTURE_INSTANTIATE(2, TrilinosWrappers::MPI::Vector)
  SUTURE_INSTANTIATE(3, TrilinosWrappers::MPI::Vector)
#undef SUTURE_INSTANTIATE
  template class StressPostprocessor<2>;
  template class StressPostprocessor<3>;
} // namespace Suture
