#ifndef suture_studies_verification_h
#define suture_studies_verification_h

#include <deal.II/base/parameter_handler.h>

#include <suture/input/parameters_fwd.h>

/**
 * The program's verification mode: a convergence study against the
 * manufactured solution of suture/manufactured.h.
 */
namespace Suture
{
  /**
   * Solve the manufactured problem of the Verification section at its
   * refinement levels with the Finite element and Material sections, print
   * and write <Directory>/<Run name>/convergence.txt (cells, DoFs, Newton
   * iterations, relative L2 and H1-seminorm errors and their observed
   * rates), and say whether the finest rates are the optimal p + 1 and p.
   */
  void
  run_manufactured_study(const Parameters::AllParameters &parameters,
                         const dealii::ParameterHandler  &prm);
} // namespace Suture

#endif
