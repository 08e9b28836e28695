
#include <suture/input/parameter_checks.h>
#include <suture/solver/linear_solver_parameters.h>

#include <regex>

namespace Suture
{
  using namespace dealii;

  namespace Parameters
  {
    void
    LinearSolver::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Linear solver");
      {
        prm.declare_entry(
          "Back end",
          "auto",
          Patterns::Selection("auto|deal.II|trilinos"),
          "Whose vectors and matrices hold the equilibrium system.  The mesh "
          "is always a p4est parallel::distributed::Triangulation, split "
          "over the MPI ranks (mpirun -np N), and every feature runs on any "
          "number of ranks.  'deal.II': deal.II's sparse matrices, direct "
          "solves by UMFPACK; one MPI rank only (UMFPACK is serial). "
          "'trilinos': Trilinos' distributed matrices, direct solves by "
          "Amesos KLU, a parallel VTU (.pvtu) per increment on more than "
          "one rank. 'auto': deal.II on one rank, trilinos on more.");
        prm.declare_entry(
          "Type",
          "auto",
          Patterns::Selection("auto|direct|amg_cg"),
          "'direct': sparse direct ('Direct solver'). 'amg_cg': conjugate gradients "
          "preconditioned by Trilinos ML smoothed-aggregation AMG. 'auto': "
          "direct up to 'Direct solver limit' DoFs, amg_cg above.");
        prm.declare_entry(
          "Direct solver",
          "cholmod",
          Patterns::Selection("cholmod|umfpack"),
          "The sparse direct solver of the deal.II back end. 'cholmod': "
          "CHOLMOD's supernodal Cholesky factorisation of the symmetric "
          "tangent, its symbolic analysis (ordering, supernodes) done once "
          "per mesh and reused by every Newton iteration; a tangent that "
          "is not positive definite (an instability, a locking scene) is "
          "factorised by UMFPACK instead and counted. 'umfpack': UMFPACK's "
          "LU for every solve. The Trilinos back end solves directly with "
          "Amesos KLU.");
        prm.declare_entry(
          "Cholesky ordering",
          "nested_dissection",
          Patterns::Selection("nested_dissection|minimum_degree"),
          "The fill-reducing ordering of 'Direct solver = cholmod': METIS' "
          "nested dissection or approximate minimum degree (AMD).");
        prm.declare_entry(
          "Direct solver limit",
          "auto",
          Patterns::Anything(),
          "Largest number of DoFs 'Type = auto' solves directly: a positive "
          "integer, or 'auto': 1000000 in 2D, 150000 in 3D, where a direct "
          "solve stops being faster than AMG-CG (doc/solvers.md).");
        prm.declare_entry(
          "Near null space",
          "rigid_body",
          Patterns::Selection("rigid_body|translations"),
          "What ML is told about the near null space of elasticity: "
          "'rigid_body' gives the translations and the rotations (1 in 2D, "
          "3 in 3D) built from the nodes' reference positions; "
          "'translations' the constant modes alone (ML's default use in "
          "deal.II), with which the iterations grow under refinement.");
        prm.declare_entry("Krylov tolerance",
                          "1e-8",
                          Patterns::Double(0.0, 1.0),
                          "CG stops when the residual is this fraction of "
                          "the right-hand side (with Eisenstat-Walker: the "
                          "smallest forcing term).");
        prm.declare_entry("Eisenstat-Walker",
                          "false",
                          Patterns::Bool(),
                          "Inexact Newton: solve iteration k only to "
                          "eta_k = min(0.1, 0.9 (r_k / r_k-1)^2) of its "
                          "right-hand side (choice 2 of Eisenstat & Walker, "
                          "SIAM J. Sci. Comput. 17 (1996) 16-32), never "
                          "below 'Krylov tolerance'.");
        prm.declare_entry("Max Krylov iterations",
                          "1000",
                          Patterns::Integer(1),
                          "CG gives up after this many iterations; the "
                          "solve is then repeated on a fresh hierarchy and, "
                          "failing that, directly (said in the log).");
        prm.declare_entry("AMG rebuild growth",
                          "1.5",
                          Patterns::Double(1.0),
                          "The AMG hierarchy built on one tangent is reused "
                          "for the next ones until a solve needs this many "
                          "times the iterations of the first solve after "
                          "the build; 1 rebuilds for every solve.");
      }
      prm.leave_subsection();
    }

    void
    LinearSolver::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Linear solver");
      {
        const std::string b     = prm.get("Back end");
        back_end                = b == "deal.II"  ? BackEnd::dealii :
                                  b == "trilinos" ? BackEnd::trilinos :
                                                    BackEnd::automatic;
        const std::string t     = prm.get("Type");
        type                    = t == "auto"   ? LinearSolverType::automatic :
                                  t == "direct" ? LinearSolverType::direct :
                                                  LinearSolverType::amg_cg;
        const std::string limit = prm.get("Direct solver limit");
        if (limit == "auto")
          direct_limit = 0;
        else
          {
            // at most 10 digits, so that the bound check cannot overflow
            if (!std::regex_match(limit, std::regex("[1-9][0-9]{0,9}")) ||
                std::stoll(limit) > 2000000000)
              reject("Linear solver",
                     "Direct solver limit",
                     limit,
                     "must be 'auto' or a whole number of DoFs from 1 to "
                     "2000000000");
            direct_limit = static_cast<unsigned int>(std::stoll(limit));
          }
        direct = prm.get("Direct solver") == "cholmod" ? DirectSolver::cholmod :
                                                         DirectSolver::umfpack;
        nested_dissection = prm.get("Cholesky ordering") == "nested_dissection";
        rigid_body_modes  = prm.get("Near null space") == "rigid_body";
        krylov_tolerance  = prm.get_double("Krylov tolerance");
        eisenstat_walker  = prm.get_bool("Eisenstat-Walker");
        max_krylov_iterations = prm.get_integer("Max Krylov iterations");
        rebuild_growth        = prm.get_double("AMG rebuild growth");
      }
      prm.leave_subsection();
    }
  } // namespace Parameters
} // namespace Suture
