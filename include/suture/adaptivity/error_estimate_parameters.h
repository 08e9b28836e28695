#ifndef suture_adaptivity_error_estimate_parameters_h
#define suture_adaptivity_error_estimate_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <suture/adaptivity/adaptivity_parameters.h>
#include <suture/input/input_error.h>
#include <suture/material/material_parameters.h>
#include <suture/solver/solver_parameters.h>


/**
 * The Error estimate section: which quantities get an error bar.
 */
namespace Suture
{
  namespace Parameters
  {
    /** Goal-oriented error estimates of the stitch forces (error_estimate.h).
     */
    struct ErrorEstimate
    {
      /** estimate the discretisation error of every stitch tension */
      bool stitch_forces = false;
      /** ... of the potential energy: the strain energy (with contact:
       * and the penalty's) and the dead loads' potential */
      bool energy = false;
      /** ... of every 'Output/Probe points' displacement component */
      bool probe_displacements = false;
      /** 'Extrapolation in degree': auto (in 2D), true or false */
      enum class InDegree
      {
        automatic,
        on,
        off
      } extrapolation = InDegree::automatic;

      /** whether the stitch forces' estimate is extrapolated in degree in
       * a scene of dimension @p dim */
      bool
      extrapolate(const unsigned int dim) const
      {
        return extrapolation == InDegree::on ||
               (extrapolation == InDegree::automatic && dim == 2);
      }

      /** whether the run needs the estimator: the estimate asked for, or
       * the goal-oriented refinement indicator */
      bool
      needed(const Adaptivity &adaptivity) const;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
      /** Check this section's entries, given the few values of other
       * sections they depend on; throws InputError naming the entry, the
       * value and what is allowed. */
      void
      validate(const Adaptivity  &adaptivity,
               const bool         probe_points,
               const Formulation  formulation,
               const SolutionMode solution_mode) const;
    };
  } // namespace Parameters
} // namespace Suture

#endif
