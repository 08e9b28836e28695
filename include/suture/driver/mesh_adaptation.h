#ifndef suture_driver_mesh_adaptation_h
#define suture_driver_mesh_adaptation_h

#include <deal.II/lac/vector.h>

namespace Suture
{
  template <int dim, class LA>
  class Solid;

  /**
   * Adaptive refinement of a run (mesh_adaptation.cc): estimate, mark and
   * refine (and coarsen) the mesh, carry the state to the new mesh and
   * re-equilibrate it there, or solve afresh when that fails; and the
   * check of an adaptive run against a fresh solve on its final mesh.
   */
  template <int dim, class LA>
  class MeshAdaptation
  {
  public:
    explicit MeshAdaptation(Solid<dim, LA> &solid);

    /**
     * Estimate, mark and refine (and coarsen) the mesh at the load of
     * @p increment, transfer the displacement and the stitches' insertion
     * states (p4est's SolutionTransfer), and re-equilibrate on the new mesh
     * (reequilibrate()).  If that fails, warn and solve increments
     * 1..@p increment afresh on the new mesh.
     */
    void
    refine(const unsigned int increment);

    /**
     * Solve the whole sequence again from u = 0 on the current mesh and
     * print how far the current state lies from that fresh solve.
     */
    void
    compare_with_fresh_solve();

  private:
    /** Mark with @p indicators (goal-oriented; else the Adaptivity
     * section's own) at load @p t, refine, and carry the state over. */
    void
    refine_and_transfer(const dealii::Vector<float> &indicators,
                        const double                 t);
    /**
     * Re-equilibrate the transferred state at load @p t: a homotopy from
     * the transferred state (pseudo load 0, which it satisfies) to
     * equilibrium (pseudo load 1) that holds the share 1 - b of the
     * transferred state's residual and pulls the ties it does not meet to
     * their targets, so that a halved step is a smaller problem; the
     * Solid's march() cuts it.  Throws SolveFailure when the cuts run out.
     */
    void
    reequilibrate(const double t);

    Solid<dim, LA> &solid;
  };
} // namespace Suture

#endif
