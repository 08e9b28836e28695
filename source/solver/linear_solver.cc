#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>
#include <deal.II/distributed/tria_base.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe.h>
#include <deal.II/lac/precondition.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <suture/solver/linear_solver.h>

DEAL_II_DISABLE_EXTRA_DIAGNOSTICS
#include <Epetra_Map.h>
#include <Epetra_MultiVector.h>
#include <Teuchos_ParameterList.hpp>
DEAL_II_ENABLE_EXTRA_DIAGNOSTICS

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <map>
#include <sstream>

namespace Suture
{
  using namespace dealii;

  namespace
  {
    /** eps_ijk for i, j, k in 0..2 */
    double
    levi_civita(const unsigned int i,
                const unsigned int j,
                const unsigned int k)
    {
      if (i == j || j == k || i == k)
        return 0;
      return (j + 3 - i) % 3 == 1 ? 1.0 : -1.0;
    }
  } // namespace

  template <int dim>
  std::vector<Vector<double>>
  rigid_body_modes(const Mapping<dim>    &mapping,
                   const DoFHandler<dim> &dof_handler,
                   const bool             rotations)
  {
    const IndexSet    &owned = dof_handler.locally_owned_dofs();
    const unsigned int n     = owned.n_elements();
    // the reference point and the component of every owned DoF
    std::map<types::global_dof_index, Point<dim>> points;
    DoFTools::map_dofs_to_support_points(mapping, dof_handler, points);
    std::vector<Point<dim>>   X(n);
    std::vector<unsigned int> component(n);
    {
      const FiniteElement<dim>            &fe = dof_handler.get_fe();
      std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            cell->get_dof_indices(dofs);
            for (unsigned int i = 0; i < dofs.size(); ++i)
              if (owned.is_element(dofs[i]))
                component[owned.index_within_set(dofs[i])] =
                  fe.system_to_component_index(i).first;
          }
    }
    Point<dim> centroid;
    for (const auto &[dof, p] : points)
      if (owned.is_element(dof))
        {
          X[owned.index_within_set(dof)] = p;
          centroid += p / double(dof_handler.n_dofs());
        }
    centroid = Point<dim>(Utilities::MPI::sum(Tensor<1, dim>(centroid),
                                              dof_handler.get_communicator()));

    const unsigned int n_rotations = rotations ? (dim == 2 ? 1 : 3) : 0;
    std::vector<Vector<double>> out(dim + n_rotations, Vector<double>(n));
    for (unsigned int i = 0; i < n; ++i)
      {
        const unsigned int   c = component[i];
        const Tensor<1, dim> x = X[i] - centroid;
        out[c][i]              = 1;
        if (n_rotations == 0)
          continue;
        // rotation r about axis a (z alone in 2D): e_a x x, whose
        // component c is eps_cab x_b
        for (unsigned int r = 0; r < n_rotations; ++r)
          {
            const unsigned int a = dim == 2 ? 2 : r;
            double             v = 0;
            for (unsigned int b = 0; b < dim; ++b)
              v += levi_civita(c, a, b) * x[b];
            out[dim + r][i] = v;
          }
      }
    return out;
  }

  void
  tame_library_threads()
  {
    using SetInt = void (*)(int);
    if (auto *set = reinterpret_cast<SetInt>(
          dlsym(RTLD_DEFAULT, "openblas_set_num_threads")))
      set(1);
    if (auto *set =
          reinterpret_cast<SetInt>(dlsym(RTLD_DEFAULT, "omp_set_dynamic")))
      set(1);
  }

  double
  LinearSolverStatistics::iterations_per_solve() const
  {
    const unsigned int iterative = solves - direct_solves;
    return iterative > 0 ? double(krylov_iterations) / iterative : 0.0;
  }

  struct LinearSolver::Amg
  {
    TrilinosWrappers::SparseMatrix      matrix;
    TrilinosWrappers::PreconditionAMG   preconditioner;
    std::unique_ptr<Epetra_MultiVector> null_space;
  };

  LinearSolver::LinearSolver() = default;

  LinearSolver::~LinearSolver() = default;

  template <int dim>
  void
  LinearSolver::configure(const Parameters::LinearSolver &parameters,
                          const Mapping<dim>             &mapping,
                          const DoFHandler<dim>          &dof_handler,
                          const bool                      trilinos)
  {
    settings = parameters;
    use_amg  = parameters.type == Parameters::LinearSolverType::amg_cg ||
              (parameters.type == Parameters::LinearSolverType::automatic &&
               dof_handler.n_dofs() > parameters.direct_limit_in(dim));
    amg.reset();
    modes.clear();
    owned            = dof_handler.locally_owned_dofs();
    distributed_mesh = trilinos;
    // a new space: a new symbolic analysis
    cholesky.reset();
    factor_shifted = false;
    if (!use_amg && !trilinos &&
        parameters.direct == Parameters::DirectSolver::cholmod)
      cholesky = std::make_unique<SparseCholesky>(
        parameters.nested_dissection ? CholeskyOrdering::nested_dissection :
                                       CholeskyOrdering::minimum_degree);
    if (use_amg)
      modes =
        rigid_body_modes(mapping, dof_handler, parameters.rigid_body_modes);
  }

  void
  LinearSolver::build_amg(const SparseMatrix<double> &K)
  {
    amg = std::make_unique<Amg>();
    amg->matrix.reinit(K);
    initialize_amg();
  }

  void
  LinearSolver::build_amg(const TrilinosWrappers::SparseMatrix &K)
  {
    // a copy: the hierarchy is reused while K is assembled anew
    amg = std::make_unique<Amg>();
    amg->matrix.copy_from(K);
    initialize_amg();
  }

  void
  LinearSolver::initialize_amg()
  {
    Timer                                             t;
    TrilinosWrappers::PreconditionAMG::AdditionalData data;
    data.elliptic              = true;
    data.higher_order_elements = true;
    data.smoother_sweeps       = 2;
    data.aggregation_threshold = 0.02;
    Teuchos::ParameterList              list;
    std::unique_ptr<Epetra_MultiVector> unused;
    data.set_parameters(list, unused, amg->matrix);

    // the near null space, laid out as ML reads it (one contiguous column
    // per mode over the matrix's rows)
    const Epetra_Map &map = amg->matrix.trilinos_matrix().OperatorDomainMap();
    amg->null_space =
      std::make_unique<Epetra_MultiVector>(map, int(modes.size()));
    for (unsigned int m = 0; m < modes.size(); ++m)
      for (int row = 0; row < map.NumMyElements(); ++row)
        (*amg->null_space)[m][row] =
          modes[m][owned.index_within_set(map.GID(row))];
    list.set("null space: type", "pre-computed");
    list.set("null space: dimension", amg->null_space->NumVectors());
    list.set("null space: vectors", amg->null_space->Values());
    amg->preconditioner.initialize(amg->matrix, list);
    first_after_setup = true;
    ++stats.amg_setups;
    stats.setup_time += t.wall_time();
  }

  void
  LinearSolver::solve_directly(const SparseMatrix<double>  &K,
                               Vector<double>              &x,
                               const Vector<double>        &b,
                               const bool                   descent,
                               const std::function<bool()> &convexify)
  {
    ++stats.direct_solves;
    // fault injection for the test of a failed linear solve
    // (scenes/singular_tangent): the LU factorisation of a zero matrix of
    // K's pattern, which UMFPACK reports as singular
    if (std::getenv("SUTURE_TEST_SINGULAR_TANGENT") != nullptr)
      {
        SparseMatrix<double> zero(K.get_sparsity_pattern());
        direct.initialize(zero);
      }
    if (cholesky != nullptr)
      {
        const unsigned int analyses = cholesky->analyses;
        bool               definite = cholesky->factorize(K);
        factor_shifted              = false;
        // the tangent without the contact's curvature, if that was what
        // made it indefinite
        if (!definite && descent && convexify && convexify())
          {
            definite = cholesky->factorize(K);
            if (definite)
              ++stats.convexified;
          }
        stats.analyses += cholesky->analyses - analyses;
        stats.last_indefinite = !definite;
        if (!definite)
          {
            ++stats.indefinite;
            stats.indefinite_dof = cholesky->pivot();
            for (double mu = 1e-6; descent && !definite && mu < 2e3; mu *= 10)
              definite = cholesky->factorize(K, mu);
            factor_shifted = definite;
            if (definite)
              ++stats.shifted;
          }
        if (definite)
          {
            cholesky->solve(x, b);
            return;
          }
      }
    // LU pivots where Cholesky cannot
    direct.initialize(K);
    direct.vmult(x, b);
  }

  double
  LinearSolver::negative_curvature(const SparseMatrix<double>      &K,
                                   Vector<double>                  &x,
                                   const AffineConstraints<double> &c,
                                   const unsigned int iterations) const
  {
    if (!factor_shifted)
      return 0;
    Vector<double> d(K.m()), y(K.m()), Kx(K.m());
    for (unsigned int i = 0; i < K.m(); ++i)
      d(i) = std::abs(K.diag_element(i));
    const auto rayleigh = [&]() {
      K.vmult(Kx, x);
      double xDx = 0;
      for (unsigned int i = 0; i < x.size(); ++i)
        xDx += x(i) * d(i) * x(i);
      return xDx > 0 ? (x * Kx) / xDx : 0.0;
    };
    c.set_zero(x);
    if (x.linfty_norm() == 0)
      {
        x = 1;
        c.set_zero(x);
      }
    double theta = rayleigh();
    for (unsigned int k = 0; k < iterations; ++k)
      {
        y = x;
        y.scale(d);
        cholesky->solve(x, y);
        c.set_zero(x);
        x /= x.linfty_norm();
        const double previous = theta;
        theta                 = rayleigh();
        if (std::abs(theta - previous) <= 1e-3 * std::abs(theta))
          break;
      }
    c.distribute(x);
    x /= x.linfty_norm();
    return theta;
  }

  void
  LinearSolver::solve_directly(const TrilinosWrappers::SparseMatrix &K,
                               TrilinosWrappers::MPI::Vector        &x,
                               const TrilinosWrappers::MPI::Vector  &b)
  {
    SolverControl                  control(1, 0);
    TrilinosWrappers::SolverDirect solver(
      control,
      TrilinosWrappers::SolverDirect::AdditionalData(false, "Amesos_Klu"));
    solver.solve(K, x, b);
    ++stats.direct_solves;
  }

  void
  LinearSolver::solve(const SparseMatrix<double>  &K,
                      Vector<double>              &x,
                      const Vector<double>        &b,
                      const double                 relative_tolerance,
                      const bool                   descent,
                      const std::function<bool()> &convexify)
  {
    ++stats.solves;
    if (use_amg)
      solve_iteratively(K, x, b, relative_tolerance);
    else
      solve_directly(K, x, b, descent, convexify);
  }

  void
  LinearSolver::solve(const TrilinosWrappers::SparseMatrix &K,
                      TrilinosWrappers::MPI::Vector        &x,
                      const TrilinosWrappers::MPI::Vector  &b,
                      const double                          relative_tolerance,
                      const bool,
                      const std::function<bool()> &)
  {
    ++stats.solves;
    if (use_amg)
      solve_iteratively(K, x, b, relative_tolerance);
    else
      solve_directly(K, x, b);
  }

  void
  LinearSolver::solve_many(const SparseMatrix<double>        &K,
                           std::vector<Vector<double>>       &x,
                           const std::vector<Vector<double>> &b)
  {
    AssertDimension(x.size(), b.size());
    if (use_amg)
      {
        amg.reset();
        for (unsigned int k = 0; k < b.size(); ++k)
          solve(K, x[k], b[k]);
        return;
      }
    stats.solves += b.size();
    stats.direct_solves += b.size();
    if (cholesky != nullptr)
      {
        const unsigned int analyses = cholesky->analyses;
        const bool         definite = cholesky->factorize(K);
        factor_shifted              = false;
        stats.analyses += cholesky->analyses - analyses;
        // what the last factorisation found (an arc-length step's
        // stability), not counted among the Newton solves' indefinite ones
        stats.last_indefinite = !definite;
        if (!definite)
          stats.indefinite_dof = cholesky->pivot();
        if (definite)
          {
            for (unsigned int k = 0; k < b.size(); ++k)
              cholesky->solve(x[k], b[k]);
            return;
          }
      }
    direct.initialize(K);
    for (unsigned int k = 0; k < b.size(); ++k)
      direct.vmult(x[k], b[k]);
  }

  void
  LinearSolver::solve_many(const TrilinosWrappers::SparseMatrix             &K,
                           std::vector<TrilinosWrappers::MPI::Vector>       &x,
                           const std::vector<TrilinosWrappers::MPI::Vector> &b)
  {
    AssertDimension(x.size(), b.size());
    if (use_amg)
      {
        amg.reset();
        for (unsigned int k = 0; k < b.size(); ++k)
          solve(K, x[k], b[k]);
        return;
      }
    SolverControl                  control(1, 0);
    TrilinosWrappers::SolverDirect solver(
      control,
      TrilinosWrappers::SolverDirect::AdditionalData(false, "Amesos_Klu"));
    solver.initialize(K);
    for (unsigned int k = 0; k < b.size(); ++k)
      solver.solve(x[k], b[k]);
    stats.solves += b.size();
    stats.direct_solves += b.size();
  }

  template <class MatrixType, class VectorType>
  void
  LinearSolver::solve_iteratively(const MatrixType &K,
                                  VectorType       &x,
                                  const VectorType &b,
                                  const double      relative_tolerance)
  {
    const double tolerance =
      (relative_tolerance > 0 ? relative_tolerance :
                                settings.krylov_tolerance) *
      b.l2_norm();
    for (unsigned int attempt = 0; attempt < 2; ++attempt)
      {
        if (!amg || attempt > 0)
          build_amg(K);
        SolverControl        control(settings.max_krylov_iterations, tolerance);
        SolverCG<VectorType> cg(control);
        x = 0;
        try
          {
            cg.solve(K, x, b, amg->preconditioner);
          }
        catch (const SolverControl::NoConvergence &)
          {
            stats.krylov_iterations += control.last_step();
            ++stats.fallbacks;
            continue;
          }
        stats.krylov_iterations += control.last_step();
        if (first_after_setup)
          {
            iterations_after_setup = std::max(1u, control.last_step());
            first_after_setup      = false;
          }
        else if (control.last_step() >
                 settings.rebuild_growth * iterations_after_setup)
          amg.reset(); // the next solve builds a fresh hierarchy
        return;
      }
    // CG failed twice (e.g. an indefinite tangent): solve directly
    solve_directly(K, x, b);
  }

  std::string
  LinearSolver::name() const
  {
    if (!use_amg)
      return distributed_mesh    ? "direct (Amesos KLU)" :
             cholesky != nullptr ? "direct (CHOLMOD Cholesky)" :
                                   "direct (UMFPACK)";
    return std::string("AMG-CG (ML, ") +
           (settings.rigid_body_modes ? "rigid-body modes" : "translations") +
           ")";
  }

  bool
  LinearSolver::iterative() const
  {
    return use_amg;
  }

  const LinearSolverStatistics &
  LinearSolver::statistics() const
  {
    return stats;
  }

  std::string
  LinearSolver::verdict() const
  {
    return stats.fallbacks == 0 && stats.direct_solves == 0 ?
             "every CG solve converged" :
             std::to_string(stats.fallbacks) + " CG solves failed, " +
               std::to_string(stats.direct_solves) + " solved directly";
  }

  std::string
  LinearSolver::cost_summary(const unsigned int newton_iterations,
                             const unsigned int assemblies,
                             const double       assembly_time,
                             const double       solve_time) const
  {
    std::ostringstream out;
    out << "Newton: " << newton_iterations << " linear solves, " << assemblies
        << " assemblies; assembly " << std::setprecision(3) << assembly_time
        << " s, linear solves " << solve_time << " s (" << name() << ")";
    if (stats.solves > stats.direct_solves)
      out << "; " << stats.iterations_per_solve()
          << " CG iterations per solve, " << stats.amg_setups << " AMG setups ("
          << stats.setup_time << " s)";
    if (stats.fallbacks > 0)
      out << ", " << stats.fallbacks << " CG solves repeated";
    if (stats.analyses > 0)
      out << "; " << stats.analyses << " symbolic analyses";
    if (stats.convexified > 0)
      out << "; " << stats.convexified
          << " tangents positive definite once the contact's curvature was "
             "left out";
    if (stats.indefinite > 0)
      out << "; " << stats.indefinite << " tangents not positive definite ("
          << stats.shifted << " solved shifted, "
          << stats.indefinite - stats.shifted << " by UMFPACK)";
    return out.str();
  }

  const Parameters::LinearSolver &
  LinearSolver::parameters() const
  {
    return settings;
  }

  template std::vector<Vector<double>>
  rigid_body_modes(const Mapping<2> &, const DoFHandler<2> &, const bool);
  template std::vector<Vector<double>>
  rigid_body_modes(const Mapping<3> &, const DoFHandler<3> &, const bool);
  template void
  LinearSolver::configure(const Parameters::LinearSolver &,
                          const Mapping<2> &,
                          const DoFHandler<2> &,
                          const bool);
  template void
  LinearSolver::configure(const Parameters::LinearSolver &,
                          const Mapping<3> &,
                          const DoFHandler<3> &,
                          const bool);
} // namespace Suture
