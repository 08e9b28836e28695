#ifndef suture_io_postprocess_h
#define suture_io_postprocess_h

#include <deal.II/base/quadrature.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/data_postprocessor.h>

#include <suture/assembly/mixed.h>
#include <suture/material/material.h>

/**
 * Derived fields for the VTU output, computed from the displacement
 * gradient at the output points.
 */
namespace Suture
{
  /**
   * Kinematics and stress of the deformed tissue:
   *  - `J`: det F (volume ratio; <= 0 means an inverted element),
   *  - `displacement_magnitude`: |u| [m],
   *  - `cauchy_stress`: sigma = J^-1 F S F^T [Pa] (the paper's eq. 3
   *    inverted), as a tensor field; in 2D the in-plane part, which
   *    OutputSeries widens to the 3x3 tensor with
   *  - `cauchy_stress_zz` (2D): the out-of-plane sigma_zz = S33 / J [Pa]
   *    (plane strain; 0 in plane stress), also a field of its own,
   *  - `first_principal_stress`: the largest eigenvalue of the (in-plane)
   *    sigma [Pa],
   *  - `first_principal_stress_vector`: its unit eigenvector times the
   *    value, the paper's Figure 5 vectors [Pa],
   *  - `von_mises_stress`: of the 3D Cauchy stress, sigma_zz included [Pa],
   *  - `green_lagrange_strain`: E = (F^T F - I) / 2, as a tensor field,
   *  - `deformation_gradient`: F, as a tensor field,
   *  - `principal_stretches`: the square roots of the eigenvalues of
   *    C = F^T F, largest first, as a vector of dim components.
   * A stress beyond 32-bit floats is written as NaN, which OutputSeries
   * refuses (a failed state, not a result).
   */
  template <int dim>
  class StressPostprocessor : public dealii::DataPostprocessor<dim>
  {
  public:
    /** @p pressure: the mixed formulation's pressure (nullptr: none) */
    /** @p laws: a law per material id ('Scene/Regions'; nullptr: the
     * one @p material) */
    explicit StressPostprocessor(
      const Material<dim>                      &material,
      const PressureField<dim>                 *pressure = nullptr,
      const std::vector<const Material<dim> *> *laws     = nullptr);

    void
    evaluate_vector_field(
      const dealii::DataPostprocessorInputs::Vector<dim> &inputs,
      std::vector<dealii::Vector<double>> &computed_quantities) const override;

    std::vector<std::string>
    get_names() const override;

    std::vector<
      dealii::DataComponentInterpretation::DataComponentInterpretation>
    get_data_component_interpretation() const override;

    dealii::UpdateFlags
    get_needed_update_flags() const override;

  private:
    const Material<dim>                      &material;
    const PressureField<dim>                 *pressure;
    const std::vector<const Material<dim> *> *laws;
    const dealii::MappingQ1<dim>              mapping;
  };

  /**
   * The largest first principal Cauchy stress [Pa] over the quadrature
   * points of @p quadrature whose reference position lies farther than
   * @p radius, in the x-y plane (lines along z in 3D), from every point of
   * @p excluded (the stress singularities:
   * the notch apex, the ends of the tied segments), or -inf if there is
   * none.  Inverted points (det F <= 0) are skipped.  @p pressure: the
   * mixed formulation's pressure (nullptr: none); @p laws: a law per
   * material id (nullptr: @p material everywhere).
   */
  template <int dim, class VectorType>
  double
  max_first_principal_stress(
    const dealii::Mapping<dim>               &mapping,
    const dealii::DoFHandler<dim>            &dof_handler,
    const dealii::Quadrature<dim>            &quadrature,
    const Material<dim>                      &material,
    const VectorType                         &u,
    const std::vector<dealii::Point<dim>>    &excluded,
    const double                              radius,
    const PressureField<dim>                 *pressure = nullptr,
    const std::vector<const Material<dim> *> *laws     = nullptr);
} // namespace Suture

#endif
