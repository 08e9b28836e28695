#ifndef suture_adaptivity_error_estimate_h
#define suture_adaptivity_error_estimate_h

#include <deal.II/base/index_set.h>
#include <deal.II/base/tensor_function.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/lac/affine_constraints.h>

#include <suture/assembly/contact.h>
#include <suture/material/material.h>
#include <suture/material/material_parameters.h>
#include <suture/solver/linear_algebra.h>
#include <suture/solver/linear_solver.h>
#include <suture/solver/linear_solver_parameters.h>

#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

/**
 * Goal-oriented (dual-weighted residual) estimates of the discretisation
 * error in reactions: the force a stitch exerts is the internal force at
 * its tied DoFs, a reaction.  Written as a residual functional
 * (Babuska & Miller, Int. J. Numer. Meth. Engng 20, 1984),
 *   Q(u) = R(u)(l),   R(u)(v) = int P(u) : Grad v - b0 . v dV,
 * with a lift l that is 1 at the reaction's DoFs (in its direction) and 0
 * at every other constrained one, Q does not depend on how l is extended
 * into the body, for the exact u as for u_h (R(u_h)(v_h) = 0 for every
 * admissible v_h).  The influence function w = l + z, z admissible
 * (homogeneous constraints), with R'(u_h)(v, w) = 0 for every admissible
 * v, gives the dual-weighted-residual estimate of Becker & Rannacher
 * (Acta Numerica 10, 2001)
 *   Q(u) - Q_h(u_h) ~ R(u_h)(w) - Q_h(u_h).
 * R(u_h)(w_h) = Q_h for the w_h of the primal space itself (Galerkin
 * orthogonality), so w is approximated one degree higher on the same mesh,
 * Q_{p+1}.  For a reaction the first-order estimate is not enough in a
 * non-linear problem: its remainder R''(e, e, w)/2 is as small as the
 * error itself (both O(h^2p)), because w is of order one where the
 * reaction acts (measured: effectivity 0.45 on the manufactured solution
 * of the tests).  So the residual is taken at the enriched state
 * u_{p+1} instead: Newton on the Q_{p+1} problem from u_h, its first step
 * du on the dual problems' tangent.  One step leaves a remainder of third
 * order, but it is not small where the step is large (near the bite ends,
 * with contact: 72% of Q_{p+1} - Q_h after one step on the contact
 * scene's graded mesh), so the steps go on, damped where a step inverts
 * an element or does not lower the residual, until the goals change by
 * less than 1e-3 of the largest estimate from one step to the next, or the
 * residual is 1e-8 of the internal forces (at most 8 steps, each with its
 * own tangent).
 * The corrected value Q_h + eta = R(u_{p+1})(w) is then the enriched
 * solution's reaction; in a linear problem one step reaches it.
 *
 * All goals share the enriched tangent at u_h: one assembly, one
 * factorisation (or one AMG hierarchy), a back substitution for du and
 * one per goal, and one more residual assembly.
 *
 * With contact (contact.h) the residual carries the penalty's forces, and
 * the tangent their Hessian: the enriched space gets a contact pair of its
 * own, on the same surfaces with the same penalty (the same faces, so the
 * same eps = alpha E' / 2h), sampled at p + 2 Gauss points per face.  The
 * problem whose error is estimated is then the penalised one on this mesh;
 * the penalty's own error (the penetration, a reported fraction of an
 * element) is a model error, not a discretisation error.  The penalty
 * energy is convex in the gap on the active set and its Hessian symmetric,
 * so the dual problem has the same tangent as the Newton step.
 */
namespace Suture
{
  /** A reaction's discrete value and its estimated error. */
  struct GoalEstimate
  {
    /** Q_h(u_h) */
    double value = 0;
    /** eta ~ Q(u) - Q_h(u_h) */
    double error = 0;
    /** the first-order estimate R(u_h)(w) - Q_h of a reaction, for
     * comparison: where it differs much from eta, the state is not in the
     * estimate's asymptotic range.  Of the potential energy: the
     * trapezoidal rule (r(u_h) + r(u_{p+1})) . du / 2, du = u_{p+1} - u_h, of
     * its change along the enriched step, r its derivative (internal minus dead
     * loads), which differs from eta by the step's cubic terms.  Of a
     * functional linear in the state (a point displacement): eta itself */
    double first_order_error = 0;

    /** The estimate extrapolated in the degree ('Error estimate/
     * Extrapolation in degree'): eta_{p+1} (the estimate above, with the
     * influence function one degree higher) and eta_{p+2} (two degrees
     * higher), and the fit Q = Q* + C q^-g in the degree q through Q_p,
     * Q_p + eta_{p+1}, Q_p + eta_{p+2}.  Where it fits, error is Q* - Q_p;
     * where not, error stays eta_{p+1} and note says why. */
    struct InDegree
    {
      double      enriched_error = 0, further_error = 0;
      bool        fitted   = false;
      double      exponent = 0;
      std::string note;
    };
    std::optional<InDegree> in_degree;

    /** eta_{p+1}: the second-order estimate of one degree higher */
    double
    one_degree_error() const
    {
      return in_degree ? in_degree->enriched_error : error;
    }

    /** whether eta_{p+1} and the first-order estimate agree to half of
     * eta_{p+1}: if not, the non-linear terms of the enriched step are not
     * small and the state is outside the estimate's asymptotic range */
    bool
    asymptotic() const
    {
      const double e = one_degree_error();
      return std::abs(e - first_order_error) <= 0.5 * std::abs(e);
    }

    /** Q_h + eta */
    double
    corrected() const
    {
      return value + error;
    }
  };

  /** What the estimate cost. */
  struct EstimateCost
  {
    /** DoFs of the enriched space */
    unsigned int dofs = 0;
    /** wall times [s]: space and constraints set up, assembly (tangent and
     * lift loads), the dual solves */
    double setup_time = 0, assembly_time = 0, solve_time = 0;
    /** Newton steps on the enriched problem from u_h, and whether they
     * settled (the goals changed by less than 1e-3 of the largest estimate
     * in the last step, or the residual fell to 1e-8 of the internal
     * forces at u_h) */
    unsigned int newton_steps = 0;
    bool         converged    = false;
    /** cells of u_h inverted at the enriched quadrature points, made
     * d-linear before Newton (flatten_inverted_cells()) */
    unsigned int flattened_cells = 0;
    /** no admissible Newton step (each inverted an element): the estimate
     * fell back to first order (the residual at u_h) */
    bool first_order = false;
  };

  /**
   * The enriched space Q_{p+1} (or Q_{p+2}) on the primal mesh, its equilibrium
   * system and linear solver; estimate() evaluates the goals.  With
   * DistributedAlgebra every rank holds its cells' part.
   */
  template <int dim, class LA = SerialAlgebra>
  class ReactionErrorEstimator
  {
  public:
    using VectorType = typename LA::Vector;

    /**
     * For the primal space @p primal (FESystem of dim FE_Q(p)), the law
     * @p material (small-strain with @p small_strain), the body force
     * @p body_force (nullptr: none), the solver settings of the run and
     * a law per material id @p laws ('Scene/Regions'; nullptr: @p material
     * everywhere).  The enriched space is Q_{p + increase}: 1 for the
     * estimate, 2 for the second space of its extrapolation in degree.
     */
    ReactionErrorEstimator(
      const dealii::DoFHandler<dim>            &primal,
      const Material<dim>                      &material,
      const bool                                small_strain,
      const Parameters::LinearSolver           &solver,
      const dealii::TensorFunction<1, dim>     *body_force = nullptr,
      const std::vector<const Material<dim> *> *laws       = nullptr,
      const unsigned int                        increase   = 1);
    ~ReactionErrorEstimator();

    /** A functional J of the state (a point displacement): its value at
     * a field of the enriched space given on it (distributed: ghosted).
     * Collective. */
    using StateFunctional =
      std::function<double(const dealii::DoFHandler<dim> &,
                           const VectorType &)>;

    /** How the run's contact pair is built on a DoFHandler (its surfaces,
     * penalty and modulus; the number of Gauss points per face from the
     * DoFHandler's degree). */
    using ContactFactory = std::function<std::unique_ptr<ContactPair<dim>>(
      const dealii::DoFHandler<dim> &)>;

    /** Contact between the run's surfaces: after this, reinit() builds a
     * contact pair on the enriched space with @p make, and estimate()
     * includes it while enable_contact(true) (contact 'auto' starts
     * without it, like the run). */
    void
    set_contact(ContactFactory make);
    void
    enable_contact(const bool on);

    /** Every DoF of the enriched space's contact surfaces (empty without
     * contact): the constraints and the DoFs a rank reads in estimate()
     * must hold them. */
    dealii::IndexSet
    contact_dofs() const;

    /** Distribute the enriched DoFs on the current mesh (after every mesh
     * change, before the constraints are made on enriched()). */
    void
    reinit();

    /** The enriched space, on which the caller states the constraints and
     * the lifts. */
    const dealii::DoFHandler<dim> &
    enriched() const;

    /**
     * The estimates of the goals whose lifts on enriched() are @p lifts
     * (owned entries; 1 at the reaction's DoFs, 0 at every other
     * constrained DoF), whose discrete values are @p values, at the
     * converged primal state @p u_h (distributed: ghosted).
     * @p constraints: the homogeneous constraints of the enriched space
     * (hanging nodes, supports, ties), closed; @p relevant: the DoFs this
     * rank reads (locally relevant and every DoF of the constraints;
     * unused on one rank).  @p boundary_data (owned; nullptr: none) is
     * how much the enriched space's prescribed values differ from those of
     * u_h, at the constrained DoFs (Dirichlet data that Q_p interpolates
     * only approximately; the ties and supports of the scenes are met
     * exactly in both spaces).
     *
     * Besides the reactions, the estimate of the energy (energy()) and of
     * every functional of @p functionals (functionals()): J(u_{p+1}) -
     * J(u_h), the change to the enriched state; no dual solve is needed.
     * Without @p converge, one Newton step stands for u_{p+1} (the
     * refinement indicators need the influence functions alone).
     */
    std::vector<GoalEstimate>
    estimate(const VectorType                        &u_h,
             const dealii::AffineConstraints<double> &constraints,
             const dealii::IndexSet                  &relevant,
             const std::vector<VectorType>           &lifts,
             const std::vector<double>               &values,
             const VectorType                        *boundary_data = nullptr,
             const std::vector<StateFunctional>      &functionals   = {},
             const bool                               converge      = true);

    /** After estimate(): the estimate of the potential energy, the strain
     * energy (with contact: and the penalty's, StateSummary::energy) and
     * the dead loads' potential (StateSummary::load_potential; 0 without
     * dead loads), its value the enriched quadrature's at u_h. */
    const GoalEstimate &
    energy() const;

    /** After estimate(): the estimates of its @p functionals, in order. */
    const std::vector<GoalEstimate> &
    functionals() const;

    /**
     * After estimate(): the refinement indicators of the goals' sum (or of
     * the goal set_goal_weights() chose), per
     * active cell (this rank's cells; 0 elsewhere), at the primal state
     * @p u_h (distributed: ghosted).  The first-order residual
     * R(u_h)(phi_i (w - I_h w)) of the summed influence function w, I_h w
     * its Q_p interpolant, is localised to every vertex i by the Q1
     * partition of unity phi_i (Richter & Wick, J. Comput. Appl. Math.
     * 279, 2015: no face terms, and the vertex values sum to the
     * estimate), and a cell gets sum_i |eta_i| / n_i over its vertices,
     * n_i the cells that share vertex i.  The contact forces, nodal forces
     * F_j of the enriched surface DoFs, test the nodal interpolant of
     * phi_i (w - I_h w): F_j phi_i(x_j) (w - I_h w)_j, which keeps the sum
     * over the vertices.
     */
    dealii::Vector<float>
    cell_indicators(const VectorType &u_h) const;

    /** The goal of cell_indicators(): the weight of each goal of
     * estimate() (empty: all 1, their sum; a single 1: that goal alone). */
    void
    set_goal_weights(const std::vector<double> &weights);

    /** The cost of the last estimate(). */
    const EstimateCost &
    cost() const;

  private:
    const dealii::DoFHandler<dim>            &primal;
    const Material<dim>                      &material;
    const bool                                small_strain;
    const Parameters::LinearSolver            solver_parameters;
    const dealii::TensorFunction<1, dim>     *body_force;
    const std::vector<const Material<dim> *> *laws;
    const dealii::MappingQ1<dim>              mapping;
    const dealii::FESystem<dim>               fe;
    dealii::DoFHandler<dim>                   dof_handler;
    dealii::AffineConstraints<double>         hanging;
    /** contact on the enriched space (nullptr: none) and whether it is on */
    ContactFactory                    make_contact;
    std::unique_ptr<ContactPair<dim>> contact;
    bool                              contact_on = false;
    /** the contact forces at u_h in the enriched space (ghosted; empty
     * without contact): their share of the indicators */
    VectorType contact_force;
    /** the Q1 space whose vertex functions localise the indicators */
    dealii::DoFHandler<dim> vertex_dofs;
    /** the goals' weights in the indicators' goal (empty: all 1) */
    std::vector<double> goal_weights;
    /** the weighted sum of the last estimate's influence functions, the
     * indicators' goal (ghosted) */
    VectorType   influence;
    LinearSolver linear_solver;
    EstimateCost last_cost;
    /** the last estimate's energy and functionals */
    GoalEstimate              energy_estimate;
    std::vector<GoalEstimate> functional_estimates;
  };
} // namespace Suture

#endif
