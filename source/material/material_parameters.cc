
#include <deal.II/base/utilities.h>

#include <suture/input/parameter_checks.h>
#include <suture/material/material_parameters.h>

namespace Suture
{
  using namespace dealii;

  namespace Parameters
  {
    double
    Material::lambda() const
    {
      return youngs_modulus * poissons_ratio /
             ((1.0 + poissons_ratio) * (1.0 - 2.0 * poissons_ratio));
    }

    double
    Material::mu() const
    {
      return youngs_modulus / (2.0 * (1.0 + poissons_ratio));
    }

    double
    Material::kappa() const
    {
      return youngs_modulus / (3.0 * (1.0 - 2.0 * poissons_ratio));
    }

    void
    Material::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Material");
      {
        prm.declare_entry("Constitutive law",
                          "neo_hookean",
                          Patterns::Selection(
                            "st_venant_kirchhoff|neo_hookean|demiray|"
                            "neo_hookean_decoupled|gasser_ogden_holzapfel"),
                          "'st_venant_kirchhoff': S = D E with constant "
                          "isotropic D, the seed paper's incremental Hooke "
                          "law (eq. 8). 'neo_hookean': W = mu/2 (I1 - 3 - "
                          "2 ln J) + lambda/2 (ln J)^2. 'demiray': the "
                          "exponentially stiffening form W = mu/(2 b) "
                          "[exp(b (I1 - 3 - 2 ln J)) - 1] + lambda/2 (ln J)^2 "
                          "(set 'Stiffening exponent' b). "
                          "'neo_hookean_decoupled': Simo and Miehe's W = "
                          "mu/2 (J^-2/3 I1 - 3) + kappa/4 (J^2 - 1 - 2 ln J), "
                          "kappa = E / (3 (1 - 2 nu)), in one field (the law "
                          "of the Cook membrane benchmark, "
                          "parameters/cook_membrane.prm). All use the Lame "
                          "constants of E and nu, so they agree for small "
                          "strains. 'gasser_ogden_holzapfel': skin's "
                          "fibre-reinforced law (Gasser, Ogden and Holzapfel "
                          "2006), W = mu/2 (I1b - 3) + k1/(2 k2) sum_i "
                          "[exp(k2 <E_i>^2) - 1] + kappa/4 (J^2 - 1 - 2 ln "
                          "J), E_i = kappa_f (I1b - 3) + (1 - 3 kappa_f) "
                          "(I4b_i - 1) with the isochoric invariants, a "
                          "family bearing load only while E_i > 0; E and nu "
                          "give the ground matrix's mu and the bulk modulus "
                          "kappa, the 'Fibre ...' entries the fibres.");
        prm.declare_entry("Stiffening exponent",
                          "0",
                          Patterns::Double(0.0, 100.0),
                          "b of 'Constitutive law = demiray' (dimensionless, "
                          "> 0): how fast the tissue stiffens under stretch; "
                          "the law is neo-Hookean as b -> 0. No default: a "
                          "calibration to the tensile means of human back "
                          "skin, not a published fit, is b = 5.81 with mu = "
                          "0.393 MPa (doc/skin_law.md).");
        prm.declare_entry("Fibre k1",
                          "243.6e6",
                          Patterns::Double(0.0, 1e10),
                          "k1 of 'Constitutive law = gasser_ogden_holzapfel': "
                          "the fibres' stiffness. Units: Pa (> 0). The "
                          "default is Ni Annaidh et al. 2012 (Ann. Biomed. "
                          "Eng. 40:1666-1678), human back skin, 243.6 read "
                          "in MPa (doc/skin_law.md decides the unit).");
        prm.declare_entry("Fibre k2",
                          "0.1327",
                          Patterns::Double(0.0, 1e3),
                          "k2 of 'Constitutive law = gasser_ogden_holzapfel': "
                          "the fibres' exponential stiffening, dimensionless "
                          "(> 0). The default is Ni Annaidh et al. 2012's.");
        prm.declare_entry("Fibre dispersion",
                          "0.1404",
                          Patterns::Double(0.0, 1.0 / 3.0),
                          "kappa_f of 'Constitutive law = "
                          "gasser_ogden_holzapfel', in [0, 1/3]: 0 aligned "
                          "fibres, 1/3 isotropically dispersed ones. The "
                          "default is Ni Annaidh et al. 2012's (0.1404 +- "
                          "0.0028). Their ground matrix, mu = 0.2014 MPa, is "
                          "'Young's modulus' = 2 mu (1 + nu), e.g. 584060 "
                          "at nu = 0.45.");
        prm.declare_entry("Fibre angles",
                          "31, -31",
                          Patterns::List(Patterns::Double(-360.0, 360.0), 1, 2),
                          "The fibre families of 'Constitutive law = "
                          "gasser_ogden_holzapfel' (one or two), each as its "
                          "angle in degrees in the fibre plane (2D: the x-y "
                          "plane, from x toward y), e.g. '30, -30' for two "
                          "families at +-30 degrees to x. A region takes its "
                          "own after nu ('Scene/Regions'). The default, two "
                          "families at +-31 degrees to the Langer line along "
                          "x, is a calibration and not a published value: "
                          "the strip meets the tensile means of human back "
                          "skin (Ni Annaidh et al. 2012, J. Mech. Behav. "
                          "Biomed. Mater. 5:139-148) with the pull at 59 "
                          "degrees to the families, placed across the stiffer "
                          "Langer line (doc/skin_law.md).");
        prm.declare_entry("Fibre plane normal",
                          "0, 0, 1",
                          Patterns::List(Patterns::Double(), 3, 3),
                          "The normal of the plane the 'Fibre angles' lie "
                          "in (the skin surface's normal); the angles are "
                          "measured from the x axis projected onto the plane "
                          "(the z axis if the normal is along x) toward n x "
                          "that axis. The default z gives (cos t, sin t, 0). "
                          "In 2D (plane strain) another normal turns the "
                          "fibres out of the section: '0, 1, 0' for a "
                          "cross-section whose y is the skin's depth puts "
                          "them in the skin surface x-z, (cos t, 0, -sin t); "
                          "plane strain holds the section's u_z = 0.");
        prm.declare_entry("Young's modulus",
                          "1e6",
                          Patterns::Double(1.0, 1e10),
                          "E, small-strain Young's modulus of the tissue. "
                          "Units: Pa, from 1 Pa to 1e10 Pa (skin: 1e4 .. "
                          "1e8 Pa).");
        prm.declare_entry("Poisson's ratio",
                          "0.4",
                          Patterns::Double(-1.0, 0.5),
                          "nu, small-strain Poisson's ratio, in (-1, 0.5).");
        prm.declare_entry("Plane model",
                          "plane_strain",
                          Patterns::Selection("plane_strain|plane_stress"),
                          "2D assumption: plane strain (E33 = 0) or plane "
                          "stress (S33 = 0).");
        prm.declare_entry(
          "Formulation",
          "displacement",
          Patterns::Selection("displacement|mixed"),
          "'displacement': the displacement field alone; plain Q1 locks "
          "(is far too stiff) as nu -> 0.5. 'mixed': Q_k displacement with "
          "a discontinuous P_(k-1) pressure, condensed on each cell (Q1-P0 "
          "mean dilatation, Q2-P1, as step-44's three-field element for "
          "this volumetric energy), with the decoupled neo-Hookean law "
          "W = mu/2 (J^-2/3 I1 - 3) + kappa/2 (J - 1)^2, kappa = E / (3 (1 - "
          "2 nu)); it does not lock. Needs 'Constitutive law = "
          "neo_hookean', finite strain and the Newton scheme.");
        prm.declare_entry("Kinematics",
                          "finite_strain",
                          Patterns::Selection("finite_strain|small_strain"),
                          "'finite_strain': the total-Lagrangian model "
                          "(Green-Lagrange strain, the law above). "
                          "'small_strain': a model reduction, linear "
                          "elasticity with the law's tangent at F = I "
                          "(sigma = C : sym grad u, no geometric stiffness); "
                          "valid only while strains and rotations stay "
                          "small, which the run's max_strain shows.");
      }
      prm.leave_subsection();
    }

    void
    Material::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Material");
      {
        const std::string l = prm.get("Constitutive law");
        law = l == "neo_hookean" ? ConstitutiveLaw::neo_hookean :
              l == "demiray"     ? ConstitutiveLaw::demiray :
              l == "neo_hookean_decoupled" ?
                               ConstitutiveLaw::neo_hookean_decoupled :
              l == "gasser_ogden_holzapfel" ?
                               ConstitutiveLaw::gasser_ogden_holzapfel :
                               ConstitutiveLaw::st_venant_kirchhoff;
        stiffening_exponent = prm.get_double("Stiffening exponent");
        fibre_k1            = prm.get_double("Fibre k1");
        fibre_k2            = prm.get_double("Fibre k2");
        fibre_dispersion    = prm.get_double("Fibre dispersion");
        fibre_angles.clear();
        for (const std::string &a :
             Utilities::split_string_list(prm.get("Fibre angles")))
          fibre_angles.push_back(Utilities::string_to_double(a));
        const std::vector<std::string> normal =
          Utilities::split_string_list(prm.get("Fibre plane normal"));
        for (unsigned int d = 0; d < 3; ++d)
          fibre_plane_normal[d] = Utilities::string_to_double(normal[d]);
        youngs_modulus = prm.get_double("Young's modulus");
        poissons_ratio = prm.get_double("Poisson's ratio");
        plane_model    = prm.get("Plane model") == "plane_strain" ?
                           PlaneModel::plane_strain :
                           PlaneModel::plane_stress;
        small_strain   = prm.get("Kinematics") == "small_strain";
        formulation    = prm.get("Formulation") == "mixed" ?
                           Formulation::mixed :
                           Formulation::displacement;
      }
      prm.leave_subsection();
    }

    void
    Material::validate(const unsigned int dimension,
                       const SolutionMode solution_mode,
                       const bool         displacement_study) const
    {
      const double nu = poissons_ratio;
      if (!(nu > -1.0 && nu < 0.5))
        reject("Material",
               "Poisson's ratio",
               to_string(nu),
               "must lie in (-1, 0.5); 0.5 (incompressible) needs a mixed "
               "formulation");
      if (plane_model == PlaneModel::plane_stress &&
          law != ConstitutiveLaw::st_venant_kirchhoff && dimension == 2)
        reject("Material",
               "Plane model",
               "plane_stress",
               "is available with 'Constitutive law = st_venant_kirchhoff' "
               "only; use plane_strain");
      if (formulation == Formulation::mixed)
        {
          const auto needs = [&](const bool ok, const std::string &what) {
            if (!ok)
              reject("Material", "Formulation", "mixed", "needs " + what);
          };
          needs(law == ConstitutiveLaw::neo_hookean ||
                  law == ConstitutiveLaw::gasser_ogden_holzapfel,
                "'Material/Constitutive law = neo_hookean' or "
                "gasser_ogden_holzapfel (their volumetric part is what the "
                "pressure carries)");
          needs(!small_strain, "'Material/Kinematics = finite_strain'");
          needs(solution_mode == SolutionMode::newton,
                "'Solver/Solution mode = newton'");
          needs(!displacement_study,
                "no model-reduction or manufactured-solution study (they "
                "use the displacement formulation)");
        }
      if (law == ConstitutiveLaw::demiray && !(stiffening_exponent > 0))
        reject("Material",
               "Stiffening exponent",
               to_string(stiffening_exponent),
               "must be > 0 with 'Constitutive law = demiray' (b -> 0 is "
               "neo_hookean)");
      if (law == ConstitutiveLaw::gasser_ogden_holzapfel)
        {
          if (!(fibre_k1 > 0))
            reject("Material",
                   "Fibre k1",
                   to_string(fibre_k1),
                   "must be > 0 with 'Constitutive law = "
                   "gasser_ogden_holzapfel' (units: Pa; k1 -> 0 is the "
                   "decoupled neo-Hookean ground matrix alone)");
          if (!(fibre_k2 > 0))
            reject("Material",
                   "Fibre k2",
                   to_string(fibre_k2),
                   "must be > 0 with 'Constitutive law = "
                   "gasser_ogden_holzapfel' (dimensionless)");
          if (!(fibre_plane_normal.norm() > 0))
            reject("Material",
                   "Fibre plane normal",
                   "0, 0, 0",
                   "must be a non-zero vector");
        }
      if (!(youngs_modulus >= 1.0))
        reject("Material",
               "Young's modulus",
               to_string(youngs_modulus),
               "must be > 0, from 1 Pa to 1e10 Pa (units: Pa)");
    }
  } // namespace Parameters
} // namespace Suture
