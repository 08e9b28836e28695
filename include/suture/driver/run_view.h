#ifndef suture_driver_run_view_h
#define suture_driver_run_view_h

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/vector.h>

#include <suture/input/parameters_fwd.h>
#include <suture/io/diagnostics.h>
#include <suture/mesh/scene.h>
#include <suture/solver/linear_algebra.h>
#include <suture/solver/newton.h>

#include <vector>

namespace Suture
{
  template <int dim, class LA>
  class Solid;
  template <int dim, class LA>
  class ForceErrors;
  template <int dim, class VectorType>
  class StitchSet;
  template <int dim>
  class Material;
  template <int dim>
  class ContactPair;
  template <int dim>
  class DilatationProjection;
  class LinearSolver;

  /** What the run has done so far: solves, cuts and times. */
  struct RunCounters
  {
    /** of the increment being solved: its linear solves and step cuts */
    unsigned int increment_iterations = 0;
    unsigned int increment_cuts       = 0;
    /** converged load steps whose last tangent was not positive definite
     * (CHOLMOD): equilibria that are not stable */
    unsigned int unstable_steps = 0;
    /** over the run: linear solves of the finished increments, assemblies
     * and their wall times [s] */
    unsigned int total_iterations = 0;
    unsigned int assemblies       = 0;
    double       assembly_time = 0, solve_time = 0;
    /** over the run: the cost of the load steps that converged and of
     * those that failed (the fail-fast guard's measure) */
    StepWork work;
    /** the viscous stabilisation ('Solver/Stabilization fraction'): its
     * factor c (0: none yet), the energy dissipated in the current
     * increment and over the run [J/m in 2D, J in 3D], the largest share
     * of an increment's strain energy and where, and the releases of the
     * damping with their relaxation steps, linear solves and largest
     * change of the state [m] */
    double damping_factor = 0;
    /** the factor's present multiple (10 times more after each failed
     * sub-step from the second in a row, halved after each one that
     * converged, at least 1) and its largest */
    double damping_boost = 1, max_damping_boost = 1;
    /** damped sub-steps failed in a row */
    unsigned int damping_failures     = 0;
    double       increment_dissipated = 0, dissipated = 0;
    double       worst_dissipation_share     = 0;
    unsigned int worst_dissipation_increment = 0;
    unsigned int releases = 0, relaxations = 0, release_iterations = 0;
    double       release_change = 0;

    /** the linear solves so far, those of the current increment too */
    unsigned int
    iterations() const
    {
      return total_iterations + increment_iterations;
    }
  };

  /**
   * A read-only view of a running Solid, for the parts that report on it
   * (the increment output, the summary, the study sampler, the error
   * estimate): they read the run's state through it and never change it.
   * As ASPECT's SimulatorAccess: it is the Solid's friend, so the Solid
   * needs no accessor of its own.  The ghosted, gathered and condensed
   * vectors are computed on request (collective).
   */
  template <int dim, class LA>
  class RunView
  {
  public:
    using VectorType = typename LA::Vector;

    explicit RunView(const Solid<dim, LA> &solid);

    const Parameters::AllParameters &
    parameters() const;
    /** the run's timer: a report times itself in its own section */
    dealii::TimerOutput &
    timer() const;
    /** wall time since the run started [s] */
    double
    wall_time() const;

    const Scene<dim> &
    scene() const;
    const BoundaryNames &
    boundary_names() const;
    const dealii::Mapping<dim> &
    mapping() const;
    const dealii::DoFHandler<dim> &
    dof_handler() const;
    const dealii::QGauss<dim> &
    quadrature() const;

    /** the sites, the load sequence, the ties and their insertion states */
    const StitchSet<dim, VectorType> &
    stitches() const;
    /** the Material section's law */
    const Material<dim> &
    material() const;
    /** the law per material id, or nullptr with one law */
    const std::vector<const Material<dim> *> *
    region_laws() const;
    /** the mixed formulation's pressure projection (nullptr: none) */
    const DilatationProjection<dim> *
    mixed() const;
    /** the contact between the wound faces (nullptr: 'Contact/Mode =
     * off'), and whether its forces act */
    const ContactPair<dim> *
    contact() const;
    bool
    contact_active() const;
    /** a file scene's prescribed displacements and dead loads (nullptr:
     * none) */
    const SceneLoads<dim> *
    loads() const;
    /** the supports alone (closed), whose forces are the reactions */
    const dealii::AffineConstraints<double> &
    supports() const;

    /** the displacement (this rank's DoFs), and with the relevant DoFs
     * readable */
    const VectorType &
    solution() const;
    const VectorType &
    ghosted_solution() const;
    /** the displacement, every entry on every rank (collective) */
    const dealii::Vector<double> &
    localized_solution() const;
    /** the internal force with the hanging nodes' shares moved to their
     * parents, with ghosts: at supports and ties, the reactions */
    VectorType
    condensed_force() const;

    /** the last converged load step, its state's summary */
    const StepReport &
    last_step() const;
    const RunCounters &
    counters() const;
    /** the nodes of the mesh, for the geometric checks */
    const NodalGeometry<dim> &
    nodes() const;
    const LinearSolver &
    linear_solver() const;
    /** the stitch forces' error estimate (nullptr: not asked for) */
    ForceErrors<dim, LA> *
    errors() const;

  private:
    const Solid<dim, LA> &solid;
  };
} // namespace Suture

#endif
