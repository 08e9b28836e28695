#include <deal.II/physics/elasticity/standard_tensors.h>

#include <suture/postprocess.h>

namespace Suture
{
  using namespace dealii;

  template <int dim>
  StressPostprocessor<dim>::StressPostprocessor(const Material<dim> &material)
    : material(material)
  {}

  template <int dim>
  std::vector<std::string>
  StressPostprocessor<dim>::get_names() const
  {
    std::vector<std::string> names = {"J"};
    for (unsigned int i = 0; i < dim * dim; ++i)
      names.emplace_back("cauchy_stress");
    names.emplace_back("first_principal_stress");
    for (unsigned int i = 0; i < dim; ++i)
      names.emplace_back("first_principal_direction");
    return names;
  }

  template <int dim>
  std::vector<DataComponentInterpretation::DataComponentInterpretation>
  StressPostprocessor<dim>::get_data_component_interpretation() const
  {
    using namespace DataComponentInterpretation;
    std::vector<DataComponentInterpretation::DataComponentInterpretation> i = {
      component_is_scalar};
    i.insert(i.end(), dim * dim, component_is_part_of_tensor);
    i.push_back(component_is_scalar);
    i.insert(i.end(), dim, component_is_part_of_vector);
    return i;
  }

  template <int dim>
  UpdateFlags
  StressPostprocessor<dim>::get_needed_update_flags() const
  {
    return update_gradients;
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
        if (J <= 0)
          continue; // stress undefined on an inverted element: left at 0

        const SymmetricTensor<2, dim> S = material.evaluate(F).S;
        const SymmetricTensor<2, dim> sigma =
          symmetrize(F * Tensor<2, dim>(S) * transpose(F)) / J;
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = 0; j < dim; ++j)
            out[1 + i * dim + j] = sigma[i][j];

        const auto eig     = eigenvectors(sigma); // sorted, largest first
        out[1 + dim * dim] = eig[0].first;
        for (unsigned int i = 0; i < dim; ++i)
          out[2 + dim * dim + i] = eig[0].first * eig[0].second[i];
      }
  }

  template class StressPostprocessor<2>;
  template class StressPostprocessor<3>;
} // namespace Suture
