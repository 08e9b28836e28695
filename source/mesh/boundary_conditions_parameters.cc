
#include <suture/input/parameter_checks.h>
#include <suture/mesh/boundary_conditions_parameters.h>
#include <suture/mesh/boundary_ids.h>

namespace Suture
{
  using namespace dealii;

  namespace Parameters
  {
    namespace
    {
      SideSupport
      parse_support(const std::string &s)
      {
        return s == "roller"  ? SideSupport::roller :
               s == "clamped" ? SideSupport::clamped :
                                SideSupport::free;
      }
    } // namespace

    void
    BoundaryConditions::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Boundary conditions");
      {
        prm.declare_entry("Bottom",
                          "clamped",
                          Patterns::Selection("clamped|roller|free"),
                          "Bottom y = 0 (boundary id " +
                            std::to_string(BoundaryIds::bottom) +
                            "): 'clamped' u = 0; 'roller' u_y = 0; 'free' "
                            "traction free.");
        prm.declare_entry("Sides",
                          "roller",
                          Patterns::Selection("roller|clamped|free"),
                          "Sides x = 0 and x = L (ids " +
                            std::to_string(BoundaryIds::left_side) + ", " +
                            std::to_string(BoundaryIds::right_side) +
                            "): 'roller' u_x = 0 with u_y free (the seed "
                            "paper); 'clamped' u = 0; 'free' traction free.");
      }
      prm.leave_subsection();
    }

    void
    BoundaryConditions::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Boundary conditions");
      {
        bottom = parse_support(prm.get("Bottom"));
        sides  = parse_support(prm.get("Sides"));
      }
      prm.leave_subsection();
    }
  } // namespace Parameters
} // namespace Suture
