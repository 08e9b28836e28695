
#include <deal.II/base/utilities.h>

#include <suture/input/parameter_checks.h>
#include <suture/studies/sequence_study_parameters.h>

#include <algorithm>

namespace Suture
{
  using namespace dealii;

  namespace Parameters
  {
    void
    SequenceStudy::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Sequence study");
      {
        prm.declare_entry("Orders",
                          "",
                          Patterns::Anything(),
                          "Insertion orders to compare, separated by ';': "
                          "bottom_up, top_down, centre_out (of the 'Stitches "
                          "inserted' lowest sites) or comma-separated site "
                          "lists, e.g. 'bottom_up; top_down; 4, 1, 7, 2, 6, "
                          "3, 5'. Every order must tie the same stitches. "
                          "Empty: a single run. Each order runs into "
                          "<Directory>/<Run name>/<order>/, and "
                          "<Directory>/<Run name>/sequence_study.txt "
                          "compares the stitch forces.");
      }
      prm.leave_subsection();
    }

    void
    SequenceStudy::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Sequence study");
      {
        orders = Utilities::split_string_list(prm.get("Orders"), ';');
        orders.erase(std::remove(orders.begin(), orders.end(), ""),
                     orders.end());
      }
      prm.leave_subsection();
    }

    void
    SequenceStudy::validate(const Stitches &stitches) const
    {
      std::vector<unsigned int> study_set;
      for (const std::string &o : orders)
        {
          auto seq = stitches.sequence_of(o, "Sequence study/Orders");
          std::sort(seq.begin(), seq.end());
          if (std::adjacent_find(seq.begin(), seq.end()) != seq.end())
            reject("Sequence study",
                   "Orders",
                   "'" + o + "'",
                   "ties a site twice; each site may be tied once only");
          if (study_set.empty())
            study_set = seq;
          else if (seq != study_set)
            reject("Sequence study",
                   "Orders",
                   "'" + o + "'",
                   "ties other stitches than '" + orders[0] +
                     "'; every order must tie the same stitches");
        }
    }
  } // namespace Parameters
} // namespace Suture
