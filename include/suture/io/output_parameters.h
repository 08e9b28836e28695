#ifndef suture_io_output_parameters_h
#define suture_io_output_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <suture/input/input_error.h>

#include <array>
#include <string>
#include <vector>

/**
 * The Output section: where a run writes, how much it prints, probe points.
 */
namespace Suture
{
  namespace Parameters
  {
    /** How much the program prints. */
    enum class Verbosity
    {
      quiet,
      normal,
      verbose
    };

    /** Where and what the program writes. */
    struct Output
    {
      std::string directory;
      std::string run_name;
      Verbosity   verbosity;
      bool        test_mode;
      bool        write_vtu;
      /** write a checkpoint after every k-th increment; 0: never */
      unsigned int checkpoint_every = 0;
      /** resume from the run folder's checkpoint (command line --restart) */
      bool restart = false;
      /** reference points whose displacement every increment reports
       * (x, y, z; z = 0 in 2D) [m] */
      std::vector<std::array<double, 3>> probe_points;

      /** `directory/run_name` */
      std::string
      run_directory() const;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
      /** Check this section's entries, given the few values of other
       * sections they depend on; throws InputError naming the entry, the
       * value and what is allowed. */
      void
      validate(const unsigned int dimension) const;
    };
  } // namespace Parameters
} // namespace Suture

#endif
