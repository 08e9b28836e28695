// The Gasser-Ogden-Holzapfel law (source/material/goh_material.cc), with the
// human back-skin constants of Ni Annaidh et al. 2012 (mu = 0.2014 MPa, k2 =
// 0.1327, kappa_f = 0.1404) and k1 = 243.6 kPa, two families at +-41
// degrees to x (the test does not depend on which unit k1 has):
//  - P = F S = dW/dF by central differences of the energy, and the change
//    of S along a direction dF equals D : sym(F^T dF) by central
//    differences of S (1e-6), at a general F with both families stretched,
//    in 3D and 2D, with and without the volumetric part;
//  - in 2D plane strain, S, D and S33 equal the 3D law's at
//    F = diag(F_2D, 1) (1e-12);
//  - at F = I the tangent is linear elasticity with mu and the bulk
//    modulus kappa (the fibres carry nothing at zero strain; 1e-12);
//  - the tension-only switch: where every family's E_i <= 0 (compression
//    along the fibres) the law equals the decoupled neo-Hookean law of the
//    same mu and kappa (1e-12), and where a family is stretched it does
//    not;
//  - uniaxial tension of the incompressible law (the isochoric part and a
//    pressure that frees the lateral faces), F = diag(l, l^-1/2, l^-1/2),
//    one family along the pull: sigma_11 = mu (l^2 - 1/l) + 2 k1 E exp(k2
//    E^2) l [kappa_f (l - l^-2) + (1 - 3 kappa_f) l], E = kappa_f (l^2 +
//    2/l - 3) + (1 - 3 kappa_f)(l^2 - 1) (1e-10), and the energy is the
//    closed form's; across the fibres (the family along y, which the pull
//    shortens: E < 0) sigma_11 = mu (l^2 - 1/l), the ground matrix's.

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>
#include <deal.II/physics/elasticity/standard_tensors.h>

#include <suture/material/goh_material.h>
#include <suture/material/material.h>

#include <cmath>
#include <iostream>

#include "common.h"

using namespace dealii;
using namespace Suture;
using suture_tests::yes;

namespace
{
  const double mu = 0.2014e6, kappa = 50 * mu, k1 = 243.6e3, k2 = 0.1327,
               dispersion = 0.1404;

  std::vector<Tensor<1, 3>>
  families(const std::vector<double> &degrees)
  {
    return fibre_directions(degrees, Tensor<1, 3>({0, 0, 1}));
  }

  /** A general F with both +-41 degree families stretched. */
  template <int dim>
  Tensor<2, dim>
  general_F()
  {
    Tensor<2, dim> F;
    const double   v[3][3] = {{1.21, 0.07, -0.04},
                              {-0.05, 1.12, 0.06},
                              {0.03, -0.02, 0.93}};
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = 0; j < dim; ++j)
        F[i][j] = v[i][j];
    return F;
  }

  /** The largest relative differences of P = F S and of dS against
   * central differences of W and S at F. */
  template <int dim>
  std::pair<double, double>
  derivative_errors(const Material<dim> &law, const Tensor<2, dim> &F)
  {
    const MaterialState<dim> s = law.evaluate(F);
    const Tensor<2, dim>     P = F * Tensor<2, dim>(s.S);
    const double             h = 1e-6;
    Tensor<2, dim>           P_fd;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = 0; j < dim; ++j)
        {
          Tensor<2, dim> Fp = F, Fm = F;
          Fp[i][j] += h;
          Fm[i][j] -= h;
          P_fd[i][j] =
            (law.evaluate(Fp).energy - law.evaluate(Fm).energy) / (2 * h);
        }
    Tensor<2, dim> dF;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = 0; j < dim; ++j)
        dF[i][j] = 0.3 * std::sin(1.0 + 3 * i + j);
    const SymmetricTensor<2, dim> dS_fd =
      (law.evaluate(F + h * dF).S - law.evaluate(F - h * dF).S) / (2 * h);
    const SymmetricTensor<2, dim> dS = s.D * symmetrize(transpose(F) * dF);
    return {(P - P_fd).norm() / P.norm(), (dS - dS_fd).norm() / dS.norm()};
  }

  template <int dim>
  void
  check_derivatives(const bool volumetric)
  {
    const GasserOgdenHolzapfel<dim> law(
      mu, kappa, k1, k2, dispersion, families({41, -41}), volumetric);
    const Tensor<2, dim> F        = general_F<dim>();
    const auto           strains  = law.fibre_strains(F);
    const auto [P_error, D_error] = derivative_errors(law, F);
    std::cout << dim << "D" << (volumetric ? "" : ", isochoric part")
              << ": both families stretched: "
              << yes(strains[0] > 0 && strains[1] > 0)
              << "; P = dW/dF (1e-6): " << yes(P_error < 1e-6)
              << "; dS = D : dE (1e-6): " << yes(D_error < 1e-6) << std::endl;
  }

  /** 2D plane strain against the 3D law at F = diag(F_2D, 1). */
  void
  check_plane_strain()
  {
    const GasserOgdenHolzapfel<2> law2(
      mu, kappa, k1, k2, dispersion, families({41, -41}));
    const GasserOgdenHolzapfel<3> law3(
      mu, kappa, k1, k2, dispersion, families({41, -41}));
    const Tensor<2, 2> F2 = general_F<2>();
    Tensor<2, 3>       F3;
    for (unsigned int i = 0; i < 2; ++i)
      for (unsigned int j = 0; j < 2; ++j)
        F3[i][j] = F2[i][j];
    F3[2][2]                 = 1;
    const MaterialState<2> a = law2.evaluate(F2);
    const MaterialState<3> b = law3.evaluate(F3);
    double                 S = 0, D = 0;
    for (unsigned int i = 0; i < 2; ++i)
      for (unsigned int j = 0; j < 2; ++j)
        {
          S = std::max(S, std::abs(a.S[i][j] - b.S[i][j]));
          for (unsigned int k = 0; k < 2; ++k)
            for (unsigned int l = 0; l < 2; ++l)
              D = std::max(D, std::abs(a.D[i][j][k][l] - b.D[i][j][k][l]));
        }
    const double S33 = std::abs(a.S33 - b.S[2][2]);
    std::cout << "2D plane strain = the 3D law at F33 = 1: S, S33 (1e-12): "
              << yes(S < 1e-12 * b.S.norm() && S33 < 1e-12 * b.S.norm())
              << ", D (1e-12): " << yes(D < 1e-12 * b.D.norm())
              << ", energy (1e-12): "
              << yes(std::abs(a.energy - b.energy) < 1e-12 * b.energy)
              << std::endl;
  }

  void
  check_linear_limit()
  {
    using Std = Physics::Elasticity::StandardTensors<3>;
    const GasserOgdenHolzapfel<3> law(
      mu, kappa, k1, k2, dispersion, families({41, -41}));
    const MaterialState<3>      s = law.evaluate(unit_symmetric_tensor<3>());
    const SymmetricTensor<4, 3> linear =
      (kappa - 2. / 3. * mu) * Std::IxI + 2 * mu * Std::S;
    std::cout << "F = I: S = 0, D = linear elasticity with mu and kappa "
                 "(1e-12): "
              << yes(s.S.norm() < 1e-12 * mu &&
                     (s.D - linear).norm() < 1e-12 * linear.norm())
              << std::endl;
  }

  void
  check_tension_only()
  {
    const GasserOgdenHolzapfel<3> law(
      mu, kappa, k1, k2, dispersion, families({0}));
    const DecoupledNeoHookean<3> ground(kappa - 2. / 3. * mu, mu);
    // compressed along the fibres (x), free laterally
    Tensor<2, 3> F;
    F[0][0] = 0.85;
    F[1][1] = F[2][2]        = 1.06;
    F[0][1]                  = 0.02;
    const MaterialState<3> a = law.evaluate(F), b = ground.evaluate(F);
    const bool             inactive = law.fibre_strains(F)[0] <= 0;
    const bool             same     = (a.S - b.S).norm() < 1e-12 * b.S.norm() &&
                      (a.D - b.D).norm() < 1e-12 * b.D.norm() &&
                      std::abs(a.energy - b.energy) < 1e-12 * b.energy;
    // stretched along them: the fibres add stress
    Tensor<2, 3> G;
    G[0][0] = 1.15;
    G[1][1] = G[2][2]  = 0.94;
    const double added = (law.evaluate(G).S - ground.evaluate(G).S).norm() /
                         ground.evaluate(G).S.norm();
    std::cout << "compressed fibres (E_1 <= 0: " << yes(inactive)
              << ") carry nothing: the decoupled neo-Hookean law (1e-12): "
              << yes(same)
              << "; stretched ones add stress (> 10%): " << yes(added > 0.1)
              << std::endl;
  }

  /** sigma_11 of the incompressible law under uniaxial stress: the
   * isochoric part's Cauchy stress with the pressure that frees the
   * lateral faces (sigma_22 = 0). */
  double
  uniaxial_stress(const Material<3> &isochoric, const Tensor<2, 3> &F)
  {
    const Tensor<2, 3> sigma =
      F * Tensor<2, 3>(isochoric.evaluate(F).S) * transpose(F);
    return sigma[0][0] - sigma[1][1];
  }

  void
  check_uniaxial()
  {
    const GasserOgdenHolzapfel<3> along(
      mu, kappa, k1, k2, dispersion, families({0}), false);
    const GasserOgdenHolzapfel<3> across(
      mu, kappa, k1, k2, dispersion, families({90}), false);
    double error_along = 0, error_energy = 0, error_across = 0;
    for (const double l : {1.05, 1.2, 1.4})
      {
        Tensor<2, 3> F;
        F[0][0] = l;
        F[1][1] = F[2][2] = 1 / std::sqrt(l);
        const double k    = dispersion;
        const double E    = k * (l * l + 2 / l - 3) + (1 - 3 * k) * (l * l - 1);
        const double exact =
          mu * (l * l - 1 / l) + 2 * k1 * E * std::exp(k2 * E * E) * l *
                                   (k * (l - 1 / (l * l)) + (1 - 3 * k) * l);
        const double W = mu / 2 * (l * l + 2 / l - 3) +
                         k1 / (2 * k2) * (std::exp(k2 * E * E) - 1);
        error_along =
          std::max(error_along,
                   std::abs(uniaxial_stress(along, F) - exact) / exact);
        error_energy =
          std::max(error_energy, std::abs(along.evaluate(F).energy - W) / W);
        const double ground = mu * (l * l - 1 / l);
        error_across =
          std::max(error_across,
                   std::abs(uniaxial_stress(across, F) - ground) / ground);
      }
    std::cout << "uniaxial tension, incompressible, l = 1.05, 1.2, 1.4: along "
                 "the fibres sigma_11 = the closed form (1e-10): "
              << yes(error_along < 1e-10)
              << ", W = the closed form (1e-10): " << yes(error_energy < 1e-10)
              << "; across them the ground matrix's mu (l^2 - 1/l) (1e-10): "
              << yes(error_across < 1e-10) << std::endl;
  }

  void
  check_directions()
  {
    const auto   a = fibre_directions({30, 90}, Tensor<1, 3>({0, 0, 1}));
    const auto   b = fibre_directions({90}, Tensor<1, 3>({0, 1, 0}));
    const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
    std::cout << "fibre directions: 30 degrees about z = (cos 30, sin 30, 0), "
                 "90 about z = y, 90 about y = -z: "
              << yes((a[0] - Tensor<1, 3>({c, s, 0})).norm() < 1e-15 &&
                     (a[1] - Tensor<1, 3>({0, 1, 0})).norm() < 1e-15 &&
                     (b[0] - Tensor<1, 3>({0, 0, -1})).norm() < 1e-15)
              << std::endl;
  }
} // namespace

int
main()
{
  check_derivatives<3>(true);
  check_derivatives<3>(false);
  check_derivatives<2>(true);
  check_derivatives<2>(false);
  check_plane_strain();
  check_linear_limit();
  check_tension_only();
  check_uniaxial();
  check_directions();
}
