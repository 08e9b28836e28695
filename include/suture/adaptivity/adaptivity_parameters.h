#ifndef suture_adaptivity_adaptivity_parameters_h
#define suture_adaptivity_adaptivity_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <suture/input/input_error.h>
#include <suture/solver/solver_parameters.h>


/**
 * The Adaptivity section: when and by which indicator the mesh is refined.
 */
namespace Suture
{
  namespace Parameters
  {
    /** When the mesh is refined adaptively. */
    enum class AdaptiveRefinement
    {
      none,
      /** after every converged increment, then re-equilibrated */
      between_increments,
      /** after the last increment, a number of cycles */
      final_state
    };

    /** Refinement indicator. */
    enum class RefinementIndicator
    {
      /** Kelly's jump of the displacement gradient across faces */
      kelly,
      /** Kelly weighted toward the tied stitch sites */
      stitch_weighted,
      /** the dual-weighted residual of the stitch-force sum (error_estimate.h)
       */
      goal_oriented
    };

    /** Adaptive mesh refinement. */
    struct Adaptivity
    {
      AdaptiveRefinement  mode;
      RefinementIndicator indicator;
      double              refine_fraction;
      double              coarsen_fraction;
      unsigned int        max_level;
      unsigned int        max_cells;
      unsigned int        cycles;
      /** after the run, solve the whole sequence again from u = 0 on the
       * final mesh and compare (a check of the transfer) */
      bool compare_fresh_solve;
      /** 'Goal' of goal_oriented: 0 the stitch-force sum, k the tension of
       * stitch k */
      unsigned int goal_stitch = 0;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
      /** Check this section's entries, given the few values of other
       * sections they depend on; throws InputError naming the entry, the
       * value and what is allowed. */
      void
      validate(const bool                       adaptive_study,
               const std::vector<unsigned int> &inserted,
               const SolutionMode               solution_mode) const;
    };
  } // namespace Parameters
} // namespace Suture

#endif
