#ifndef suture_driver_run_scene_h
#define suture_driver_run_scene_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/tensor.h>

#include <suture/input/parameters_fwd.h>

#include <limits>
#include <string>
#include <utility>
#include <vector>

/**
 * Running a scene, as main() and the studies do, without the driver's
 * header: what a run reports (RunHistory, StudySample) and the entries
 * that build the right Solid (dimension, back end) and run it.
 */
namespace Suture
{
  /**
   * What a run reports per increment: the load, the tension of every
   * inserted stitch and the deformed gap of every site (open ones too).
   */
  struct RunHistory
  {
    /** the inserted sites, ascending */
    std::vector<unsigned int> sites;
    std::vector<double>       load;
    /** tension[i][j]: stitch sites[j] after increment i [N/m or N] */
    std::vector<std::vector<double>> tension;
    /** inserted[i][j]: stitch sites[j] is tied after increment i */
    std::vector<std::vector<bool>> inserted;
    /** gap[i][k - 1]: site k after increment i [m] */
    std::vector<std::vector<double>> gap;
  };

  /**
   * A final state as a refinement study sees it: the resolution, what the
   * run has cost up to it and its quantities of interest.
   */
  struct StudySample
  {
    /** 0: the final increment; c: after c cycles of final-state refinement */
    unsigned int cycle;
    unsigned int cells;
    unsigned int dofs;
    /** linear solves so far */
    unsigned int newton_iterations;
    /** wall times so far [s]: all, assembly, linear solves, output */
    double wall_time, assembly_time, solve_time, output_time;
    /** name, value: tension_k, tension_sum, energy, ux/uy at surface
     * points, max_principal_stress */
    std::vector<std::pair<std::string, double>> quantities;
    /** with 'Error estimate/Stitch forces': name (tension_k, tension_sum),
     * estimated error eta ~ Q - Q_h; else empty */
    std::vector<std::pair<std::string, double>> estimated_errors;

    /** The value of quantity @p name, NaN if there is none. */
    double
    quantity(const std::string &name) const;
    /** The estimated error of quantity @p name, NaN if there is none. */
    double
    estimated_error(const std::string &name) const;
  };

  /** What a study asks of a run beyond its increments. */
  struct RunRequest
  {
    /** record a StudySample of the final state (and of every cycle of
     * final-state refinement) */
    bool sample = false;
    /** of the samples: the top-surface abscissae whose displacements they
     * hold, and how far from the apex and the tied sites the largest
     * first principal stress is sought [m] */
    std::vector<double> surface_x;
    double              exclusion_radius = 0;
    /** a skin surface (physical name; the V's: its top) whose profile a
     * converged run returns (empty: none), along @p profile_normal */
    std::string          profile_surface;
    dealii::Tensor<1, 3> profile_normal;
  };

  /** One vertex of a surface profile: its reference position (dim
   * coordinates) and its displacement along the profile's normal. */
  using ProfilePoint = std::pair<std::vector<double>, double>;

  /** What a study gets back from a run. */
  struct RunResult
  {
    /** why the run stopped (a SolveFailure's message); empty: converged */
    std::string              failure;
    RunHistory               history;
    std::vector<StudySample> samples;
    /** largest |principal Green-Lagrange strain| of the last state */
    double max_strain = std::numeric_limits<double>::quiet_NaN();
    /** the RunRequest's surface, sorted by position (converged runs) */
    std::vector<ProfilePoint> profile;
  };

  /**
   * Whether the run of @p parameters uses Trilinos' distributed vectors and
   * matrices ('Linear solver/Back end'; 'auto': on more than one MPI rank)
   * rather than deal.II's own (one rank).  Throws InputError when deal.II's
   * are asked of more than one rank.
   */
  bool
  use_trilinos(const Parameters::AllParameters &parameters);

  /**
   * Run the scene of @p parameters (@p prm: the parsed file, written as
   * the run's resolved parameters).  Throws SolveFailure (after writing
   * every converged increment; on every rank) when an increment cannot be
   * solved.
   */
  void
  run_scene(const Parameters::AllParameters &parameters,
            const dealii::ParameterHandler  &prm);

  /** run_scene() for a study: a failure is returned, not thrown, with
   * what @p request asks for. */
  RunResult
  run_scene(const Parameters::AllParameters &parameters,
            const dealii::ParameterHandler  &prm,
            const RunRequest                &request);

  /** Build the mesh, locate the stitch sites and set up the system, as a
   * run does, then stop without writing anything. */
  void
  check_scene(const Parameters::AllParameters &parameters,
              const dealii::ParameterHandler  &prm);
} // namespace Suture

#endif
