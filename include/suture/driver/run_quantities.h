#ifndef suture_driver_run_quantities_h
#define suture_driver_run_quantities_h

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/vector.h>

#include <suture/assembly/mixed.h>
#include <suture/driver/run_view.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

/**
 * Quantities of a run's current state, read through its RunView: what the
 * increment output, the summary and the samples of a study report.  None
 * changes the run.
 */
namespace Suture
{
  /**
   * The displacement at the reference point @p p, evaluated by the rank
   * that owns a cell around it and shared with all (collective).  A point
   * just outside the mesh takes the nearest cell's boundary value (within
   * a quarter of a cell): a stitch end on a file's curved face (wound.h)
   * lies up to the sagitta of the mesh's chords outside them.
   */
  template <int dim, class VectorType>
  dealii::Vector<double>
  point_displacement(const dealii::Mapping<dim>    &mapping,
                     const dealii::DoFHandler<dim> &dof_handler,
                     const VectorType              &u,
                     const dealii::Point<dim>      &p);

  /** The displacement at 'Output/Probe points' point @p k of the ghosted
   * @p u of @p dofs (nullptr: the run's space; collective), a component
   * below 1e-12 of it as 0. */
  template <int dim, class LA>
  dealii::Vector<double>
  probe_displacement(const RunView<dim, LA>        &run,
                     const std::size_t              k,
                     const typename LA::Vector     &u,
                     const dealii::DoFHandler<dim> *dofs = nullptr);

  /** The tension and gap of each tied stitch at the current state
   * (collective). */
  template <int dim, class LA>
  std::vector<StitchForce<dim>>
  tied_stitch_forces(const RunView<dim, LA> &run);

  /** The mixed formulation's pressure field of the ghosted @p u
   * (nullptr with the displacement formulation). */
  template <int dim, class LA>
  std::unique_ptr<PressureField<dim>>
  pressure_field(const RunView<dim, LA> &run, const typename LA::Vector &u);

  /** Forces below this are round-off: 1e-9 of the larger of the applied
   * load and the reactions of the last converged step. */
  template <int dim, class LA>
  double
  force_floor(const RunView<dim, LA> &run);

  /** The resultant of the dead loads of the last converged step (its
   * round-off shown as 0). */
  template <int dim, class LA>
  dealii::Tensor<1, dim>
  applied_load(const RunView<dim, LA> &run);

  /** The reaction of every named support and prescribed boundary of a
   * file scene, by name, from the (condensed) @p force; round-off as 0.
   * Collective. */
  template <int dim, class LA>
  std::vector<std::pair<std::string, dealii::Tensor<1, dim>>>
  held_reactions(const RunView<dim, LA> &run, const typename LA::Vector &force);

  /** The strain energy of the whole section (twice a half domain's). */
  template <int dim, class LA>
  double
  section_energy(const RunView<dim, LA> &run);

  /** How far the deformed wound faces in @p all (every DoF) cross each
   * other (on a half domain: the left flank its mirror image), 0 below
   * the faces' tolerance (faces that touch, e.g. at closed ties or where
   * the two faces of a wound share an edge, cross by round-off). */
  template <int dim, class LA>
  double
  flank_crossing(const RunView<dim, LA>       &run,
                 const dealii::Vector<double> &all);

  /** The displacement of the first left face's far end in @p all (every
   * DoF), a component shorter than the faces' tolerance (round-off where
   * a symmetry holds it at 0) as 0. */
  template <int dim, class LA>
  dealii::Tensor<1, dim>
  corner_displacement(const RunView<dim, LA>       &run,
                      const dealii::Vector<double> &all);

  /** Where the last tangent that was not positive definite failed its
   * Cholesky factorisation (or DoF @p dof): the DoF and its reference
   * position. */
  template <int dim, class LA>
  std::string
  indefinite_location(const RunView<dim, LA>               &run,
                      const dealii::types::global_dof_index dof =
                        dealii::numbers::invalid_dof_index);

  /**
   * Why a failed step likely failed, when there is evidence: tangents
   * that were not positive definite (a loss of stability), the material
   * (St. Venant-Kirchhoff below a stretch of 0.7); else empty.
   */
  template <int dim, class LA>
  std::string
  material_diagnosis(const RunView<dim, LA> &run, const StepReport &report);
} // namespace Suture

#endif
