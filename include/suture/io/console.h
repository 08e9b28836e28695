#ifndef suture_io_console_h
#define suture_io_console_h

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/mpi.h>

#include <suture/io/output_parameters.h>

#include <iostream>

namespace Suture
{
  /**
   * What a run says on its console, from rank 0: @p pcout its progress
   * (silent with 'Output/Verbosity = quiet'), @p vout the details of
   * 'verbose', @p wout the warnings, whatever the verbosity.
   */
  struct Console
  {
    Console(const Parameters::Output &output, const MPI_Comm comm)
      : pcout(std::cout,
              dealii::Utilities::MPI::this_mpi_process(comm) == 0 &&
                output.verbosity != Parameters::Verbosity::quiet)
      , vout(std::cout,
             dealii::Utilities::MPI::this_mpi_process(comm) == 0 &&
               output.verbosity == Parameters::Verbosity::verbose)
      , wout(std::cout, dealii::Utilities::MPI::this_mpi_process(comm) == 0)
    {}

    dealii::ConditionalOStream pcout, vout, wout;
  };
} // namespace Suture

#endif
