// Constitutive laws at a point, against closed forms and finite differences:
//  - both laws give S = 0 and D = lambda I x I + 2 mu II at F = I, so they
//    agree with linear elasticity for small strains;
//  - St. Venant-Kirchhoff under F = diag(s, 1): S11 = (lambda + 2 mu) E11,
//    S22 = lambda E11, E11 = (s^2 - 1) / 2 (plane strain);
//  - neo-Hookean under F = diag(s, 1): S11 = mu (1 - 1/s^2) + lambda ln s /
//    s^2, S22 = lambda ln s;
//  - S = dW/dE and D = dS/dE, checked by central differences in E (through
//    F = sqrt(I + 2 E) for symmetric perturbations) at a general F, 2D and
//    3D, for both laws;
//  - the Demiray law: S = dW/dE, D = dS/dE by central differences (2D and
//    3D), linear elasticity at F = I, under F = diag(s, 1)
//    S11 = mu e^(b psi) (1 - 1/s^2) + lambda ln s / s^2, S22 = lambda ln s
//    with psi = s^2 - 1 - 2 ln s, and the neo-Hookean law as b -> 0;
//  - the mixed formulation's isochoric neo-Hookean part and its pressure
//    term p J (add_pressure): S = dW/dE, D = dS/dE by the same central
//    differences; at F = I the isochoric tangent plus kappa I x I is linear
//    elasticity (kappa = lambda + 2 mu / 3); in 2D plane strain S11, S22 and
//    S33 equal the 3D law's at F = diag(F_2D, 1);
//  - the decoupled (Simo-Miehe) neo-Hookean law, W = mu/2 (J^-2/3 I1 - 3)
//    + kappa/4 (J^2 - 1 - 2 ln J): S = dW/dE, D = dS/dE (2D and 3D), linear
//    elasticity at F = I, and under F = diag(s, 1) (J = s, I1 = s^2 + 2)
//    S11 = 2 mu/3 s^-2/3 (1 - 1/s^2) + kappa/2 (1 - 1/s^2),
//    S22 = -mu/3 s^-2/3 (s^2 - 1) + kappa/2 (s^2 - 1); plane strain is the
//    3D law at F33 = 1;
//  - plane stress (St. Venant-Kirchhoff) uses lambda* = 2 lambda mu /
//    (lambda + 2 mu): S11 = E_Y / (1 - nu^2) E11 at F = diag(s, 1).
// Each check prints its relative error class ("< 1e-6: yes").

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>
#include <deal.II/physics/elasticity/standard_tensors.h>

#include <suture/material/material.h>

#include <cmath>
#include <iostream>

#include "common.h"

using namespace dealii;
using namespace Suture;
using suture_tests::yes;

namespace
{

  /** F with F^T F = I + 2 E: the symmetric square root (eigenvalues). */
  template <int dim>
  Tensor<2, dim>
  stretch_of(const SymmetricTensor<2, dim> &E)
  {
    const SymmetricTensor<2, dim> C =
      Physics::Elasticity::StandardTensors<dim>::I + 2.0 * E;
    const auto     eig = eigenvectors(C);
    Tensor<2, dim> U;
    for (unsigned int a = 0; a < dim; ++a)
      U +=
        std::sqrt(eig[a].first) * outer_product(eig[a].second, eig[a].second);
    return U;
  }

  template <int dim>
  double
  fd_errors(const Material<dim> &m, const SymmetricTensor<2, dim> &E0)
  {
    const double h   = 1e-6;
    const auto   s0  = m.evaluate(stretch_of(E0));
    double       err = 0, scale = s0.D.norm();
    for (unsigned int k = 0; k < dim; ++k)
      for (unsigned int l = k; l < dim; ++l)
        {
          SymmetricTensor<2, dim> dE;
          dE[k][l]            = h; // symmetric storage: dE_kl = dE_lk = h
          const double factor = (k == l ? 1.0 : 0.5);
          const auto   sp     = m.evaluate(stretch_of<dim>(E0 + dE));
          const auto   sm     = m.evaluate(stretch_of<dim>(E0 - dE));
          // dW/dE_kl (both kl and lk entries moved) = S_kl (k == l) or
          // 2 S_kl (k != l)
          const double dW = (sp.energy - sm.energy) / (2 * h);
          err = std::max(err, std::abs(dW * factor - s0.S[k][l]) / s0.S.norm());
          const SymmetricTensor<2, dim> dS = (sp.S - sm.S) / (2 * h);
          for (unsigned int i = 0; i < dim; ++i)
            for (unsigned int j = i; j < dim; ++j)
              err = std::max(err,
                             std::abs(dS[i][j] * factor - s0.D[i][j][k][l]) /
                               scale);
        }
    return err;
  }

  /**
   * |S, S33, W of the 2D state - those of the 3D state| at a general
   * plane F (F33 = 1): @p eval2 and @p eval3 evaluate a law in 2D plane
   * strain and in 3D.
   */
  template <class Eval2, class Eval3>
  double
  plane_strain_defect(const Eval2 &eval2, const Eval3 &eval3)
  {
    Tensor<2, 2> F2;
    F2[0][0] = 1.2;
    F2[0][1] = 0.3;
    F2[1][0] = -0.1;
    F2[1][1] = 0.85;
    Tensor<2, 3> F3;
    for (unsigned int i = 0; i < 2; ++i)
      for (unsigned int j = 0; j < 2; ++j)
        F3[i][j] = F2[i][j];
    F3[2][2]                  = 1;
    const MaterialState<2> s2 = eval2(F2);
    const MaterialState<3> s3 = eval3(F3);
    double                 err =
      std::abs(s2.S33 - s3.S[2][2]) + std::abs(s2.energy - s3.energy);
    for (unsigned int i = 0; i < 2; ++i)
      for (unsigned int j = 0; j < 2; ++j)
        err += std::abs(s2.S[i][j] - s3.S[i][j]);
    return err;
  }

  /** W = p J at a fixed pressure p: the volumetric term of add_pressure */
  template <int dim>
  class PressureWork : public Material<dim>
  {
  public:
    explicit PressureWork(const double p)
      : p(p)
    {}
    MaterialState<dim>
    evaluate(const Tensor<2, dim> &F) const override
    {
      MaterialState<dim> s{};
      s.energy = p * determinant(F);
      add_pressure(s, F, p);
      return s;
    }
    std::string
    name() const override
    {
      return "pressure work";
    }

  private:
    const double p;
  };

  template <int dim>
  void
  check_general(const double lambda, const double mu)
  {
    SymmetricTensor<2, dim> E;
    E[0][0] = 0.12;
    E[1][1] = -0.08;
    E[0][1] = 0.05;
    if (dim == 3)
      {
        E[dim - 1][dim - 1] = 0.03;
        E[0][dim - 1]       = -0.02;
      }
    const StVenantKirchhoff<dim> svk(lambda, mu);
    const NeoHookean<dim>        nh(lambda, mu);
    std::cout << dim << "D St. Venant-Kirchhoff: S = dW/dE, D = dS/dE "
              << "to 1e-6: " << yes(fd_errors(svk, E) < 1e-6) << std::endl;
    std::cout << dim << "D neo-Hookean: S = dW/dE, D = dS/dE to 1e-6: "
              << yes(fd_errors(nh, E) < 1e-6) << std::endl;

    const Demiray<dim> dm(lambda, mu, 2.5);
    std::cout << dim << "D Demiray: S = dW/dE, D = dS/dE to 1e-6: "
              << yes(fd_errors(dm, E) < 1e-6) << std::endl;
    const IsochoricNeoHookean<dim> iso(mu);
    const PressureWork<dim>        pw(0.3 * mu);
    std::cout << dim << "D isochoric neo-Hookean: S = dW/dE, D = dS/dE to "
              << "1e-6: " << yes(fd_errors(iso, E) < 1e-6) << std::endl;
    std::cout << dim << "D pressure term p J: S = dW/dE, D = dS/dE to 1e-6: "
              << yes(fd_errors(pw, E) < 1e-6) << std::endl;
    const DecoupledNeoHookean<dim> dnh(lambda, mu);
    std::cout << dim << "D decoupled neo-Hookean: S = dW/dE, D = dS/dE to "
              << "1e-6: " << yes(fd_errors(dnh, E) < 1e-6) << std::endl;

    using Std = Physics::Elasticity::StandardTensors<dim>;
    const SymmetricTensor<4, dim> D_lin = lambda * Std::IxI + 2 * mu * Std::S;
    {
      const auto   s     = iso.evaluate(Tensor<2, dim>(Std::I));
      const double kappa = lambda + 2 * mu / 3;
      std::cout << dim << "D isochoric neo-Hookean at F = I: S = 0, W = 0, "
                << "D + kappa I x I = linear elasticity: "
                << yes(s.S.norm() < 1e-9 && std::abs(s.energy) < 1e-9 &&
                       (s.D + kappa * Std::IxI - D_lin).norm() <
                         1e-12 * D_lin.norm())
                << std::endl;
    }
    const Tensor<2, dim> I = Std::I;
    for (const Material<dim> *m : {static_cast<const Material<dim> *>(&svk),
                                   static_cast<const Material<dim> *>(&nh),
                                   static_cast<const Material<dim> *>(&dm),
                                   static_cast<const Material<dim> *>(&dnh)})
      {
        const auto s = m->evaluate(I);
        std::cout << dim << "D " << m->name()
                  << " at F = I: S = 0, W = 0, D = linear elasticity: "
                  << yes(s.S.norm() < 1e-9 && std::abs(s.energy) < 1e-9 &&
                         (s.D - D_lin).norm() < 1e-12 * D_lin.norm())
                  << std::endl;
      }
  }
} // namespace

int
main()
{
  const double E = 1e6, nu = 0.4;
  const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu));
  const double mu     = E / (2 * (1 + nu));

  check_general<2>(lambda, mu);
  check_general<3>(lambda, mu);

  for (const double s : {0.6, 0.9, 1.3})
    {
      Tensor<2, 2> F;
      F[0][0]            = s;
      F[1][1]            = 1;
      const double E11   = (s * s - 1) / 2;
      const auto   a     = StVenantKirchhoff<2>(lambda, mu).evaluate(F);
      const auto   b     = NeoHookean<2>(lambda, mu).evaluate(F);
      const double svk11 = (lambda + 2 * mu) * E11, svk22 = lambda * E11;
      const double nh11 =
        mu * (1 - 1 / (s * s)) + lambda * std::log(s) / (s * s);
      const double nh22 = lambda * std::log(s);
      std::cout << "stretch " << s << ": St. Venant-Kirchhoff S11 " << a.S[0][0]
                << " S22 " << a.S[1][1] << " closed form: "
                << yes(std::abs(a.S[0][0] - svk11) < 1e-9 * E &&
                       std::abs(a.S[1][1] - svk22) < 1e-9 * E)
                << "; neo-Hookean S11 " << b.S[0][0] << " S22 " << b.S[1][1]
                << " closed form: "
                << yes(std::abs(b.S[0][0] - nh11) < 1e-9 * E &&
                       std::abs(b.S[1][1] - nh22) < 1e-9 * E)
                << std::endl;
    }

  for (const double s : {0.7, 1.3})
    {
      Tensor<2, 2> F;
      F[0][0]          = s;
      F[1][1]          = 1;
      const double b   = 2.5;
      const double psi = s * s - 1 - 2 * std::log(s);
      const auto   d   = Demiray<2>(lambda, mu, b).evaluate(F);
      const double s11 = mu * std::exp(b * psi) * (1 - 1 / (s * s)) +
                         lambda * std::log(s) / (s * s);
      const double s22  = lambda * std::log(s);
      const auto   soft = Demiray<2>(lambda, mu, 1e-9).evaluate(F);
      const auto   nh   = NeoHookean<2>(lambda, mu).evaluate(F);
      std::cout << "stretch " << s << ": Demiray (b = 2.5) S11 " << d.S[0][0]
                << " S22 " << d.S[1][1] << " closed form: "
                << yes(std::abs(d.S[0][0] - s11) < 1e-9 * E &&
                       std::abs(d.S[1][1] - s22) < 1e-9 * E)
                << ", stiffer than neo-Hookean: "
                << yes(std::abs(d.S[0][0]) > std::abs(nh.S[0][0]))
                << ", neo-Hookean as b -> 0 (S, D, W to 1e-6): "
                << yes((soft.S - nh.S).norm() < 1e-6 * nh.S.norm() &&
                       (soft.D - nh.D).norm() < 1e-6 * nh.D.norm() &&
                       std::abs(soft.energy - nh.energy) <
                         1e-6 * std::abs(nh.energy))
                << std::endl;
    }

  {
    // plane strain is the 3D law at F33 = 1
    const double pr  = -0.2 * mu;
    const double err = plane_strain_defect(
      [&](const Tensor<2, 2> &F) {
        MaterialState<2> s = IsochoricNeoHookean<2>(mu).evaluate(F);
        add_pressure(s, F, pr);
        return s;
      },
      [&](const Tensor<2, 3> &F) {
        MaterialState<3> s = IsochoricNeoHookean<3>(mu).evaluate(F);
        add_pressure(s, F, pr);
        return s;
      });
    std::cout << "isochoric neo-Hookean with pressure, plane strain = 3D at "
              << "F33 = 1 (S, S33, W): " << yes(err < 1e-9 * mu) << std::endl;
  }

  {
    // the decoupled neo-Hookean law: closed form under F = diag(s, 1), and
    // plane strain = 3D at F33 = 1
    const double kappa  = lambda + 2 * mu / 3;
    bool         closed = true;
    for (const double s : {0.7, 1.3})
      {
        Tensor<2, 2> F;
        F[0][0]        = s;
        F[1][1]        = 1;
        const auto   d = DecoupledNeoHookean<2>(lambda, mu).evaluate(F);
        const double a = mu * std::pow(s, -2.0 / 3.0);
        const double s11 =
          2 * a / 3 * (1 - 1 / (s * s)) + kappa / 2 * (1 - 1 / (s * s));
        const double s22 = -a / 3 * (s * s - 1) + kappa / 2 * (s * s - 1);
        closed           = closed && std::abs(d.S[0][0] - s11) < 1e-9 * E &&
                 std::abs(d.S[1][1] - s22) < 1e-9 * E;
      }
    const double err = plane_strain_defect(
      [&](const Tensor<2, 2> &F) {
        return DecoupledNeoHookean<2>(lambda, mu).evaluate(F);
      },
      [&](const Tensor<2, 3> &F) {
        return DecoupledNeoHookean<3>(lambda, mu).evaluate(F);
      });
    std::cout << "decoupled neo-Hookean under F = diag(s, 1), s = 0.7, 1.3: "
              << "closed form: " << yes(closed)
              << "; plane strain = 3D at F33 = 1 (S, S33, W): "
              << yes(err < 1e-9 * mu) << std::endl;
  }

  Parameters::Material p;
  p.law            = Parameters::ConstitutiveLaw::st_venant_kirchhoff;
  p.youngs_modulus = E;
  p.poissons_ratio = nu;
  p.plane_model    = Parameters::PlaneModel::plane_stress;
  const auto   ps  = create_material<2>(p);
  Tensor<2, 2> F;
  F[0][0]          = 1.1;
  F[1][1]          = 1;
  const double E11 = (1.1 * 1.1 - 1) / 2;
  const auto   s   = ps->evaluate(F);
  std::cout << "plane stress: S11 = E / (1 - nu^2) E11: "
            << yes(std::abs(s.S[0][0] - E / (1 - nu * nu) * E11) < 1e-9 * E)
            << ", S22 = nu E / (1 - nu^2) E11: "
            << yes(std::abs(s.S[1][1] - nu * E / (1 - nu * nu) * E11) <
                   1e-9 * E)
            << std::endl;
}
