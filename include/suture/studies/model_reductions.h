#ifndef suture_studies_model_reductions_h
#define suture_studies_model_reductions_h

#include <deal.II/base/parameter_handler.h>

#include <suture/input/parameters_fwd.h>

/**
 * "Model only what a scene needs": cheaper models run next to the full one
 * on the same scene, with the error each makes and the time it saves.
 */
namespace Suture
{
  /**
   * Run the full model (Newton, finite strain) and every reduction of
   * 'Model reductions/Reductions' on the scene into
   * <Directory>/<Run name>/<full | small_strain | half_domain |
   * incremental>/, and write
   * model_reductions.txt there: per reduction the relative error on every
   * stitch tension (to the largest), their sum, the strain energy and the
   * top-surface displacements, the wall-time ratio to the full model, and
   * whether it is adequate (errors on the forces and the energy within
   * 'Tolerance').  The incremental scheme gets as many increments as
   * Newton needed linear solves, so both cost about the same.
   */
  void
  run_model_reductions(const Parameters::AllParameters &parameters,
                       dealii::ParameterHandler        &prm);
} // namespace Suture

#endif
