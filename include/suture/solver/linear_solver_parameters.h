#ifndef suture_solver_linear_solver_parameters_h
#define suture_solver_linear_solver_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <suture/input/input_error.h>


/**
 * The Linear solver section: direct or AMG-CG, and the linear algebra back end.
 */
namespace Suture
{
  namespace Parameters
  {
    /** Which linear solver a Newton iteration uses. */
    enum class LinearSolverType
    {
      /** direct below 'Direct solver limit' DoFs, AMG-CG above */
      automatic,
      /** sparse direct (UMFPACK) */
      direct,
      /** conjugate gradients with Trilinos ML algebraic multigrid */
      amg_cg
    };

    /** Which sparse direct solver factorises a deal.II matrix. */
    enum class DirectSolver
    {
      /** CHOLMOD's supernodal Cholesky, symbolic analysis reused; LU where
       * the tangent is not positive definite */
      cholmod,
      /** UMFPACK's LU */
      umfpack
    };

    /** Whose vectors and matrices the linear algebra uses. */
    enum class BackEnd
    {
      /** deal.II's on one MPI rank, Trilinos' on more */
      automatic,
      /** deal.II's sparse matrices (UMFPACK direct solves): one rank */
      dealii,
      /** Trilinos' distributed ones (Amesos KLU direct solves) */
      trilinos
    };

    struct LinearSolver
    {
      BackEnd          back_end = BackEnd::automatic;
      LinearSolverType type     = LinearSolverType::automatic;
      /** 'Direct solver limit', 0 for 'auto' (see direct_limit_in()) */
      unsigned int direct_limit = 0;
      /** the DoFs up to which 'Type = auto' solves directly in @p dim
       * dimensions: the given limit, or by measurement 1000000 in 2D and
       * 150000 in 3D */
      unsigned int
      direct_limit_in(const unsigned int dim) const
      {
        return direct_limit > 0 ? direct_limit : dim == 2 ? 1000000 : 150000;
      }
      DirectSolver direct = DirectSolver::cholmod;
      /** nested dissection (METIS) for CHOLMOD, else minimum degree */
      bool nested_dissection = true;
      /** hand ML the rotations too, not only the translations */
      bool   rigid_body_modes = true;
      double krylov_tolerance = 1e-8;
      /** Eisenstat-Walker forcing terms instead of a fixed tolerance */
      bool         eisenstat_walker      = false;
      unsigned int max_krylov_iterations = 1000;
      /** rebuild the AMG hierarchy when iterations grow by this factor */
      double rebuild_growth = 1.5;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };
  } // namespace Parameters
} // namespace Suture

#endif
