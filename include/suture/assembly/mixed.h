#ifndef suture_assembly_mixed_h
#define suture_assembly_mixed_h

#include <deal.II/base/point.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/base/types.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <array>
#include <vector>

/**
 * The mixed formulation for nearly incompressible tissue
 * ('Material/Formulation = mixed').
 *
 * Plain Q1 displacements lock as nu -> 0.5: the volume constraint J = 1 at
 * every quadrature point leaves too few deformation modes.  Here the
 * volumetric energy acts on the L2 projection Pi_h J of J onto the
 * discontinuous polynomials P_(k-1) of each cell (Q1-P0, the mean
 * dilatation element; Q2-P1, inf-sup stable):
 *   Pi(u) = int W_iso(C) dV + int kappa/2 (Pi_h J - 1)^2 dV,
 * with W_iso the isochoric neo-Hookean energy.  This is step-44's
 * three-field (u, p~, J~) element with discontinuous p~ and J~ after its
 * static condensation, written out for the volumetric energy
 * U(J~) = kappa/2 (J~ - 1)^2: J~ = Pi_h J, p~ = U'(J~) = kappa (Pi_h J - 1).
 * What remains is a displacement-only problem with a symmetric tangent:
 *   f_i  = int (S_iso + p~ J C^-1) : dE_i dV,
 *   K_ij = int dE_i : (D_iso + D_p) : dE_j + Grad phi_i S Grad phi_j dV
 *        + kappa B_i^T M^-1 B_j,
 * D_p = p~ J (C^-1 (x) C^-1 - 2 I_{C^-1}), B_ki = int psi_k J C^-1 : dE_i dV,
 * M_kl = int psi_k psi_l dV for the pressure modes psi_k of the cell.
 */
namespace Suture
{
  /**
   * J - 1 = det(I + Grad u) - 1 without the cancellation of forming J first:
   * tr G + det G in 2D, tr G + (tr^2 G - tr G^2) / 2 + det G in 3D; exactly
   * 0 at rest.
   */
  template <int dim>
  double
  volume_change(const dealii::Tensor<2, dim> &grad_u);

  template <int dim>
  class DilatationProjection
  {
  public:
    /** P_(degree - 1) pressures for Q_degree displacements */
    DilatationProjection(const unsigned int displacement_degree,
                         const double       bulk_modulus);

    /** The same with a bulk modulus per material id: the Material
     * section's law (0) and the tissue regions (1, 2, ...). */
    DilatationProjection(const unsigned int         displacement_degree,
                         const std::vector<double> &bulk_moduli);

    /** number of pressure modes per cell: 1 (P0), 3 (P1 in 2D), ... */
    unsigned int
    n_modes() const;

    /** kappa [Pa] of the cells of material id @p id (of every cell if
     * there is one) */
    double
    bulk_modulus(const dealii::types::material_id id = 0) const;

    /**
     * The pressure modes at a point of the unit cell: the monomials of
     * (xi - 1/2) of total degree <= degree - 1, the constant first.
     */
    void
    modes(const dealii::Point<dim> &unit, dealii::Vector<double> &psi) const;

    /** The modes at every point of @p quadrature (points x modes). */
    dealii::FullMatrix<double>
    modes(const dealii::Quadrature<dim> &quadrature) const;

    /**
     * On one cell, from J - 1, JxW and the modes (@p psi: points x modes)
     * at its quadrature points: the inverse mass matrix of the modes and the
     * coefficients of the pressure p~ = kappa Pi_h (J - 1), kappa that of
     * the cell's material id @p id.
     */
    void
    project(const std::vector<double>        &J_minus_1,
            const std::vector<double>        &JxW,
            const dealii::FullMatrix<double> &psi,
            dealii::FullMatrix<double>       &mass_inverse,
            dealii::Vector<double>           &pressure,
            const dealii::types::material_id  id = 0) const;

  private:
    std::vector<std::array<unsigned int, dim>> exponents;
    std::vector<double>                        kappas;
  };

  /** The condensed pressure p~ of one displacement, cell by cell. */
  template <int dim>
  class PressureField
  {
  public:
    /** From @p u (distributed: with ghosts), on this rank's cells. */
    template <class VectorType>
    PressureField(const DilatationProjection<dim> &projection,
                  const dealii::Mapping<dim>      &mapping,
                  const dealii::DoFHandler<dim>   &dof_handler,
                  const dealii::Quadrature<dim>   &quadrature,
                  const VectorType                &u);

    /** p~ [Pa] (the Cauchy mean stress of the volumetric part) */
    double
    value(const unsigned int        active_cell_index,
          const dealii::Point<dim> &unit) const;

  private:
    const DilatationProjection<dim>    &projection;
    std::vector<dealii::Vector<double>> coefficients;
  };
} // namespace Suture

#endif
