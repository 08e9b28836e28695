#ifndef suture_studies_orientation_study_h
#define suture_studies_orientation_study_h

#include <deal.II/base/parameter_handler.h>

#include <suture/input/parameters_fwd.h>

/**
 * Wound-orientation studies: how the angle between the collagen fibres
 * (Langer lines) and the wound's long axis changes what closing the wound
 * takes.
 */
namespace Suture
{
  /**
   * Run the scene once per angle of 'Orientation study/Angles' into
   * <Directory>/<Run name>/angle_<angle>/, every fibre family turned to
   * 'Wound axis' + angle + its 'Material/Fibre angles' value, and write
   * <Directory>/<Run name>/orientation_study.txt and .csv: per angle the
   * peak (largest magnitude while tied) and final tension of every stitch
   * and their sum, the strain energy, the largest first principal Cauchy
   * stress away from the stitches and the apex, the skin surface's largest
   * and smallest displacement along the fibre plane's normal (each run's
   * profile in its surface_profile.csv), with a loading phase
   * (pre-tension) the wound's gape at its end, and with 'Error
   * estimate/Stitch forces' the estimated error of the sum and of every
   * final tension.  @p prm is adjusted per angle so that each run's
   * parameters.prm records what it ran.  An angle whose run fails is
   * reported and the others still run; then SolveFailure is thrown.
   */
  void
  run_orientation_study(const Parameters::AllParameters &parameters,
                        dealii::ParameterHandler        &prm);
} // namespace Suture

#endif
