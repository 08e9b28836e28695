#ifndef suture_assembly_contact_parameters_h
#define suture_assembly_contact_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <suture/input/input_error.h>
#include <suture/mesh/geometry_parameters.h>
#include <suture/solver/solver_parameters.h>


/**
 * The Contact section: penalty contact between the wound faces.
 */
namespace Suture
{
  namespace Parameters
  {
    /** Whether the wound faces touch (issue #5). */
    enum class ContactMode
    {
      /** the seed paper's model: tissue may pass through tissue */
      off,
      /** penalty contact from the first increment */
      on,
      /** off until the faces come close, cross or an increment fails
       * without it, then on */
      automatic
    };

    /** Frictionless penalty contact between two boundary surfaces. */
    struct Contact
    {
      ContactMode mode = ContactMode::off;
      /** boundary ids: the slave's quadrature points meet the master */
      dealii::types::boundary_id slave = 6, master = 7;
      /** eps = factor E' / h */
      double penalty_factor = 100;
      /** a face that folds meets itself too */
      bool self_contact = false;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
      /** Check this section's entries, given the few values of other
       * sections they depend on; throws InputError naming the entry, the
       * value and what is allowed. */
      void
      validate(const SolutionMode solution_mode, const Domain modelled) const;
    };
  } // namespace Parameters
} // namespace Suture

#endif
