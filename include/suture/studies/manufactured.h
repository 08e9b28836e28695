#ifndef suture_studies_manufactured_h
#define suture_studies_manufactured_h

#include <deal.II/base/function.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/tensor_function.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/vector.h>

#include <suture/material/material.h>

/**
 * Manufactured solutions for verification: a smooth, large displacement
 * field u(X) (max |Grad u| > 0.3 on the unit square), its derivatives in
 * closed form, and the body force b0 = -Div P(u) that makes it an
 * equilibrium state for a given law.
 *
 * Div P by hand: P_iJ depends on X through F = I + Grad u, so
 *   (Div P)_i = dP_iJ/dX_J = A_iJkL d^2 u_k / dX_L dX_J,
 * with the first elasticity tensor of P = F S,
 *   A_iJkL = dP_iJ / dF_kL = delta_ik S_JL + F_iM D_MJNL F_kN,
 * D = dS/dE of the law.  In 2D plane strain the in-plane P depends on the
 * in-plane F only (F33 = 1), so the same formula holds with 2D tensors.
 */
namespace Suture
{
  /**
   * u(X) = s (0.1 sin(pi y) + 0.05 x^2, 0.1 sin(pi x) + 0.05 x y), scaled by
   * the load factor s (1: the full field): shear up to 0.36 with rotations,
   * normal strains up to 0.1 and det F >= 0.88 on the unit square.  2D.
   */
  class ManufacturedDisplacement
  {
  public:
    /**
     * The field of the unit square stretched to length scale @p length:
     * u(X) = length ubar(X / length), so Grad u keeps its size.
     */
    explicit ManufacturedDisplacement(const double length = 1);

    dealii::Tensor<1, 2>
    value(const dealii::Point<2> &X, const double s = 1) const;
    /** Grad u: [k][L] = du_k / dX_L */
    dealii::Tensor<2, 2>
    gradient(const dealii::Point<2> &X, const double s = 1) const;
    /** [k][L][J] = d^2 u_k / dX_L dX_J */
    dealii::Tensor<3, 2>
    hessian(const dealii::Point<2> &X, const double s = 1) const;

    /** b0 = -Div P(u) per reference volume for @p material [N/m^3] */
    dealii::Tensor<1, 2>
    body_force(const Material<2>      &material,
               const dealii::Point<2> &X,
               const double            s = 1) const;

  private:
    double length;
  };

  /**
   * The manufactured displacement at load factor @p s as a deal.II
   * function with gradients (Dirichlet data, integrate_difference).
   */
  class ManufacturedFunction : public dealii::Function<2>
  {
  public:
    explicit ManufacturedFunction(const double s = 1, const double length = 1);

    double
    value(const dealii::Point<2> &p, const unsigned int c) const override;
    dealii::Tensor<1, 2>
    gradient(const dealii::Point<2> &p, const unsigned int c) const override;

  private:
    const ManufacturedDisplacement u;
    const double                   s;
  };

  /** The body force b0 at load factor s, for EquilibriumSystem. */
  class ManufacturedBodyForce : public dealii::TensorFunction<1, 2>
  {
  public:
    ManufacturedBodyForce(const Material<2> &material,
                          const double       s,
                          const double       length = 1);

    dealii::Tensor<1, 2>
    value(const dealii::Point<2> &p) const override;

  private:
    const Material<2>             &material;
    const ManufacturedDisplacement u;
    const double                   s;
  };

  /** Errors and cost of one manufactured-solution solve. */
  struct ManufacturedResult
  {
    unsigned int n_cells, n_dofs, newton_iterations;
    double       l2_error, h1_error;
    /** |u|_L2 and |Grad u|_L2 of the exact field, for relative errors */
    double l2_norm, h1_norm;
  };

  /**
   * The solve of solve_manufactured() on the space of @p dof_handler (a
   * FESystem of 2 FE_Q): the displacement into @p u; returns the Newton
   * iterations.  Throws SolveFailure if a step fails.
   */
  unsigned int
  solve_manufactured_field(const dealii::DoFHandler<2> &dof_handler,
                           const unsigned int           quadrature_points,
                           const Material<2>           &material,
                           const unsigned int           n_steps,
                           const double                 length,
                           dealii::Vector<double>      &u);

  /**
   * Solve for the manufactured field at length scale @p length on
   * @p triangulation (every boundary face gets the exact displacement) with
   * Q(@p degree) elements, @p n_steps load steps of Newton, and measure the
   * L2 and H1-seminorm errors.  Throws SolveFailure if a step fails.
   */
  ManufacturedResult
  solve_manufactured(const dealii::Triangulation<2> &triangulation,
                     const unsigned int              degree,
                     const unsigned int              quadrature_points,
                     const Material<2>              &material,
                     const unsigned int              n_steps,
                     const double                    length);
} // namespace Suture

#endif
