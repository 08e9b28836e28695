#ifndef suture_material_material_parameters_h
#define suture_material_material_parameters_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/tensor.h>

#include <suture/input/input_error.h>
#include <suture/solver/solver_parameters.h>

#include <vector>

/**
 * The Material section: the constitutive law, its constants, the formulation.
 */
namespace Suture
{
  namespace Parameters
  {
    /** Constitutive laws available. */
    enum class ConstitutiveLaw
    {
      /** S = D E: the seed paper's incremental Hooke law (eq. 8) */
      st_venant_kirchhoff,
      /** exponential stiffening (Demiray-type), neo-Hookean as b -> 0 */
      demiray,
      /** compressible neo-Hookean */
      neo_hookean,
      /** Simo-Miehe decoupled neo-Hookean, one field */
      neo_hookean_decoupled,
      /** fibre-reinforced: neo-Hookean ground matrix and dispersed
       * collagen fibres (goh_material.h) */
      gasser_ogden_holzapfel
    };

    /** 2D kinematic assumption. */
    /** How the volumetric response is discretised. */
    enum class Formulation
    {
      /** the displacement alone (locks as nu -> 0.5) */
      displacement,
      /** Q_k displacement with a discontinuous P_(k-1) pressure condensed on
       * each cell (Q1-P0, Q2-P1): does not lock */
      mixed
    };

    enum class PlaneModel
    {
      plane_strain,
      plane_stress
    };

    /** Isotropic hyperelastic tissue. */
    struct Material
    {
      ConstitutiveLaw law;
      double          youngs_modulus;
      double          poissons_ratio;
      PlaneModel      plane_model;
      Formulation     formulation = Formulation::displacement;
      /** b of the Demiray law (dimensionless) */
      double stiffening_exponent = 0;
      /** the Gasser-Ogden-Holzapfel fibres: k1 [Pa], k2 [-], the
       * dispersion kappa_f in [0, 1/3], the families' angles [degrees] in
       * the plane normal to fibre_plane_normal (the defaults: Ni Annaidh et
       * al. 2012's fit and the calibrated angle, doc/skin_law.md) */
      double fibre_k1 = 243.6e6, fibre_k2 = 0.1327, fibre_dispersion = 0.1404;
      std::vector<double>  fibre_angles       = {31, -31};
      dealii::Tensor<1, 3> fibre_plane_normal = dealii::Tensor<1, 3>({0, 0, 1});
      /** small-strain linear elasticity instead of the geometrically
       * non-linear model (a model reduction) */
      bool small_strain;

      /** First Lame constant lambda = E nu / ((1 + nu)(1 - 2 nu)) [Pa]. */
      double
      lambda() const;
      /** Shear modulus mu = E / (2 (1 + nu)) [Pa]. */
      double
      mu() const;
      /** Bulk modulus kappa = E / (3 (1 - 2 nu)) [Pa]. */
      double
      kappa() const;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
      /** Check this section's entries, given the few values of other
       * sections they depend on; throws InputError naming the entry, the
       * value and what is allowed. */
      void
      validate(const unsigned int dimension,
               const SolutionMode solution_mode,
               const bool         displacement_study) const;
    };
  } // namespace Parameters
} // namespace Suture

#endif
