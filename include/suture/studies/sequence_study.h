#ifndef suture_studies_sequence_study_h
#define suture_studies_sequence_study_h

#include <deal.II/base/parameter_handler.h>

#include <suture/input/parameters_fwd.h>

/**
 * Suture-sequence studies: how the order in which the stitches are tied
 * changes the forces they carry.
 */
namespace Suture
{
  /**
   * Run the scene once per order of 'Sequence study/Orders' into
   * <Directory>/<Run name>/<order>/ and write
   * <Directory>/<Run name>/sequence_study.txt: per order the peak (largest
   * magnitude while tied) and final tension of every stitch and the final gap
   * of the open sites, and whether the final state depends on the order (it
   * must not for an elastic model whose stitches all close fully).  @p prm is
   * adjusted per order so that each run's parameters.prm records what it ran.
   * An order whose run fails is reported and the others still run; then
   * SolveFailure is thrown.
   */
  void
  run_sequence_study(const Parameters::AllParameters &parameters,
                     dealii::ParameterHandler        &prm);
} // namespace Suture

#endif
