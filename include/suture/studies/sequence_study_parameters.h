#ifndef suture_studies_sequence_study_parameters_h
#define suture_studies_sequence_study_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <suture/input/input_error.h>
#include <suture/stitches/stitch_parameters.h>

#include <string>
#include <vector>

/**
 * The Sequence study section: one run per insertion order.
 */
namespace Suture
{
  namespace Parameters
  {
    /**
     * A suture-sequence study: the same scene run once per insertion order,
     * with a report of the stitch forces per order.
     */
    struct SequenceStudy
    {
      /** order specifications as given (empty: no study) */
      std::vector<std::string> orders;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
      /** Check this section's entries, given the few values of other
       * sections they depend on; throws InputError naming the entry, the
       * value and what is allowed. */
      void
      validate(const Stitches &stitches) const;
    };
  } // namespace Parameters
} // namespace Suture

#endif
