#ifndef suture_assembly_finite_element_parameters_h
#define suture_assembly_finite_element_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <suture/input/input_error.h>


/**
 * The Finite element section: the degree and the quadrature.
 */
namespace Suture
{
  namespace Parameters
  {
    /** Finite element space: continuous Lagrange elements of a degree. */
    struct FiniteElement
    {
      unsigned int polynomial_degree;
      unsigned int quadrature_order;

      /** Gauss points per direction: the given order or degree + 1. */
      unsigned int
      n_quadrature_points_1d() const;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };
  } // namespace Parameters
} // namespace Suture

#endif
