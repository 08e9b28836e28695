#ifndef suture_driver_run_summary_h
#define suture_driver_run_summary_h

#include <suture/adaptivity/error_estimate.h>
#include <suture/driver/run_view.h>
#include <suture/io/console.h>

#include <string>
#include <utility>
#include <vector>

namespace Suture
{
  /**
   * What a run says on its console about itself: the set-up of the
   * system, a progress line per increment, and the summary of the final
   * state with the model's own warnings (what the model leaves out, said
   * whatever the verbosity).  It reads the run through its RunView; the
   * summary's error estimates are written to the run folder
   * (stitch_errors.csv, functional_errors.csv).
   */
  template <int dim, class LA>
  class RunSummary
  {
  public:
    using VectorType = typename LA::Vector;

    RunSummary(const RunView<dim, LA> &view, const std::string &directory);

    /**
     * The finite element space, the laws (and fibres), the linear solver
     * and the stitches of a new mesh, with @p tied DoFs; on several
     * ranks the @p across ties with partners on another rank and the
     * @p remote hanging-node lines of partners.
     */
    void
    print_setup(const unsigned int tied,
                const unsigned int across,
                const std::size_t  remote) const;

    /** The progress line of @p increment. */
    void
    print_progress(const unsigned int increment) const;

    /** The final state, its estimates and the model's warnings (with
     * @p max_overlap, the largest crossing of the flanks seen). */
    void
    print_final_state(const double max_overlap) const;

  private:
    /** The laws' line and the fibres' line of print_setup(). */
    void
    print_laws() const;
    /** Each stitch's tension with its estimate (if any); returns the
     * sites that push. */
    std::vector<unsigned int>
    print_stitches(const std::vector<StitchForce<dim>> &forces) const;
    /** The sum of the estimates, their file and their warnings. */
    void
    print_estimate_sum(const std::vector<StitchForce<dim>> &forces,
                       const std::vector<GoalEstimate>     &errors) const;
    /** The energy with its estimate, and the other goals' file. */
    void
    print_energy(
      const std::vector<std::pair<std::string, GoalEstimate>> &goals) const;
    /** The loads and reactions of a file scene, and the probes. */
    void
    print_loads_and_probes(
      const std::vector<std::pair<std::string, GoalEstimate>> &goals) const;
    /** The wound's corner, the stretches, the symmetry and the contact. */
    void
    print_deformation() const;
    /** What the model leaves out: crossing flanks, pushing stitches,
     * unstable equilibria, point ties, St. Venant-Kirchhoff too far. */
    void
    print_model_warnings(const std::vector<unsigned int> &pushing,
                         const double                     max_overlap) const;

    const RunView<dim, LA> &view;
    const std::string       directory;
    const Console           console;
  };
} // namespace Suture

#endif
