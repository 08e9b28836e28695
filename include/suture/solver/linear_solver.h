#ifndef suture_solver_linear_solver_h
#define suture_solver_linear_solver_h

#include <deal.II/base/index_set.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <suture/solver/linear_solver_parameters.h>
#include <suture/solver/sparse_cholesky.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

/**
 * The linear solves of the equilibrium iterations: sparse direct (CHOLMOD's
 * Cholesky, UMFPACK's LU, Amesos KLU on distributed matrices) or conjugate
 * gradients preconditioned by Trilinos ML smoothed-aggregation AMG with the
 * rigid-body modes of elasticity as its near null space.
 */
namespace Suture
{
  /**
   * The near null space of elasticity on @p dof_handler: the dim
   * translations and, with @p rotations, the rigid rotations (1 in 2D, 3 in
   * 3D) about the centroid of the nodes, from their reference positions.
   * Vector j holds mode j at every locally owned DoF, entry i at the i-th
   * of them (at every DoF, in order, on a serial mesh).
   */
  template <int dim>
  std::vector<dealii::Vector<double>>
  rigid_body_modes(const dealii::Mapping<dim>    &mapping,
                   const dealii::DoFHandler<dim> &dof_handler,
                   const bool                     rotations);

  /**
   * Keep the threads of the libraries behind the direct solvers off the
   * cores they do not have (found at run time; nothing happens where a
   * library is not there):
   * - the BLAS on one thread, if it is OpenBLAS.  Measured on the bite
   *   scenes (Q2, 51k DoFs, 2 cores): CHOLMOD's factorisation takes
   *   0.25 s on one OpenBLAS thread and 0.47 s on two, whose threads
   *   compete with each other and with the assembly's.
   * - OpenMP's dynamic thread count.  Debian's CHOLMOD opens an OpenMP
   *   region of a fixed 4 threads on every large enough supernode (its
   *   compile-time CHOLMOD_OMP_NUM_THREADS), whatever OMP_NUM_THREADS
   *   says; with dynamic threads OpenMP gives it only the idle cores.
   *   Measured on the contact scene's half at 17k DoFs (Q2, 2 cores): 60
   *   factorisations and solves take 2.46 s instead of 3.70 s, and 1.2
   *   million futex calls go.  The loops in those regions write disjoint
   *   entries: the factor is the same on any number of threads.
   */
  void
  tame_library_threads();

  /** What the linear solves of a run cost. */
  struct LinearSolverStatistics
  {
    unsigned int solves = 0;
    /** of those, direct */
    unsigned int direct_solves     = 0;
    unsigned int krylov_iterations = 0;
    unsigned int amg_setups        = 0;
    /** CG solves that did not converge and were repeated */
    unsigned int fallbacks = 0;
    /** wall time in AMG setups [s] */
    double setup_time = 0;
    /**
     * direct solves whose tangent CHOLMOD found not positive definite; of
     * those, solved on a shifted tangent (a descent direction), and
     * CHOLMOD's symbolic analyses
     */
    unsigned int indefinite = 0, shifted = 0, analyses = 0;
    /** direct solves whose tangent was not positive definite until the
     * contact's part was made convex (not counted in indefinite) */
    unsigned int convexified = 0;
    /** the DoF whose pivot the last indefinite factorisation failed at */
    dealii::types::global_dof_index indefinite_dof = 0;
    /** whether the tangent of the last direct solve was not positive
     * definite */
    bool last_indefinite = false;

    /** CG iterations per iterative solve, 0 if there was none */
    double
    iterations_per_solve() const;

    /** For a checkpoint: the counts go on after a restart. */
    template <class Archive>
    void
    serialize(Archive &ar, const unsigned int)
    {
      ar &solves &direct_solves &krylov_iterations &amg_setups &fallbacks;
      ar &setup_time &indefinite &shifted &analyses            &indefinite_dof;
      ar &last_indefinite                                      &convexified;
    }
  };

  /**
   * The linear solver of every step, behind one call.  Default-constructed
   * it solves directly; configure() chooses by the parameters and the size
   * of the space, and must be called again whenever the DoFs change.  It
   * solves deal.II systems (directly with UMFPACK) and distributed
   * Trilinos ones (directly with Amesos KLU); AMG-CG is the same on both.
   */
  class LinearSolver
  {
  public:
    LinearSolver();
    ~LinearSolver();

    /**
     * Choose the solver for @p dof_handler's space ('Type = auto': by its
     * size) and, for AMG, compute the near null space.  Drops any AMG
     * hierarchy of an earlier space.
     */
    template <int dim>
    void
    configure(const Parameters::LinearSolver &parameters,
              const dealii::Mapping<dim>     &mapping,
              const dealii::DoFHandler<dim>  &dof_handler,
              const bool                      trilinos = false);

    /**
     * Solve K x = b (x is overwritten), iteratively to @p relative_tolerance
     * of |b| (0: the configured Krylov tolerance).  K must be symmetric
     * positive definite for CG; a CG solve that fails is repeated on a fresh
     * hierarchy, then directly.  A tangent CHOLMOD finds not positive
     * definite is counted; with @p descent (a Newton step that only needs
     * a direction in which the energy falls) its diagonal is raised,
     * K_ii (1 + mu) for mu = 1e-6, 1e-5, ..., 1e3, until it is (Newton with
     * a modified Hessian, Nocedal & Wright, Numerical Optimization,
     * sec. 3.4), so that the iteration goes down in energy, toward a stable
     * state; without @p descent, or if no shift helps, UMFPACK solves the
     * system as it is.  Before that, with @p descent, @p convexify (if
     * given) may assemble K anew without a part known to be an artefact
     * (the contact's curvature, ContactPair::assemble()) and return true;
     * K is then factorised once more, and a tangent positive definite now
     * is counted as convexified, not indefinite.
     */
    void
    solve(const dealii::SparseMatrix<double> &K,
          dealii::Vector<double>             &x,
          const dealii::Vector<double>       &b,
          const double                        relative_tolerance = 0,
          const bool                          descent            = false,
          const std::function<bool()>        &convexify          = {});
    void
    solve(const dealii::TrilinosWrappers::SparseMatrix &K,
          dealii::TrilinosWrappers::MPI::Vector        &x,
          const dealii::TrilinosWrappers::MPI::Vector  &b,
          const double                                  relative_tolerance = 0,
          const bool                                    descent   = false,
          const std::function<bool()>                  &convexify = {});

    /**
     * Solve K x_k = b_k for every k on one factorisation (or one AMG
     * hierarchy, built afresh on K): the dual problems of the error
     * estimate, which share their matrix.  An indefinite K is solved by
     * UMFPACK (LU) directly; with AMG, each CG solve goes to the configured
     * Krylov tolerance and, if it fails, to a direct solve of that system.
     */
    void
    solve_many(const dealii::SparseMatrix<double>        &K,
               std::vector<dealii::Vector<double>>       &x,
               const std::vector<dealii::Vector<double>> &b);
    void
    solve_many(const dealii::TrilinosWrappers::SparseMatrix             &K,
               std::vector<dealii::TrilinosWrappers::MPI::Vector>       &x,
               const std::vector<dealii::TrilinosWrappers::MPI::Vector> &b);

    /**
     * The direction of most negative curvature of @p K, the mode along
     * which a state that has lost stability falls: inverse iteration
     * x <- (K + mu D)^-1 D x, D = |diag K|, on the factor of the last solve,
     * when CHOLMOD found that tangent not positive definite and factorised
     * it shifted by mu (the eigenvector of K v = theta D v with the
     * smallest theta dominates), from @p x, at most @p iterations times or
     * until theta changes by less than 1e-3.  The entries @p c constrains
     * are kept zero and distributed at the end.  Returns theta = x.Kx / x.Dx
     * with x scaled to max |x_i| = 1, or 0 if there is no shifted factor
     * (the last tangent was positive definite, or AMG, UMFPACK or KLU
     * solved it).
     */
    double
    negative_curvature(const dealii::SparseMatrix<double>      &K,
                       dealii::Vector<double>                  &x,
                       const dealii::AffineConstraints<double> &c,
                       const unsigned int iterations = 30) const;
    /** No shifted factor on the Trilinos back end: returns 0. */
    double
    negative_curvature(const dealii::TrilinosWrappers::SparseMatrix &,
                       dealii::TrilinosWrappers::MPI::Vector &,
                       const dealii::AffineConstraints<double> &,
                       const unsigned int = 30) const
    {
      return 0;
    }

    /** 'direct (CHOLMOD Cholesky)', 'direct (UMFPACK)', 'direct (Amesos
     * KLU)' on a distributed mesh, or 'AMG-CG (ML, rigid-body modes)' */
    std::string
    name() const;

    /** Whether the solves are iterative (and forcing terms apply). */
    bool
    iterative() const;

    const LinearSolverStatistics &
    statistics() const;

    /**
     * "every CG solve converged", or how many failed and were solved
     * directly: the deterministic verdict of a test-mode run.
     */
    std::string
    verdict() const;

    /**
     * The cost line at the end of a run: "Newton: N linear solves, A
     * assemblies; assembly X s, linear solves Y s (name)", then the CG
     * iterations per solve, the AMG setups and the repeated solves.
     */
    std::string
    cost_summary(const unsigned int newton_iterations,
                 const unsigned int assemblies,
                 const double       assembly_time,
                 const double       solve_time) const;

    const Parameters::LinearSolver &
    parameters() const;

    /** The counts so far (a checkpoint keeps them). */
    LinearSolverStatistics &
    statistics()
    {
      return stats;
    }

  private:
    template <class MatrixType, class VectorType>
    void
    solve_iteratively(const MatrixType &K,
                      VectorType       &x,
                      const VectorType &b,
                      const double      relative_tolerance);
    void
    build_amg(const dealii::SparseMatrix<double> &K);
    void
    build_amg(const dealii::TrilinosWrappers::SparseMatrix &K);
    /** the preconditioner on amg->matrix, filled by build_amg() */
    void
    initialize_amg();
    void
    solve_directly(const dealii::SparseMatrix<double> &K,
                   dealii::Vector<double>             &x,
                   const dealii::Vector<double>       &b,
                   const bool                          descent   = false,
                   const std::function<bool()>        &convexify = {});
    void
    solve_directly(const dealii::TrilinosWrappers::SparseMatrix &K,
                   dealii::TrilinosWrappers::MPI::Vector        &x,
                   const dealii::TrilinosWrappers::MPI::Vector  &b);

    /** until configure(): the defaults, solving directly (use_amg) */
    Parameters::LinearSolver            settings;
    bool                                use_amg = false;
    std::vector<dealii::Vector<double>> modes;
    /** the DoFs the modes' entries belong to (this rank's) */
    dealii::IndexSet owned;
    /** configured for Trilinos' matrices (direct: Amesos KLU) */
    bool                            distributed_mesh = false;
    dealii::SparseDirectUMFPACK     direct;
    std::unique_ptr<SparseCholesky> cholesky;
    /** cholesky holds the factor of a shifted tangent (the last solve's
     * K was not positive definite) */
    bool factor_shifted = false;
    /** the ML hierarchy and the matrix it was built on (Trilinos types) */
    struct Amg;
    std::unique_ptr<Amg> amg;
    /** CG iterations of the first solve after the last AMG setup */
    unsigned int           iterations_after_setup = 0;
    bool                   first_after_setup      = true;
    LinearSolverStatistics stats;
  };
} // namespace Suture

#endif
