#ifndef suture_studies_verification_parameters_h
#define suture_studies_verification_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <suture/input/input_error.h>


/**
 * The Verification section: the manufactured-solution study.
 */
namespace Suture
{
  namespace Parameters
  {
    /** Which manufactured-solution study to run instead of the scene. */
    enum class ManufacturedDomain
    {
      none,
      /** the square [0, H] x [0, H] */
      square,
      /** the V-wound section of the Geometry and Mesh sections */
      v_wound
    };

    /**
     * Verification by a manufactured solution: a convergence study of the
     * solver under uniform refinement against a known large deformation.
     */
    struct Verification
    {
      ManufacturedDomain domain;
      unsigned int       levels;
      unsigned int       load_steps;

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
