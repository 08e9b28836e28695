#ifndef suture_studies_refinement_study_parameters_h
#define suture_studies_refinement_study_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <suture/adaptivity/adaptivity_parameters.h>
#include <suture/input/input_error.h>
#include <suture/mesh/geometry_parameters.h>
#include <suture/solver/solver_parameters.h>

#include <string>
#include <vector>

/**
 * The Refinement study section: discretisations, levels, the Richardson
 * reference.
 */
namespace Suture
{
  namespace Parameters
  {
    /** How a refinement study refines one discretisation. */
    enum class StudyRefinement
    {
      /** 'Mesh/Global refinements' set to each level of a range */
      uniform,
      /** a start level, then cycles of adaptive refinement of the final
       * state (the Adaptivity section's indicator, fractions and limits) */
      adaptive
    };

    /**
     * One discretisation of a refinement study, written as
     * `Q<k> uniform <a>..<b>` or `Q<k> adaptive <a> cycles <c>`.
     */
    struct Discretisation
    {
      unsigned int    degree;
      StudyRefinement refinement;
      unsigned int    first_level;
      /** uniform: the finest level; adaptive: first_level */
      unsigned int last_level;
      /** adaptive: cycles after the first solve; uniform: 0 */
      unsigned int cycles;

      /** e.g. q2_uniform, q1_adaptive: folder and curve names */
      std::string
      label() const;

      /** Parses @p spec; throws InputError naming @p entry otherwise. */
      static Discretisation
      parse(const std::string &spec, const std::string &entry);
    };

    /**
     * A refinement study: the scene run with several discretisations,
     * each at several resolutions, with the cost and the quantities of
     * interest of every run, their errors against a Richardson
     * extrapolation and a speed-versus-error report.
     */
    struct RefinementStudy
    {
      /** empty: no study */
      std::vector<Discretisation> discretisations;
      /** Whether one of the discretisations is adaptive (the study then
       * sets their refinement itself). */
      bool
      adaptive() const;
      /** degree of the uniform discretisation the reference is
       * extrapolated from (0: the highest degree among the uniform ones) */
      unsigned int reference_degree;
      /** how many of its finest levels enter the extrapolation (>= 3) */
      unsigned int richardson_levels;
      /** x of the top-surface points whose displacement is reported [m] */
      std::vector<double> surface_points;
      /** the largest first principal stress is taken this far from the
       * apex and the tied stitch sites [m] */
      double exclusion_radius;
      /** relative errors of the stitch-force sum the report resolves */
      std::vector<double> tolerances;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
      /** Check this section's entries, given the few values of other
       * sections they depend on; throws InputError naming the entry, the
       * value and what is allowed. */
      void
      validate(const Geometry          &geometry,
               const bool               file_scene,
               const SolutionMode       solution_mode,
               const AdaptiveRefinement adaptivity,
               const bool               model_reductions) const;
    };
  } // namespace Parameters
} // namespace Suture

#endif
