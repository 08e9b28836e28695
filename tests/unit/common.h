// Helpers shared by the unit-check programs.
#ifndef suture_tests_unit_common_h
#define suture_tests_unit_common_h

#include <suture/material/material.h>
#include <suture/material/material_parameters.h>

#include <memory>

namespace suture_tests
{
  /** "yes" / "NO": the verdict a check prints (the .output holds "yes"). */
  inline const char *
  yes(const bool b)
  {
    return b ? "yes" : "NO";
  }

  /** The scene's material, plane strain: E = 1 MPa, nu = 0.4 by default. */
  inline std::unique_ptr<Suture::Material<2>>
  plane_strain_law(const bool   st_venant_kirchhoff,
                   const double youngs_modulus = 1e6,
                   const double poissons_ratio = 0.4)
  {
    Suture::Parameters::Material p;
    p.law            = st_venant_kirchhoff ?
                         Suture::Parameters::ConstitutiveLaw::st_venant_kirchhoff :
                         Suture::Parameters::ConstitutiveLaw::neo_hookean;
    p.youngs_modulus = youngs_modulus;
    p.poissons_ratio = poissons_ratio;
    p.plane_model    = Suture::Parameters::PlaneModel::plane_strain;
    return Suture::create_material<2>(p);
  }
} // namespace suture_tests

#endif
