#ifndef suture_studies_refinement_study_h
#define suture_studies_refinement_study_h

#include <deal.II/base/parameter_handler.h>

#include <suture/input/parameters_fwd.h>

/**
 * Refinement studies: what each discretisation of a scene costs and how
 * close it comes to the mesh limit of the quantities of interest.
 */
namespace Suture
{
  /**
   * Run the scene once per level of every discretisation of 'Refinement
   * study/Discretisations' (an adaptive one: every refinement cycle is a
   * run) into <Directory>/<Run name>/<label>_<level>/, and write there
   *  - refinement_study.csv: per run the cells, DoFs, Newton iterations,
   *    wall time split (assembly, linear solves, output), the quantities of
   *    interest (stitch tensions and their sum, strain energy, top-surface
   *    displacements, largest first principal stress away from the
   *    singular points) and their relative errors;
   *  - reference.csv: per quantity the reference value, its uncertainty,
   *    observed order and whether the extrapolation converged;
   *  - refinement_study.txt: the reference values, Richardson-extrapolated
   *    from the finest levels of the reference discretisation with their
   *    observed orders and uncertainties, and per error tolerance the
   *    cheapest run of every discretisation that reaches it.
   * A run that fails is reported, the finer levels of its discretisation
   * are skipped, the other discretisations still run; SolveFailure is then
   * thrown after the report is written.  Plot the table with
   * scripts/plot_study.py (scripts/study.sh does both).
   */
  void
  run_refinement_study(const Parameters::AllParameters &parameters,
                       dealii::ParameterHandler        &prm);
} // namespace Suture

#endif
