#ifndef suture_studies_model_reductions_parameters_h
#define suture_studies_model_reductions_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <suture/adaptivity/adaptivity_parameters.h>
#include <suture/assembly/contact_parameters.h>
#include <suture/input/input_error.h>
#include <suture/solver/solver_parameters.h>

#include <string>
#include <vector>

/**
 * The Model reductions section: cheaper models against the full one.
 */
namespace Suture
{
  namespace Parameters
  {
    /**
     * Model reductions compared with the full model on the scene: the
     * error each makes on the quantities of interest and the time it saves.
     */
    struct ModelReductions
    {
      /** small_strain, incremental (empty: none) */
      std::vector<std::string> reductions;
      /** largest relative error on the stitch forces and the energy that
       * makes a reduction adequate */
      double tolerance;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
      /** Check this section's entries, given the few values of other
       * sections they depend on; throws InputError naming the entry, the
       * value and what is allowed. */
      void
      validate(const SolutionMode       solution_mode,
               const bool               small_strain,
               const AdaptiveRefinement adaptivity,
               const ContactMode        contact) const;
    };
  } // namespace Parameters
} // namespace Suture

#endif
