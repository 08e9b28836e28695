
#include <suture/assembly/finite_element_parameters.h>
#include <suture/input/parameter_checks.h>

namespace Suture
{
  using namespace dealii;

  namespace Parameters
  {
    unsigned int
    FiniteElement::n_quadrature_points_1d() const
    {
      return quadrature_order > 0 ? quadrature_order : polynomial_degree + 1;
    }

    void
    FiniteElement::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Finite element");
      {
        prm.declare_entry("Polynomial degree",
                          "1",
                          Patterns::Integer(1, 4),
                          "Degree p of the continuous Lagrange elements "
                          "(Q1, Q2, ...) for the displacement.");
        prm.declare_entry("Quadrature order",
                          "0",
                          Patterns::Integer(0, 8),
                          "Gauss points per direction; 0 chooses p + 1, "
                          "and fewer than p + 1 are refused (the stiffness "
                          "would be rank-deficient).");
      }
      prm.leave_subsection();
    }

    void
    FiniteElement::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Finite element");
      {
        polynomial_degree = prm.get_integer("Polynomial degree");
        quadrature_order  = prm.get_integer("Quadrature order");
        // Q_p's stiffness needs p + 1 Gauss points per direction: with
        // fewer, each cell has more DoFs than strains to tie them
        // (hourglass modes), the tangent is rank-deficient
        if (quadrature_order > 0 && quadrature_order <= polynomial_degree)
          reject("Finite element",
                 "Quadrature order",
                 to_string(quadrature_order),
                 "must be 0 (p + 1) or at least p + 1 = " +
                   to_string(polynomial_degree + 1) +
                   " for 'Polynomial degree' = " +
                   to_string(polynomial_degree) +
                   ": fewer Gauss points leave the element's stiffness "
                   "rank-deficient (zero-energy hourglass modes), which "
                   "spoils the result or makes the tangent singular");
      }
      prm.leave_subsection();
    }
  } // namespace Parameters
} // namespace Suture
