
#include <suture/input/parameter_checks.h>
#include <suture/studies/verification_parameters.h>

namespace Suture
{
  using namespace dealii;

  namespace Parameters
  {
    void
    Verification::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Verification");
      {
        prm.declare_entry(
          "Manufactured solution",
          "none",
          Patterns::Selection("none|square|v_wound"),
          "Instead of the suture scene, run a convergence study against the "
          "manufactured large deformation u = H ubar(X / H), ubar = (0.1 "
          "sin(pi y) + 0.05 x^2, 0.1 sin(pi x) + 0.05 x y), with its body "
          "force -Div P and u on the whole boundary: 'square' on [0, H]^2, "
          "'v_wound' on the section of the Geometry and Mesh sections (2D). "
          "Writes convergence.txt (L2 and H1 errors and rates).");
        prm.declare_entry("Refinement levels",
                          "4",
                          Patterns::Integer(2, 10),
                          "Uniform refinement levels of the study: the mesh "
                          "of the Mesh section (v_wound) or 4 x 4 cells "
                          "(square), refined 0 .. levels - 1 more times.");
        prm.declare_entry("Load steps",
                          "4",
                          Patterns::Integer(1, 1000),
                          "Newton load steps in which u and -Div P are "
                          "applied.");
      }
      prm.leave_subsection();
    }

    void
    Verification::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Verification");
      {
        const std::string d = prm.get("Manufactured solution");
        domain              = d == "none"   ? ManufacturedDomain::none :
                              d == "square" ? ManufacturedDomain::square :
                                              ManufacturedDomain::v_wound;
        levels              = prm.get_integer("Refinement levels");
        load_steps          = prm.get_integer("Load steps");
      }
      prm.leave_subsection();
    }

    void
    Verification::validate(const unsigned int dimension) const
    {
      if (domain != ManufacturedDomain::none && dimension != 2)
        reject("Verification",
               "Manufactured solution",
               domain == ManufacturedDomain::square ? "square" : "v_wound",
               "is available in 2D only ('Geometry/Dimension = 2')");
    }
  } // namespace Parameters
} // namespace Suture
