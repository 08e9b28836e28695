// Richardson extrapolation Q(h) = Q* + C h^p (the reference of a
// refinement study), on sequences whose limit and order are known in
// closed form:
//  - Q = 3 + 2 h^2 on h = 1, 1/2, 1/4: Q* = 3 and p = 2 (exact: three
//    meshes determine the fit), uncertainty 1.25 |Q(1/4) - 3| = 0.15625;
//  - Q = 1 - 0.7 h^1.5 on five meshes: Q* = 1, p = 1.5 (least squares
//    with zero residual);
//  - Q = 5 + h^2 + 1e-3 (-1)^i h on four meshes: the fit still finds the
//    limit within 2e-3 and an order near 2;
//  - Q = ln(1/h), the growth of a point load's force under refinement:
//    the differences do not shrink, so no limit is claimed;
//  - differences that change sign: no limit is claimed;
//  - the same value on every mesh: converged to itself.

#include <suture/studies/extrapolation.h>

#include <cmath>
#include <iostream>
#include <vector>

#include "common.h"

using suture_tests::yes;

namespace
{
  std::vector<double>
  meshes(const unsigned int n)
  {
    std::vector<double> h;
    for (unsigned int i = 0; i < n; ++i)
      h.push_back(std::pow(0.5, i));
    return h;
  }

  template <typename F>
  std::vector<double>
  sample(const std::vector<double> &h, F f)
  {
    std::vector<double> q;
    for (unsigned int i = 0; i < h.size(); ++i)
      q.push_back(f(h[i], i));
    return q;
  }
} // namespace

int
main()
{
  using Suture::richardson_extrapolation;
  {
    const auto h = meshes(3);
    const auto e =
      richardson_extrapolation(h, sample(h, [](double x, unsigned) {
                                 return 3 + 2 * x * x;
                               }));
    std::cout << "quadratic, 3 meshes: converged " << yes(e.converged)
              << ", limit 3 to 1e-10 " << yes(std::abs(e.value - 3) < 1e-10)
              << ", order 2 to 1e-8 " << yes(std::abs(e.order - 2) < 1e-8)
              << ", uncertainty 0.15625 to 1e-9 "
              << yes(std::abs(e.uncertainty - 0.15625) < 1e-9) << std::endl;
  }
  {
    const auto h = meshes(5);
    const auto e =
      richardson_extrapolation(h, sample(h, [](double x, unsigned) {
                                 return 1 - 0.7 * std::pow(x, 1.5);
                               }));
    std::cout << "order 1.5, 5 meshes: converged " << yes(e.converged)
              << ", limit 1 to 1e-9 " << yes(std::abs(e.value - 1) < 1e-9)
              << ", order 1.5 to 1e-7 " << yes(std::abs(e.order - 1.5) < 1e-7)
              << std::endl;
  }
  {
    const auto h = meshes(4);
    const auto e =
      richardson_extrapolation(h, sample(h, [](double x, unsigned i) {
                                 return 5 + x * x + 1e-3 * (i % 2 ? -x : x);
                               }));
    std::cout << "perturbed, 4 meshes: converged " << yes(e.converged)
              << ", limit 5 to 2e-3 " << yes(std::abs(e.value - 5) < 2e-3)
              << ", order in [1.8, 2.2] "
              << yes(e.order >= 1.8 && e.order <= 2.2)
              << ", uncertainty covers the error "
              << yes(e.uncertainty >= std::abs(e.value - 5)) << std::endl;
  }
  {
    const auto h = meshes(4);
    const auto e =
      richardson_extrapolation(h, sample(h, [](double x, unsigned) {
                                 return std::log(1 / x);
                               }));
    std::cout << "logarithmic growth: no limit claimed " << yes(!e.converged)
              << ", reason given " << yes(!e.note.empty()) << std::endl;
  }
  {
    const std::vector<double> h = meshes(3), q = {1.0, 1.2, 1.1};
    const auto                e = richardson_extrapolation(h, q);
    std::cout << "oscillating: no limit claimed " << yes(!e.converged)
              << ", finest value kept " << yes(e.value == 1.1)
              << ", uncertainty the last difference "
              << yes(std::abs(e.uncertainty - 0.1) < 1e-12) << std::endl;
  }
  {
    const std::vector<double> h = meshes(3), q = {2.0, 2.0, 2.0};
    const auto                e = richardson_extrapolation(h, q);
    std::cout << "constant: converged " << yes(e.converged) << ", limit 2 "
              << yes(e.value == 2) << std::endl;
  }
}
