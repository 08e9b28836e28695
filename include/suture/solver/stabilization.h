#ifndef suture_solver_stabilization_h
#define suture_solver_stabilization_h

#include <deal.II/base/quadrature.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/affine_constraints.h>

#include <string>

/**
 * Viscous (pseudo-dynamic) stabilisation of the quasi-static load steps
 * ('Solver/Stabilization fraction'), as Abaqus's *STATIC, STABILIZE and
 * Ansys's nonlinear stabilisation do it: each sub-step a .. b of the load
 * (the pseudo time) adds the damping forces c M v, v = (u - u_a) / (b - a)
 * the pseudo velocity and M the mass matrix of unit density, lumped to its
 * diagonal.  Newton's residual gains -c M (u - u_a) / (b - a), its tangent
 * c M / (b - a), and its merit the dissipation potential
 * c |u - u_a|_M^2 / (2 (b - a)), so that a sub-step is a proximal step of
 * the potential energy: where the quasi-static path has a limit point or
 * the tangent is indefinite, a shorter sub-step damps more, and the state
 * creeps through the instability as a viscous flow instead of jumping.
 * The energy a converged sub-step dissipates is c |u - u_a|_M^2 / (b - a).
 *
 * The factor c is chosen from the first increment, solved without damping:
 * c = f E_1 dt_1 / |du_1|_M^2, so that the increment would have dissipated
 * the fraction f of its strain energy E_1 (Abaqus's default f = 2e-4).
 */
namespace Suture
{
  /** The damping of one sub-step. */
  template <class VectorType>
  struct ViscousDamping
  {
    /** the diagonal of the mass matrix of unit density (zero at the
     * pressure DoFs of the mixed formulation) [m^2 in 2D, m^3 in 3D] */
    const VectorType *mass = nullptr;
    /** the state at the start of the sub-step, u_a */
    const VectorType *start = nullptr;
    /** c / (b - a) [N/m^3 in 2D, N/m^4 in 3D]; 0: no damping */
    double coefficient = 0;

    bool
    active() const
    {
      return coefficient > 0 && mass != nullptr && start != nullptr;
    }

    /**
     * Add the damping to the condensed residual @p rhs (= -dW/du) and, if
     * given, to the tangent's diagonal at the DoFs @p constraints leaves
     * free, at the state @p u; returns the dissipation potential
     * coefficient |u - u_a|_M^2 / 2 (over all ranks).
     */
    template <class MatrixType>
    double
    add_to(const VectorType                        &u,
           const dealii::AffineConstraints<double> &constraints,
           VectorType                              &rhs,
           MatrixType                              *tangent) const;

    /** coefficient |u - u_a|_M^2: the energy the sub-step to @p u
     * dissipates [J/m in 2D, J in 3D] */
    double
    dissipation(const VectorType &u) const;
  };

  /** The diagonal of the displacement's mass matrix of unit density,
   * assembled over the locally owned cells (a vector of the owned DoFs). */
  template <int dim, class VectorType>
  void
  diagonal_mass(const dealii::Mapping<dim>    &mapping,
                const dealii::DoFHandler<dim> &dofs,
                const dealii::Quadrature<dim> &quadrature,
                VectorType                    &mass);

  /** |v|_M^2 = v . diag(M) v over all ranks */
  template <class VectorType>
  double
  mass_norm_squared(const VectorType &mass, const VectorType &v);
} // namespace Suture

#endif
