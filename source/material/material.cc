#include <deal.II/base/exceptions.h>
#include <deal.II/physics/elasticity/standard_tensors.h>

#include <suture/input/parameters.h>
#include <suture/material/goh_material.h>
#include <suture/material/material.h>

#include <cmath>

namespace Suture
{
  using namespace dealii;

  namespace
  {
    template <int dim>
    SymmetricTensor<2, dim>
    right_cauchy_green(const Tensor<2, dim> &F)
    {
      return symmetrize(transpose(F) * F);
    }

    /**
     * What the hyperelastic laws need of F: J (> 0, or the law named
     * throws), ln J, C, C^-1 and I1 of the 3D C (plane strain adds
     * C33 = 1).
     */
    template <int dim>
    struct Invariants
    {
      Invariants(const Tensor<2, dim> &F, const std::string &law)
        : J(determinant(F))
      {
        AssertThrow(J > 0,
                    ExcMessage(law + " law evaluated at det F = " +
                               std::to_string(J) + " <= 0"));
        C    = right_cauchy_green(F);
        Cinv = invert(C);
        lnJ  = std::log(J);
        I1   = trace(C) + (dim == 2 ? 1.0 : 0.0);
      }
      double                  J, lnJ, I1;
      SymmetricTensor<2, dim> C, Cinv;
    };

    /** (I_{A})_ijkl = (A_ik A_jl + A_il A_jk) / 2 of a symmetric A */
    template <int dim>
    SymmetricTensor<4, dim>
    symmetric_product(const SymmetricTensor<2, dim> &A)
    {
      SymmetricTensor<4, dim> P;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = i; j < dim; ++j)
          for (unsigned int k = 0; k < dim; ++k)
            for (unsigned int l = k; l < dim; ++l)
              P[i][j][k][l] = 0.5 * (A[i][k] * A[j][l] + A[i][l] * A[j][k]);
      return P;
    }
  } // namespace

  template <int dim>
  IsotropicMaterial<dim>::IsotropicMaterial(const double lambda,
                                            const double mu,
                                            const bool   plane_strain)
    : lambda(lambda)
    , mu(mu)
    , plane_strain(plane_strain)
  {}

  // ---------------------------------------------------- StVenantKirchhoff
  template <int dim>
  MaterialState<dim>
  StVenantKirchhoff<dim>::evaluate(const Tensor<2, dim> &F) const
  {
    using Std                       = Physics::Elasticity::StandardTensors<dim>;
    const SymmetricTensor<2, dim> E = 0.5 * (right_cauchy_green(F) - Std::I);
    MaterialState<dim>            s;
    const double                  lambda = this->lambda, mu = this->mu;
    s.S      = lambda * trace(E) * Std::I + 2.0 * mu * E;
    s.D      = lambda * Std::IxI + 2.0 * mu * Std::S;
    s.energy = 0.5 * lambda * trace(E) * trace(E) + mu * (E * E);
    if (dim == 2 && this->plane_strain)
      s.S33 = lambda * trace(E); // E33 = 0
    return s;
  }

  template <int dim>
  std::string
  StVenantKirchhoff<dim>::name() const
  {
    return "st_venant_kirchhoff";
  }

  // ----------------------------------------------------------- NeoHookean
  template <int dim>
  MaterialState<dim>
  NeoHookean<dim>::evaluate(const Tensor<2, dim> &F) const
  {
    using Std = Physics::Elasticity::StandardTensors<dim>;
    const double                   lambda = this->lambda, mu = this->mu;
    const Invariants<dim>          k(F, "neo-Hookean");
    const SymmetricTensor<2, dim> &Cinv = k.Cinv;
    const double                   lnJ = k.lnJ, I1 = k.I1;

    MaterialState<dim> s;
    s.S = mu * (Std::I - Cinv) + lambda * lnJ * Cinv;
    // dS/dE = lambda C^-1 (x) C^-1 + 2 (mu - lambda ln J) I_{C^-1}
    s.D = lambda * outer_product(Cinv, Cinv) +
          2.0 * (mu - lambda * lnJ) * symmetric_product(Cinv);
    s.energy = 0.5 * mu * (I1 - 3.0 - 2.0 * lnJ) + 0.5 * lambda * lnJ * lnJ;
    if (dim == 2)
      s.S33 = lambda * lnJ; // mu (1 - C33^-1) vanishes for C33 = 1
    return s;
  }

  template <int dim>
  std::string
  NeoHookean<dim>::name() const
  {
    return "neo_hookean";
  }

  // -------------------------------------------------------------- Demiray
  template <int dim>
  Demiray<dim>::Demiray(const double lambda,
                        const double mu,
                        const double exponent)
    : IsotropicMaterial<dim>(lambda, mu)
    , b(exponent)
  {}

  template <int dim>
  MaterialState<dim>
  Demiray<dim>::evaluate(const Tensor<2, dim> &F) const
  {
    using Std = Physics::Elasticity::StandardTensors<dim>;
    const double                   lambda = this->lambda, mu = this->mu;
    const Invariants<dim>          k(F, "Demiray");
    const SymmetricTensor<2, dim> &Cinv = k.Cinv;
    const double                   lnJ = k.lnJ, I1 = k.I1;
    const double                   psi = I1 - 3.0 - 2.0 * lnJ;
    const double                   e   = std::exp(b * psi);
    const SymmetricTensor<2, dim>  A   = Std::I - Cinv;

    MaterialState<dim> s;
    s.S = mu * e * A + lambda * lnJ * Cinv;
    s.D = lambda * outer_product(Cinv, Cinv) +
          2.0 * (mu * e - lambda * lnJ) * symmetric_product(Cinv) +
          2.0 * mu * b * e * outer_product(A, A);
    s.energy = 0.5 * mu / b * std::expm1(b * psi) + 0.5 * lambda * lnJ * lnJ;
    if (dim == 2)
      s.S33 = lambda * lnJ; // (I - C^-1)_33 = 0 for C33 = 1
    return s;
  }

  template <int dim>
  std::string
  Demiray<dim>::name() const
  {
    return "demiray";
  }

  // -------------------------------------------------- IsochoricNeoHookean
  template <int dim>
  IsochoricNeoHookean<dim>::IsochoricNeoHookean(const double mu)
    : mu(mu)
  {}

  template <int dim>
  MaterialState<dim>
  IsochoricNeoHookean<dim>::evaluate(const Tensor<2, dim> &F) const
  {
    using Std = Physics::Elasticity::StandardTensors<dim>;
    const Invariants<dim>          k(F, "neo-Hookean (isochoric part)");
    const SymmetricTensor<2, dim> &Cinv = k.Cinv;
    const double                   I1   = k.I1;
    const double                   a    = mu * std::pow(k.J, -2.0 / 3.0);

    MaterialState<dim> s;
    s.S = a * (Std::I - I1 / 3.0 * Cinv);
    s.D = 2.0 * a / 3.0 *
          (I1 * symmetric_product(Cinv) - outer_product(Std::I, Cinv) -
           outer_product(Cinv, Std::I) + I1 / 3.0 * outer_product(Cinv, Cinv));
    s.energy = 0.5 * (a * I1 - 3.0 * mu);
    if (dim == 2)
      s.S33 = a * (1.0 - I1 / 3.0); // C33 = 1
    return s;
  }

  template <int dim>
  std::string
  IsochoricNeoHookean<dim>::name() const
  {
    return "neo_hookean (isochoric part, mixed)";
  }

  template <int dim>
  void
  add_pressure(MaterialState<dim> &state, const Tensor<2, dim> &F, double p)
  {
    const double                  J    = determinant(F);
    const SymmetricTensor<2, dim> Cinv = invert(right_cauchy_green(F));
    state.S += p * J * Cinv;
    state.D +=
      p * J * (outer_product(Cinv, Cinv) - 2.0 * symmetric_product(Cinv));
    if (dim == 2)
      state.S33 += p * J;
  }

  // -------------------------------------------------- DecoupledNeoHookean
  template <int dim>
  DecoupledNeoHookean<dim>::DecoupledNeoHookean(const double lambda,
                                                const double mu)
    : isochoric(mu)
    , kappa(lambda + 2.0 * mu / 3.0)
  {}

  template <int dim>
  MaterialState<dim>
  DecoupledNeoHookean<dim>::evaluate(const Tensor<2, dim> &F) const
  {
    const Invariants<dim> k(F, "decoupled neo-Hookean");
    const double          J = k.J;
    MaterialState<dim>    s = isochoric.evaluate(F);
    add_pressure(s, F, 0.5 * kappa * (J - 1.0 / J));
    s.D += 0.5 * kappa * (J * J + 1.0) * outer_product(k.Cinv, k.Cinv);
    s.energy += 0.25 * kappa * (J * J - 1.0 - 2.0 * k.lnJ);
    return s;
  }

  template <int dim>
  std::string
  DecoupledNeoHookean<dim>::name() const
  {
    return "neo_hookean_decoupled";
  }

  // -------------------------------------------------------------- factory
  template <int dim>
  std::unique_ptr<Material<dim>>
  create_material(const Parameters::Material &p)
  {
    double     lambda = p.lambda();
    const bool plane_stress =
      dim == 2 && p.plane_model == Parameters::PlaneModel::plane_stress;
    if (plane_stress)
      lambda = 2.0 * lambda * p.mu() / (lambda + 2.0 * p.mu());
    switch (p.law)
      {
        case Parameters::ConstitutiveLaw::st_venant_kirchhoff:
          return std::make_unique<StVenantKirchhoff<dim>>(lambda,
                                                          p.mu(),
                                                          !plane_stress);
        case Parameters::ConstitutiveLaw::neo_hookean:
          if (p.formulation == Parameters::Formulation::mixed)
            return std::make_unique<IsochoricNeoHookean<dim>>(p.mu());
          return std::make_unique<NeoHookean<dim>>(lambda, p.mu());
        case Parameters::ConstitutiveLaw::demiray:
          return std::make_unique<Demiray<dim>>(lambda,
                                                p.mu(),
                                                p.stiffening_exponent);
        case Parameters::ConstitutiveLaw::neo_hookean_decoupled:
          return std::make_unique<DecoupledNeoHookean<dim>>(lambda, p.mu());
        case Parameters::ConstitutiveLaw::gasser_ogden_holzapfel:
          return std::make_unique<GasserOgdenHolzapfel<dim>>(
            p.mu(),
            p.kappa(),
            p.fibre_k1,
            p.fibre_k2,
            p.fibre_dispersion,
            fibre_directions(p.fibre_angles, p.fibre_plane_normal),
            p.formulation != Parameters::Formulation::mixed);
      }
    AssertThrow(false, ExcInternalError());
    return nullptr;
  }

  template class IsotropicMaterial<2>;
  template class IsotropicMaterial<3>;
  template class StVenantKirchhoff<2>;
  template class StVenantKirchhoff<3>;
  template class NeoHookean<2>;
  template class NeoHookean<3>;
  template class Demiray<2>;
  template class Demiray<3>;
  template class IsochoricNeoHookean<2>;
  template class IsochoricNeoHookean<3>;
  template class DecoupledNeoHookean<2>;
  template class DecoupledNeoHookean<3>;
  template void
  add_pressure(MaterialState<2> &, const Tensor<2, 2> &, double);
  template void
  add_pressure(MaterialState<3> &, const Tensor<2, 3> &, double);
  template <int dim>
  std::vector<std::unique_ptr<Material<dim>>>
  create_region_materials(const Parameters::AllParameters &p)
  {
    std::vector<std::unique_ptr<Material<dim>>> laws;
    for (const auto &region : p.scene.regions)
      laws.push_back(create_material<dim>(region.applied_to(p.material)));
    return laws;
  }

  template std::vector<std::unique_ptr<Material<2>>>
  create_region_materials(const Parameters::AllParameters &);
  template std::vector<std::unique_ptr<Material<3>>>
  create_region_materials(const Parameters::AllParameters &);
  template std::unique_ptr<Material<2>>
  create_material(const Parameters::Material &);
  template std::unique_ptr<Material<3>>
  create_material(const Parameters::Material &);
} // namespace Suture
