#ifndef suture_driver_study_sampler_h
#define suture_driver_study_sampler_h

#include <deal.II/base/tensor.h>

#include <suture/driver/run_scene.h>
#include <suture/driver/run_view.h>

#include <string>
#include <vector>

namespace Suture
{
  /**
   * What a study takes of a run: a StudySample of the final state and of
   * every cycle of final-state refinement (its size, cost and quantities
   * of interest, with their estimated errors), and the profile of a skin
   * surface.  It reads the run through its RunView.
   */
  template <int dim, class LA>
  class StudySampler
  {
  public:
    StudySampler(const RunView<dim, LA> &view, const RunRequest &request);

    /** Record the sample of the state at load @p t after @p cycle cycles
     * of final-state refinement (collective). */
    void
    record(const double t, const unsigned int cycle);

    /** The samples recorded so far. */
    const std::vector<StudySample> &
    samples() const;

    /**
     * The request's skin surface at the current state: each of its
     * vertices with its reference position and its displacement along the
     * request's normal, sorted by position, on every rank (collective).
     */
    std::vector<ProfilePoint>
    surface_profile() const;

  private:
    /** The displacements at the request's top-surface points. */
    void
    add_surface_points(StudySample &s) const;
    /** The largest first principal stress away from the apex and the
     * sites tied at load @p t. */
    double
    max_principal_stress(const double t) const;

    const RunView<dim, LA>  &view;
    const RunRequest         request;
    std::vector<StudySample> recorded;
  };
} // namespace Suture

#endif
