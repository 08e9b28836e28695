#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <suture/assembly/contact_parameters.h>
#include <suture/input/parameter_checks.h>
#include <suture/mesh/boundary_ids.h>

#include <set>

namespace Suture
{
  using namespace dealii;

  namespace Parameters
  {
    void
    Contact::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Contact");
      {
        prm.declare_entry(
          "Mode",
          "off",
          Patterns::Selection("off|on|auto"),
          "Frictionless contact between the wound faces. 'off': the seed "
          "paper's model, in which the flanks may pass through each other "
          "near the apex (the run reports by how much); 'on': penalty "
          "contact throughout; 'auto': the run starts without contact and "
          "switches it on, saying so, before tissue passes through tissue: "
          "after an increment that brings the wound faces within a quarter "
          "of a face of each other (or of themselves, across a fold), and "
          "for the increment again when one ends with the flanks crossing "
          "or fails without contact.");
        prm.declare_entry(
          "Self contact",
          "false",
          Patterns::Bool(),
          "Whether a wound face that folds meets itself too (the corners of "
          "the pockets a U-shaped floor's stitches pull shut): a point then "
          "meets the faces of its own surface that face it, normals within "
          "45 degrees of opposite, except the faces next to its own. "
          "Off by default: a wedge of tissue sharper than 45 degrees (the "
          "beak a tie pulls at a bite end) is taken for a fold and pushed "
          "open. 'false': each face only meets the other one.");
        prm.declare_entry(
          "Surfaces",
          "left_flank, right_flank",
          Patterns::List(Patterns::Selection("bottom|left_side|right_side|"
                                             "top_left|top_right|left_flank|"
                                             "right_flank"),
                         2,
                         2),
          "The two surfaces in contact, slave then master: the slave's "
          "quadrature points are kept out of the master's faces.");
        prm.declare_entry(
          "Penalty factor",
          "100",
          Patterns::Double(0.0, 1e8),
          "alpha in the penalty eps = alpha E' / h per slave face (E' = E / "
          "(1 - nu^2), h the face length, in 3D the square root of the face "
          "area). A contact pressure p leaves a "
          "penetration p h / (alpha E'), i.e. p / (alpha E') of a face: at "
          "alpha = 100 and p = E' / 10, 1/1000 of a face. Larger alpha: "
          "less penetration, a stiffer Newton system.");
      }
      prm.leave_subsection();
    }

    void
    Contact::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Contact");
      {
        const std::string m = prm.get("Mode");
        mode                = m == "off" ? ContactMode::off :
                              m == "on"  ? ContactMode::on :
                                           ContactMode::automatic;
        const auto names =
          Utilities::split_string_list(prm.get("Surfaces"), ',');
        const auto id = [](const std::string &name) -> types::boundary_id {
          for (types::boundary_id i = 1; i < 8; ++i)
            if (BoundaryIds::name(i) ==
                Utilities::replace_in_string(name, "_", " "))
              return i;
          AssertThrow(false, ExcInternalError());
          return 0;
        };
        slave          = id(names[0]);
        master         = id(names[1]);
        penalty_factor = prm.get_double("Penalty factor");
        self_contact   = prm.get_bool("Self contact");
      }
      prm.leave_subsection();
    }

    void
    Contact::validate(const SolutionMode solution_mode,
                      const Domain       modelled) const
    {
      if (mode != ContactMode::off)
        {
          const std::string shown = mode == ContactMode::on ? "on" : "auto";
          if (solution_mode != SolutionMode::newton)
            reject("Contact",
                   "Mode",
                   shown,
                   "needs 'Solver/Solution mode = newton' (the contact "
                   "forces are not linear in the increment)");
          // a surface as the entry names it
          const auto entry_name = [](const types::boundary_id id) {
            return Utilities::replace_in_string(BoundaryIds::name(id),
                                                " ",
                                                "_");
          };
          const bool flanks =
            std::set<types::boundary_id>{slave, master} ==
            std::set<types::boundary_id>{BoundaryIds::left_flank,
                                         BoundaryIds::right_flank};
          if (modelled == Domain::left_half && !flanks)
            reject("Contact",
                   "Surfaces",
                   entry_name(slave) + ", " + entry_name(master),
                   "must be left_flank, right_flank with 'Geometry/Domain = "
                   "left_half' (the half model's flank meets its mirror "
                   "image)");
          if (!(penalty_factor > 0))
            reject("Contact",
                   "Penalty factor",
                   to_string(penalty_factor),
                   "must be > 0 with 'Contact/Mode = " + shown +
                     "' (0 leaves the flanks free to pass through each "
                     "other; use 'Mode = off' for that)");
          if (slave == master)
            reject("Contact",
                   "Surfaces",
                   BoundaryIds::name(slave),
                   "needs two different surfaces");
        }
    }
  } // namespace Parameters
} // namespace Suture
