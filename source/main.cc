#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <suture/model_reductions.h>
#include <suture/newton.h>
#include <suture/parameters.h>
#include <suture/refinement_study.h>
#include <suture/sequence_study.h>
#include <suture/solid.h>
#include <suture/verification.h>

#include <iostream>
#include <streambuf>
#include <string>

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
           "increment failed (the converged ones are written), 1 other "
           "errors.\n";
  }
} // namespace

int
main(int argc, char *argv[])
{
  using namespace Suture;
  // threads: the cores of the node shared among its MPI ranks (the
  // assembly runs on them; DEAL_II_NUM_THREADS=k caps them)
  dealii::Utilities::MPI::MPI_InitFinalize mpi(
    argc, argv, dealii::numbers::invalid_unsigned_int);
  // input errors and failed solves are the same on every rank: rank 0 says
  // them
  const bool first_rank =
    dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  // rank 0 speaks for all: the other ranks run the same scenes and studies,
  // and what they print is discarded (by a buffer that takes everything, so
  // that the stream stays good for the libraries that write to it too)
  struct Discard : std::streambuf
  {
    int
    overflow(int c) override
    {
      return traits_type::not_eof(c);
    }
  };
  static Discard discard;
  if (!first_rank)
    std::cout.rdbuf(&discard);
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

      dealii::ParameterHandler  prm;
      Parameters::AllParameters parameters = Parameters::read(arg, prm);
      parameters.output.restart            = restart;
      if (restart && (parameters.verification.domain !=
                        Parameters::ManufacturedDomain::none ||
                      !parameters.model_reductions.reductions.empty() ||
                      !parameters.refinement_study.discretisations.empty() ||
                      !parameters.sequence_study.orders.empty()))
        throw InputError("--restart resumes a single run; '" + arg +
                         "' describes a study (a manufactured-solution, "
                         "model-reduction, refinement or sequence study)");
      // checks the back end against the rank count
      use_trilinos(parameters);
      if (where_only)
        {
          if (first_rank)
            std::cout << parameters.output.run_directory() << std::endl;
        }
      else if (check_only)
        {
          with_solid(parameters, prm, [](auto &solid) { solid.check(); });
          if (first_rank)
            std::cout << arg << ": parameters and mesh OK" << std::endl;
        }
      else if (parameters.verification.domain !=
               Parameters::ManufacturedDomain::none)
        run_manufactured_study(parameters, prm);
      else if (!parameters.model_reductions.reductions.empty())
        run_model_reductions(parameters, prm);
      else if (!parameters.refinement_study.discretisations.empty())
        run_refinement_study(parameters, prm);
      else if (!parameters.sequence_study.orders.empty())
        run_sequence_study(parameters, prm);
      else
        with_solid(parameters, prm, [](auto &solid) { solid.run(); });
    }
  catch (const InputError &e)
    {
      if (first_rank)
        std::cerr << "Input error: " << e.what() << std::endl;
      return 2;
    }
  catch (const SolveFailure &e)
    {
      if (first_rank)
        std::cerr << "Solve failed: " << e.what() << std::endl;
      return 3;
    }
  catch (const dealii::ExceptionBase &e)
    {
      std::cerr << "Error: ";
      e.print_info(std::cerr);
      std::cerr << std::endl;
      return 1;
    }
  catch (const std::exception &e)
    {
      std::cerr << "Error: " << e.what() << std::endl;
      return 1;
    }
  return 0;
}
