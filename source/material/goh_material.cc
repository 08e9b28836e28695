#include <deal.II/base/exceptions.h>

#include <suture/material/goh_material.h>

#include <Sacado.hpp>

#include <array>
#include <cmath>
#include <type_traits>

namespace Suture
{
  using namespace dealii;

  namespace
  {
    /**
     * The independent components of the 3D C as AD variables: in 3D C11,
     * C22, C33, C12, C13, C23; in 2D (plane strain) C11, C22, C12 and C33
     * (= 1, a variable for S33).  row/col give each variable's indices.
     */
    template <int dim>
    struct Components;
    template <>
    struct Components<3>
    {
      static constexpr unsigned int                n   = 6;
      static constexpr std::array<unsigned int, n> row = {{0, 1, 2, 0, 0, 1}};
      static constexpr std::array<unsigned int, n> col = {{0, 1, 2, 1, 2, 2}};
    };
    template <>
    struct Components<2>
    {
      static constexpr unsigned int                n   = 4;
      static constexpr std::array<unsigned int, n> row = {{0, 1, 0, 2}};
      static constexpr std::array<unsigned int, n> col = {{0, 1, 1, 2}};
    };

    /** The 3D C of F (plane strain: C33 = 1). */
    template <int dim>
    std::array<std::array<double, 3>, 3>
    cauchy_green(const Tensor<2, dim> &F)
    {
      std::array<std::array<double, 3>, 3> C{};
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          for (unsigned int k = 0; k < dim; ++k)
            C[i][j] += F[k][i] * F[k][j];
      if (dim == 2)
        C[2][2] = 1.;
      return C;
    }
  } // namespace

  template <int dim>
  template <typename T>
  T
  GasserOgdenHolzapfel<dim>::energy(const std::array<std::array<T, 3>, 3> &C,
                                    std::vector<double> *strains) const
  {
    using std::exp;
    using std::log;
    using std::pow;
    using std::sqrt;
    const T det = C[0][0] * (C[1][1] * C[2][2] - C[1][2] * C[2][1]) -
                  C[0][1] * (C[1][0] * C[2][2] - C[1][2] * C[2][0]) +
                  C[0][2] * (C[1][0] * C[2][1] - C[1][1] * C[2][0]);
    const T J     = sqrt(det);
    const T scale = pow(det, -1. / 3.); // J^-2/3
    const T I1b   = scale * (C[0][0] + C[1][1] + C[2][2]);
    T       W     = 0.5 * mu * (I1b - 3.);
    for (const Tensor<1, 3> &a : fibres)
      {
        T I4 = 0.;
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = 0; j < 3; ++j)
            I4 += a[i] * C[i][j] * a[j];
        const T E =
          dispersion * (I1b - 3.) + (1. - 3. * dispersion) * (scale * I4 - 1.);
        if (strains != nullptr)
          {
            if constexpr (std::is_same_v<T, double>)
              strains->push_back(E);
          }
        if (E > 0)
          W += k1 / (2. * k2) * (exp(k2 * E * E) - 1.);
      }
    if (volumetric)
      W += 0.25 * kappa * (J * J - 1. - 2. * log(J));
    return W;
  }

  template <int dim>
  GasserOgdenHolzapfel<dim>::GasserOgdenHolzapfel(
    const double                     mu,
    const double                     kappa,
    const double                     k1,
    const double                     k2,
    const double                     dispersion,
    const std::vector<Tensor<1, 3>> &fibres,
    const bool                       volumetric)
    : mu(mu)
    , kappa(kappa)
    , k1(k1)
    , k2(k2)
    , dispersion(dispersion)
    , fibres(fibres)
    , volumetric(volumetric)
  {
    AssertThrow(k2 > 0,
                ExcMessage("the Gasser-Ogden-Holzapfel law needs k2 > 0"));
    AssertThrow(dispersion >= 0 && dispersion <= 1. / 3.,
                ExcMessage("the fibre dispersion must lie in [0, 1/3]"));
  }

  template <int dim>
  MaterialState<dim>
  GasserOgdenHolzapfel<dim>::evaluate(const Tensor<2, dim> &F) const
  {
    const double J = determinant(F);
    AssertThrow(J > 0,
                ExcMessage("Gasser-Ogden-Holzapfel law evaluated at det F = " +
                           std::to_string(J) + " <= 0"));
    using V                  = Components<dim>;
    constexpr unsigned int n = V::n;
    // static sizes: no allocation per operation
    using AD1                           = Sacado::Fad::SFad<double, n>;
    using AD2                           = Sacado::Fad::SFad<AD1, n>;
    const auto                        C = cauchy_green(F);
    std::array<std::array<AD2, 3>, 3> c;
    for (auto &row : c)
      row.fill(AD2(0.));
    for (unsigned int v = 0; v < n; ++v)
      {
        const AD2 x(n, v, AD1(n, v, C[V::row[v]][V::col[v]]));
        c[V::row[v]][V::col[v]] = x;
        c[V::col[v]][V::row[v]] = x;
      }
    const AD2 W = energy(c);

    // dW/dC_ij = w_ij dW/dc_v with w = 1 on the diagonal and 1/2 off it
    // (c_v stands for both C_ij and C_ji)
    const auto weight = [](const unsigned int v) {
      return V::row[v] == V::col[v] ? 1. : 0.5;
    };
    MaterialState<dim> s;
    s.energy = W.val().val();
    for (unsigned int v = 0; v < n; ++v)
      {
        const unsigned int i = V::row[v], j = V::col[v];
        if (i >= dim || j >= dim)
          {
            s.S33 = 2. * W.dx(v).val(); // 2D: C33
            continue;
          }
        s.S[i][j] = 2. * weight(v) * W.dx(v).val();
        for (unsigned int u = 0; u < n; ++u)
          {
            const unsigned int k = V::row[u], l = V::col[u];
            if (k < dim && l < dim)
              s.D[i][j][k][l] = 4. * weight(v) * weight(u) * W.dx(v).dx(u);
          }
      }
    return s;
  }

  template <int dim>
  std::vector<double>
  GasserOgdenHolzapfel<dim>::fibre_strains(const Tensor<2, dim> &F) const
  {
    std::vector<double> strains;
    energy(cauchy_green(F), &strains);
    return strains;
  }

  template <int dim>
  std::string
  GasserOgdenHolzapfel<dim>::name() const
  {
    return "gasser_ogden_holzapfel";
  }

  std::vector<Tensor<1, 3>>
  fibre_directions(const std::vector<double> &degrees,
                   const Tensor<1, 3>        &normal)
  {
    AssertThrow(normal.norm() > 0,
                ExcMessage("the fibre plane's normal must not be 0"));
    const Tensor<1, 3> n = normal / normal.norm();
    Tensor<1, 3>       e1;
    e1[0] = 1;
    e1 -= (e1 * n) * n;
    if (e1.norm() < 1e-8)
      {
        e1    = Tensor<1, 3>();
        e1[2] = 1;
        e1 -= (e1 * n) * n;
      }
    e1 /= e1.norm();
    const Tensor<1, 3>        e2 = cross_product_3d(n, e1);
    std::vector<Tensor<1, 3>> a;
    for (const double t : degrees)
      {
        const double r = t * M_PI / 180.;
        a.push_back(std::cos(r) * e1 + std::sin(r) * e2);
      }
    return a;
  }

  template class GasserOgdenHolzapfel<2>;
  template class GasserOgdenHolzapfel<3>;
} // namespace Suture
