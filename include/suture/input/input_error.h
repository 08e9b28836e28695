#ifndef suture_input_input_error_h
#define suture_input_input_error_h

#include <stdexcept>
#include <string>

namespace Suture
{
  /**
   * A user error in the input (parameter file, command line, output folder).
   * The message names the entry, the value and what is allowed; the program
   * prints it to stderr and exits non-zero without writing results.
   */
  class InputError : public std::runtime_error
  {
  public:
    explicit InputError(const std::string &message);
  };
} // namespace Suture

#endif
