#ifndef suture_material_goh_material_h
#define suture_material_goh_material_h

#include <deal.II/base/tensor.h>

#include <suture/material/material.h>

#include <array>
#include <vector>

/**
 * The Gasser-Ogden-Holzapfel law of fibre-reinforced soft tissue (Gasser,
 * Ogden and Holzapfel 2006, J. R. Soc. Interface 3:15-35): a neo-Hookean
 * ground matrix and one or two families of dispersed collagen fibres, in
 * the decoupled form the skin fits use (Ni Annaidh et al. 2012, Ann. Biomed.
 * Eng. 40:1666-1678, in Abaqus):
 *
 *   W = mu/2 (I1b - 3) + k1/(2 k2) sum_i [exp(k2 <E_i>^2) - 1] + U(J),
 *   E_i = kappa_f (I1b - 3) + (1 - 3 kappa_f) (I4b_i - 1),
 *
 * with I1b = J^-2/3 I1 and I4b_i = J^-2/3 a_i . C a_i the isochoric
 * invariants (3D C: plane strain adds C33 = 1), a_i the reference fibre
 * directions, kappa_f in [0, 1/3] the dispersion (0: aligned fibres, 1/3:
 * isotropic), <x> = max(x, 0): a family bears load only while its
 * strain-like E_i is positive, so fibres carry no stress in compression.
 * U(J) = kappa/4 (J^2 - 1 - 2 ln J) (as the decoupled neo-Hookean law's),
 * or none for the mixed formulation, whose projected pressure carries
 * kappa/2 (J - 1)^2 (mixed.h).
 *
 * S = 2 dW/dC and D = 4 d2W/dC2 come from Sacado forward AD over the
 * independent components of C, so that stress and tangent are exact
 * derivatives of the one energy (tested against central differences and
 * the closed-form uniaxial tension in tests/unit/materials_goh.cc).
 */
namespace Suture
{
  template <int dim>
  class GasserOgdenHolzapfel : public Material<dim>
  {
  public:
    /**
     * Ground shear modulus @p mu and bulk modulus @p kappa [Pa], fibre
     * stiffness @p k1 [Pa] and exponent @p k2 [-], dispersion
     * @p dispersion in [0, 1/3], the fibre directions @p fibres (unit
     * vectors in 3D space; in 2D their x and y components lie in the
     * plane), and whether the volumetric part U(J) is included
     * (@p volumetric false: the isochoric part for the mixed formulation).
     */
    GasserOgdenHolzapfel(const double                             mu,
                         const double                             kappa,
                         const double                             k1,
                         const double                             k2,
                         const double                             dispersion,
                         const std::vector<dealii::Tensor<1, 3>> &fibres,
                         const bool volumetric = true);

    MaterialState<dim>
    evaluate(const dealii::Tensor<2, dim> &F) const override;

    std::string
    name() const override;

    /** The fibre strain-like E_i of each family at @p F (positive: the
     * family bears load). */
    std::vector<double>
    fibre_strains(const dealii::Tensor<2, dim> &F) const;

  private:
    /** W at the 3D C @p C (double or AD); the families' E_i appended to
     * @p strains if given. */
    template <typename T>
    T
    energy(const std::array<std::array<T, 3>, 3> &C,
           std::vector<double>                   *strains = nullptr) const;

    const double                            mu, kappa, k1, k2, dispersion;
    const std::vector<dealii::Tensor<1, 3>> fibres;
    const bool                              volumetric;
  };

  /**
   * The unit fibre directions of the angles @p degrees, each measured in
   * the plane normal to @p normal from its first axis e1 toward e2 = n x
   * e1, with e1 the x axis projected onto the plane (the z axis if
   * @p normal is along x).  For normal z: (cos t, sin t, 0).
   */
  std::vector<dealii::Tensor<1, 3>>
  fibre_directions(const std::vector<double>  &degrees,
                   const dealii::Tensor<1, 3> &normal);
} // namespace Suture

#endif
