#ifndef suture_driver_increment_output_h
#define suture_driver_increment_output_h

#include <deal.II/base/point.h>
#include <deal.II/lac/vector.h>

#include <suture/driver/run_scene.h>
#include <suture/driver/run_view.h>
#include <suture/io/output.h>

#include <string>
#include <vector>

namespace Suture
{
  /**
   * What every converged increment of a run writes: its VTU record, its
   * stitch forces' file and its row of the table (increments.txt), and
   * what it adds to the run's history.  It reads the run through its
   * RunView; the series, the table and the history are its own (a
   * checkpoint saves and restores them).
   */
  template <int dim, class LA>
  class IncrementOutput
  {
  public:
    using VectorType = typename LA::Vector;

    /** Into the run folder @p directory. */
    IncrementOutput(const RunView<dim, LA> &view, const std::string &directory);

    /** Write increment @p increment (collective). */
    void
    write(const unsigned int increment);

    /**
     * One converged arc step ('Path following = arc-length') of
     * @p increment, at load @p t: its row of <run folder>/path.txt (the
     * load, the loads' factor, the probes, the energy, min det F, contact,
     * and @p stable: 1 if its last tangent was positive definite, 0 if
     * not, -1 if the linear solver cannot tell), the equilibrium path the
     * steps trace, limit points included (collective).
     */
    void
    write_path_point(const unsigned int increment,
                     const double       t,
                     const int          stable);

    /** The VTU series, the table and the history so far, and the largest
     * crossing of the flanks seen (a checkpoint saves and restores them). */
    OutputSeries &
    series();
    RunTable &
    table();
    RunHistory &
    history();
    double &
    max_overlap();

  private:
    /** The VTU record and <run folder>/stitch_forces-NNNN.csv. */
    void
    write_files(const unsigned int                   increment,
                const VectorType                    &u,
                const VectorType                    &force,
                const std::vector<StitchForce<dim>> &forces);
    /** The deformed positions of the two ends (left, right; the z = 0
     * face in 3D) of each stitch of @p forces: at a node its nodal
     * displacement, elsewhere (a bite's site between nodes) the field's
     * value there (collective). */
    std::vector<dealii::Point<dim>>
    stitch_ends(const std::vector<StitchForce<dim>> &forces,
                const dealii::Vector<double>        &all) const;
    /** The columns of the state: the mesh, the solves, the energy, the
     * deformation and the balance of the forces. */
    void
    add_state(const unsigned int                   increment,
              const VectorType                    &force,
              const std::vector<StitchForce<dim>> &forces);
    /** The loads' columns (a file scene's), the probes' and the
     * contact's. */
    void
    add_loads_and_contact(const VectorType &u, const VectorType &force);
    /** The tension and the gap of every stitch, and the history's row. */
    void
    add_stitches(const unsigned int                   increment,
                 const VectorType                    &u,
                 const VectorType                    &force,
                 const std::vector<StitchForce<dim>> &forces);

    const RunView<dim, LA> &view;
    const std::string       directory;
    OutputSeries            vtu;
    RunTable                rows;
    /** the arc steps' path (not kept by a checkpoint: after a restart it
     * holds the steps since) */
    RunTable     path;
    unsigned int path_steps = 0;
    RunHistory   run_history;
    double       largest_overlap = 0;
  };
} // namespace Suture

#endif
