// Running a scene: the Solid of the run's dimension and back end.

#include <deal.II/base/mpi.h>

#include <suture/driver/run_scene.h>
#include <suture/driver/solid.h>
#include <suture/input/parameters.h>

namespace Suture
{
  using namespace dealii;

  bool
  use_trilinos(const Parameters::AllParameters &p)
  {
    const unsigned int ranks = Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
    const auto         kind  = p.linear_solver.back_end;
    if (kind == Parameters::BackEnd::dealii && ranks > 1)
      throw InputError("parameter 'Linear solver/Back end' = deal.II holds "
                       "the matrix on one process, but the program runs on " +
                       std::to_string(ranks) +
                       " MPI ranks; use 'trilinos' (or 'auto'), or run "
                       "without mpirun");
    return kind == Parameters::BackEnd::trilinos ||
           (kind == Parameters::BackEnd::automatic && ranks > 1);
  }

  namespace
  {
    /** Call @p action with the Solid of @p parameters' dimension and back
     * end (use_trilinos()). */
    template <class Action>
    void
    with_solid(const Parameters::AllParameters &parameters,
               const ParameterHandler          &prm,
               const RunRequest                &request,
               const Action                    &action)
    {
      const bool trilinos = use_trilinos(parameters);
      if (parameters.geometry.dimension == 2 && !trilinos)
        {
          Solid<2, SerialAlgebra> solid(parameters, prm, request);
          action(solid);
        }
      else if (parameters.geometry.dimension == 2)
        {
          Solid<2, DistributedAlgebra> solid(parameters, prm, request);
          action(solid);
        }
      else if (!trilinos)
        {
          Solid<3, SerialAlgebra> solid(parameters, prm, request);
          action(solid);
        }
      else
        {
          Solid<3, DistributedAlgebra> solid(parameters, prm, request);
          action(solid);
        }
    }
  } // namespace

  void
  run_scene(const Parameters::AllParameters &parameters,
            const ParameterHandler          &prm)
  {
    with_solid(parameters, prm, RunRequest(), [](auto &solid) { solid.run(); });
  }

  RunResult
  run_scene(const Parameters::AllParameters &parameters,
            const ParameterHandler          &prm,
            const RunRequest                &request)
  {
    RunResult result;
    with_solid(parameters, prm, request, [&](auto &solid) {
      std::string failure;
      try
        {
          solid.run();
        }
      catch (const SolveFailure &e)
        {
          failure = e.what();
        }
      result = solid.result(failure);
    });
    return result;
  }

  void
  check_scene(const Parameters::AllParameters &parameters,
              const ParameterHandler          &prm)
  {
    with_solid(parameters, prm, RunRequest(), [](auto &solid) {
      solid.check();
    });
  }
} // namespace Suture
