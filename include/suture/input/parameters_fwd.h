#ifndef suture_input_parameters_fwd_h
#define suture_input_parameters_fwd_h

/**
 * The parameter file's composer, declared only: a header that passes the
 * whole parameter set on by reference includes this, so that editing a
 * section's header recompiles only the translation units that read it
 * (they include suture/input/parameters.h or the section's own header).
 */
namespace Suture
{
  namespace Parameters
  {
    struct AllParameters;
  } // namespace Parameters
} // namespace Suture

#endif
