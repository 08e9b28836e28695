#ifndef suture_mesh_boundary_conditions_parameters_h
#define suture_mesh_boundary_conditions_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <suture/input/input_error.h>


/**
 * The Boundary conditions section: how the V's outer boundaries are held.
 */
namespace Suture
{
  namespace Parameters
  {
    /** What the outer boundaries are held by. */
    enum class SideSupport
    {
      /** u_x = 0, u_y free (the seed paper) */
      roller,
      /** u = 0 */
      clamped,
      /** traction free */
      free
    };

    /** Dirichlet data on the outer boundaries. */
    struct BoundaryConditions
    {
      SideSupport bottom;
      SideSupport sides;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };
  } // namespace Parameters
} // namespace Suture

#endif
