#ifndef suture_material_material_h
#define suture_material_material_h

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <suture/input/parameters_fwd.h>
#include <suture/material/material_parameters.h>

#include <memory>
#include <string>
#include <vector>

/**
 * Constitutive laws at a quadrature point, in the total-Lagrangian form the
 * seed paper uses: given the deformation gradient F = I + Grad u, the second
 * Piola-Kirchhoff stress S and the material tangent dS/dE (so that the
 * incremental law reads dS = D dE, paper eq. 8).  In 2D the tensors are the
 * in-plane parts under the plane model of the parameter file.
 */
namespace Suture
{
  /** Stress and tangent of a hyperelastic law at one point. */
  template <int dim>
  struct MaterialState
  {
    /** second Piola-Kirchhoff stress S [Pa] */
    dealii::SymmetricTensor<2, dim> S;
    /** material tangent D = dS/dE [Pa] */
    dealii::SymmetricTensor<4, dim> D;
    /** strain energy density W per reference volume [J/m^3] */
    double energy;
    /**
     * Out-of-plane second Piola-Kirchhoff stress S33 [Pa] in 2D plane
     * strain (the constraint C33 = 1 carries it); 0 in plane stress and 3D.
     */
    double S33 = 0;
  };

  /** One small interface for every law. */
  template <int dim>
  class Material
  {
  public:
    virtual ~Material() = default;

    /** S, D and W at deformation gradient F (det F > 0 required). */
    virtual MaterialState<dim>
    evaluate(const dealii::Tensor<2, dim> &F) const = 0;

    /** Name as in the parameter file. */
    virtual std::string
    name() const = 0;
  };

  /** A law given by the two Lame constants of E and nu. */
  template <int dim>
  class IsotropicMaterial : public Material<dim>
  {
  public:
    /**
     * lambda, mu [Pa]; @p plane_strain says whether a 2D law carries the
     * out-of-plane stress of C33 = 1 (plane strain) or none (plane stress).
     */
    IsotropicMaterial(const double lambda,
                      const double mu,
                      const bool   plane_strain = true);

  protected:
    const double lambda;
    const double mu;
    const bool   plane_strain;
  };

  /**
   * St. Venant-Kirchhoff: S = lambda tr(E) I + 2 mu E, E = (F^T F - I) / 2
   * (paper eq. 1), i.e. the incremental Hooke law dS = D dE with constant
   * isotropic D (eq. 8).  Plane stress uses lambda* = 2 lambda mu /
   * (lambda + 2 mu).
   */
  template <int dim>
  class StVenantKirchhoff : public IsotropicMaterial<dim>
  {
  public:
    using IsotropicMaterial<dim>::IsotropicMaterial;

    MaterialState<dim>
    evaluate(const dealii::Tensor<2, dim> &F) const override;

    std::string
    name() const override;
  };

  /**
   * Compressible neo-Hookean: W = mu/2 (I1 - 3 - 2 ln J) + lambda/2 (ln J)^2,
   * S = mu (I - C^-1) + lambda ln J C^-1.  In 2D plane strain (C33 = 1).
   */
  template <int dim>
  class NeoHookean : public IsotropicMaterial<dim>
  {
  public:
    using IsotropicMaterial<dim>::IsotropicMaterial;

    MaterialState<dim>
    evaluate(const dealii::Tensor<2, dim> &F) const override;

    std::string
    name() const override;
  };

  /**
   * Stiffening (Demiray-type) law, the exponential form of the neo-Hookean
   * one: W = mu/(2 b) [exp(b psi) - 1] + lambda/2 (ln J)^2 with
   * psi = I1 - 3 - 2 ln J >= 0 and the stiffening exponent b > 0,
   *   S = mu e^(b psi) (I - C^-1) + lambda ln J C^-1,
   *   D = lambda C^-1 (x) C^-1 + 2 (mu e^(b psi) - lambda ln J) I_{C^-1}
   *       + 2 mu b e^(b psi) (I - C^-1) (x) (I - C^-1).
   * At F = I it is linear elasticity with lambda and mu; as b -> 0 it is
   * the neo-Hookean law.  Collagen recruitment makes skin stiffen like
   * this under stretch.  In 2D plane strain (C33 = 1).
   */
  template <int dim>
  class Demiray : public IsotropicMaterial<dim>
  {
  public:
    Demiray(const double lambda, const double mu, const double exponent);

    MaterialState<dim>
    evaluate(const dealii::Tensor<2, dim> &F) const override;

    std::string
    name() const override;

  private:
    const double b;
  };

  /**
   * The isochoric part of the decoupled neo-Hookean law of the mixed
   * formulation (see mixed.h), W = mu/2 (J^-2/3 I1 - 3), with I1 of the 3D
   * C (plane strain adds C33 = 1):
   *   S = mu J^-2/3 (I - I1/3 C^-1),
   *   D = 2 mu/3 J^-2/3 [I1 I_{C^-1} - I (x) C^-1 - C^-1 (x) I
   *                      + I1/3 C^-1 (x) C^-1].
   * The volumetric part kappa/2 (J - 1)^2 is added by the formulation, with
   * its pressure projected on each cell (add_pressure()).  Linearised at
   * F = I it is linear elasticity with mu and kappa = lambda + 2 mu / 3.
   */
  template <int dim>
  class IsochoricNeoHookean : public Material<dim>
  {
  public:
    explicit IsochoricNeoHookean(const double mu);

    MaterialState<dim>
    evaluate(const dealii::Tensor<2, dim> &F) const override;

    std::string
    name() const override;

  private:
    const double mu;
  };

  /**
   * The decoupled compressible neo-Hookean law of Simo and Miehe, in one
   * field: W = mu/2 (J^-2/3 I1 - 3) + kappa/4 (J^2 - 1 - 2 ln J), with
   * I1 of the 3D C (plane strain adds C33 = 1) and kappa = lambda +
   * 2 mu / 3.  It is the isochoric part above plus the pressure
   * p = dU/dJ = kappa/2 (J - 1/J), whose own derivative adds
   * J^2 dp/dJ C^-1 (x) C^-1 = kappa/2 (J^2 + 1) C^-1 (x) C^-1 to D.  This
   * is the law of the deal.II code gallery's Cook membrane (Pelteret and
   * McBride 2016), the benchmark parameters/cook_membrane.prm reproduces.
   * Linearised at F = I it is linear elasticity with lambda and mu.
   */
  template <int dim>
  class DecoupledNeoHookean : public Material<dim>
  {
  public:
    DecoupledNeoHookean(const double lambda, const double mu);

    MaterialState<dim>
    evaluate(const dealii::Tensor<2, dim> &F) const override;

    std::string
    name() const override;

  private:
    const IsochoricNeoHookean<dim> isochoric;
    const double                   kappa;
  };

  /**
   * Add a pressure p [Pa] (the Cauchy mean stress it carries) to @p state:
   * S += p J C^-1, D += p J (C^-1 (x) C^-1 - 2 I_{C^-1}) (the derivatives
   * of p J with respect to E at fixed p), S33 += p J in 2D plane strain.
   * The energy is left to the caller.
   */
  template <int dim>
  void
  add_pressure(MaterialState<dim>           &state,
               const dealii::Tensor<2, dim> &F,
               const double                  p);

  /** The law selected in the Material section. */
  template <int dim>
  std::unique_ptr<Material<dim>>
  create_material(const Parameters::Material &parameters);

  /**
   * The laws of the tissue regions of a run ('Scene/Regions'): the k-th
   * region's as element k - 1 (a cell of that region has material id k);
   * empty without regions.
   */
  template <int dim>
  std::vector<std::unique_ptr<Material<dim>>>
  create_region_materials(const Parameters::AllParameters &parameters);

  /**
   * The law of @p cell: (*laws)[its material id] when a law per region is
   * given, else @p material (the run's one law).
   */
  template <int dim, class CellIterator>
  const Material<dim> &
  law_of(const Material<dim>                      &material,
         const std::vector<const Material<dim> *> *laws,
         const CellIterator                       &cell)
  {
    return laws != nullptr ? *(*laws)[cell->material_id()] : material;
  }
} // namespace Suture

#endif
