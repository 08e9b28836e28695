#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <suture/driver/run_scene.h>
#include <suture/input/parameters.h>
#include <suture/io/run_folder.h>
#include <suture/solver/linear_solver.h>
#include <suture/solver/newton.h>
#include <suture/studies/model_reductions.h>
#include <suture/studies/orientation_study.h>
#include <suture/studies/refinement_study.h>
#include <suture/studies/sequence_study.h>
#include <suture/studies/verification.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <streambuf>
#include <string>
#include <thread>

namespace
{
  void
  print_usage(std::ostream &out)
  {
    out << "Usage: suture <file.prm>     run the scene of a parameter file\n"
           "       suture --restart <file.prm>  resume the file's run from "
           "its last checkpoint ('Output/Checkpoint every')\n"
           "       suture --check <file.prm>  read and check the file, build "
           "the mesh, write nothing\n"
           "       suture --run-directory <file.prm>  print the folder the "
           "file's run writes to\n"
           "       suture --defaults     print every parameter with its "
           "default and documentation\n"
           "Exit codes: 0 done, 2 bad input (nothing written), 3 an "
           "increment failed or a file could not be written (the converged "
           "increments and every complete file are kept), 1 other "
           "errors.\n";
  }

  /**
   * End a failed run with exit code @p code and @p message (on stderr).
   * On one rank: say it and return the code.  On several, the failing
   * ranks meet at a non-blocking barrier of their own communicator
   * @p errors: when every rank failed (an input error or a failed solve is
   * found by all ranks alike), rank 0 says it and all return the code;
   * when some rank is still elsewhere after 10 s (waiting for a rank that
   * failed alone), the failing ranks say what they found and MPI_Abort
   * ends the whole job with the code, so that no rank is left hanging.
   */
  int
  fail(const int code, const std::string &message, MPI_Comm errors)
  {
    const unsigned int rank = dealii::Utilities::MPI::this_mpi_process(errors);
    if (dealii::Utilities::MPI::n_mpi_processes(errors) == 1)
      {
        std::cerr << message << std::endl;
        return code;
      }
    MPI_Request request;
    MPI_Ibarrier(errors, &request);
    int        all_failed = 0;
    const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (!all_failed && std::chrono::steady_clock::now() < deadline)
      {
        MPI_Test(&request, &all_failed, MPI_STATUS_IGNORE);
        if (!all_failed)
          std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
    if (all_failed)
      {
        if (rank == 0)
          std::cerr << message << std::endl;
        return code;
      }
    std::cerr << (rank == 0 ? "" : "MPI rank " + std::to_string(rank) + ": ")
              << message
              << "\n(the other MPI ranks did not fail with it: ending the "
                 "job)"
              << std::endl;
    MPI_Abort(MPI_COMM_WORLD, code);
    return code;
  }

  /**
   * A run started without mpirun is an MPI singleton, for which Open MPI
   * starts a daemon and probes every network transport: 0.4 s of each run
   * on a workstation, longer than a small scene takes.  Without a launcher
   * (no OMPI_COMM_WORLD_SIZE or PMIX_RANK in the environment) the
   * singleton is told to stay isolated and to use the plain transport
   * layer; a value the user set is kept.
   */
  void
  isolate_mpi_singleton()
  {
    if (std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK"))
      return;
    setenv("OMPI_MCA_ess_singleton_isolated", "1", 0);
    setenv("OMPI_MCA_pml", "ob1", 0);
  }

  /** A study of the parameters: a manufactured-solution one aside. */
  bool
  is_study(const Suture::Parameters::AllParameters &parameters)
  {
    return !parameters.model_reductions.reductions.empty() ||
           !parameters.refinement_study.discretisations.empty() ||
           !parameters.sequence_study.orders.empty() ||
           !parameters.orientation_study.angles.empty();
  }

  /** rank 0 speaks for all: the other ranks run the same scenes and
   * studies, and what they print is discarded (by a buffer that takes
   * everything, so that the stream stays good for the libraries that write
   * to it too) */
  struct Discard : std::streambuf
  {
    int
    overflow(int c) override
    {
      return traits_type::not_eof(c);
    }
  };
  Discard discard;

  /** The study or the run of @p parameters. */
  void
  run_study_or_scene(const Suture::Parameters::AllParameters &parameters,
                     dealii::ParameterHandler                &prm)
  {
    using namespace Suture;
    // a study makes its folder before its runs build their meshes: the
    // scene is checked first, so that a refused mesh leaves nothing behind
    if (is_study(parameters))
      {
        // quietly: the study's runs report their meshes
        struct Quiet
        {
          std::streambuf *out = std::cout.rdbuf(&discard);
          std::streambuf *err = std::cerr.rdbuf(&discard);
          ~Quiet()
          {
            std::cout.rdbuf(out);
            std::cerr.rdbuf(err);
          }
        } quiet;
        check_scene(parameters, prm);
      }
    if (!parameters.model_reductions.reductions.empty())
      run_model_reductions(parameters, prm);
    else if (!parameters.refinement_study.discretisations.empty())
      run_refinement_study(parameters, prm);
    else if (!parameters.sequence_study.orders.empty())
      run_sequence_study(parameters, prm);
    else if (!parameters.orientation_study.angles.empty())
      run_orientation_study(parameters, prm);
    else
      run_scene(parameters, prm);
  }

  /** Read the parameter file @p arg and do what the command line asks:
   * check it, print its folder, or run it (afresh or from its last
   * checkpoint). */
  void
  run_file(const std::string &arg,
           const bool         check_only,
           const bool         where_only,
           const bool         restart)
  {
    using namespace Suture;
    const bool first_rank =
      dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
    dealii::ParameterHandler  prm;
    Parameters::AllParameters parameters = Parameters::read(arg, prm);
    parameters.output.restart            = restart;
    if (restart && (parameters.verification.domain !=
                      Parameters::ManufacturedDomain::none ||
                    is_study(parameters)))
      throw InputError("--restart resumes a single run; '" + arg +
                       "' describes a study (a manufactured-solution, "
                       "model-reduction, refinement, sequence or orientation "
                       "study)");
    // checks the back end against the rank count
    use_trilinos(parameters);
    if (where_only)
      {
        if (first_rank)
          std::cout << parameters.output.run_directory() << std::endl;
      }
    else if (check_only)
      {
        if (first_rank)
          std::cout << "Size estimate: "
                    << parameters.mesh.estimate_size(parameters).describe()
                    << std::endl;
        check_scene(parameters, prm);
        // the folder the run would take, refused as the run would
        check_run_directory(parameters.output.run_directory(), !restart);
        if (first_rank)
          std::cout << arg << ": parameters and mesh OK" << std::endl;
      }
    else if (parameters.verification.domain !=
             Parameters::ManufacturedDomain::none)
      run_manufactured_study(parameters, prm);
    else
      run_study_or_scene(parameters, prm);
  }
} // namespace

int
main(int argc, char *argv[])
{
  using namespace Suture;
  isolate_mpi_singleton();
  // a file size limit makes a write fail (and the run say which file)
  // instead of killing the process
  std::signal(SIGXFSZ, SIG_IGN);
  // threads: the cores of the node shared among its MPI ranks (the
  // assembly runs on them; DEAL_II_NUM_THREADS=k caps them)
  dealii::Utilities::MPI::MPI_InitFinalize mpi(
    argc, argv, dealii::numbers::invalid_unsigned_int);
  tame_library_threads();
  // input errors and failed solves are the same on every rank: rank 0 says
  // them
  const bool first_rank =
    dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  // the failing ranks' meeting point (see fail()), apart from every
  // communicator the run uses
  MPI_Comm errors;
  MPI_Comm_dup(MPI_COMM_WORLD, &errors);
  if (!first_rank)
    std::cout.rdbuf(&discard);
  // rank 0's console, kept in the run folder's log.txt once there is one
  start_run_log();
  try
    {
      const bool check_only = argc == 3 && std::string(argv[1]) == "--check";
      const bool where_only =
        argc == 3 && std::string(argv[1]) == "--run-directory";
      const bool restart = argc == 3 && std::string(argv[1]) == "--restart";
      if (argc != 2 && !check_only && !where_only && !restart)
        {
          print_usage(std::cerr);
          return 2;
        }
      const std::string arg = argv[argc - 1];
      if (arg == "--help" || arg == "-h")
        {
          print_usage(std::cout);
          return 0;
        }
      if (arg == "--defaults")
        {
          dealii::ParameterHandler prm;
          Parameters::AllParameters::declare_parameters(prm);
          prm.print_parameters(std::cout, dealii::ParameterHandler::PRM);
          return 0;
        }

      // fault injection for the test of the error path (input/mpi_error_path)
      if (const char *rank = std::getenv("SUTURE_TEST_FAIL_RANK");
          rank != nullptr &&
          std::to_string(
            dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD)) == rank)
        throw std::runtime_error("injected failure (SUTURE_TEST_FAIL_RANK)");

      run_file(arg, check_only, where_only, restart);
    }
  catch (const InputError &e)
    {
      return fail(2, std::string("Input error: ") + e.what(), errors);
    }
  catch (const SolveFailure &e)
    {
      return fail(3, std::string("Solve failed: ") + e.what(), errors);
    }
  catch (const WriteFailure &e)
    {
      return fail(3, std::string("Write failed: ") + e.what(), errors);
    }
  catch (const dealii::ExceptionBase &e)
    {
      std::ostringstream info;
      e.print_info(info);
      return fail(1, "Error: " + info.str(), errors);
    }
  catch (const std::exception &e)
    {
      return fail(1, std::string("Error: ") + e.what(), errors);
    }
  return 0;
}
