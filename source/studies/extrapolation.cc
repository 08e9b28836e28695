#include <suture/studies/extrapolation.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/Dense>

namespace Suture
{
  namespace
  {
    /** Least-squares (Q*, C) of Q = Q* + C (h / h_0)^p and its residual. */
    std::pair<Eigen::Vector2d, double>
    fit_at_order(const std::vector<double> &h,
                 const std::vector<double> &q,
                 const double               p)
    {
      const auto      n = static_cast<Eigen::Index>(h.size());
      Eigen::MatrixXd A(n, 2);
      Eigen::VectorXd b(n);
      for (Eigen::Index i = 0; i < n; ++i)
        {
          A(i, 0) = 1;
          A(i, 1) = std::pow(h[i] / h[0], p);
          b(i)    = q[i];
        }
      const Eigen::Vector2d x = A.colPivHouseholderQr().solve(b);
      return {x, (A * x - b).norm()};
    }
  } // namespace

  Extrapolation
  richardson_extrapolation(const std::vector<double> &h,
                           const std::vector<double> &q)
  {
    if (h.size() != q.size() || h.size() < 3)
      throw std::invalid_argument(
        "richardson_extrapolation needs at least three (h, Q) pairs");
    const std::size_t n = q.size();
    Extrapolation     e;
    e.value = q.back();

    double scale = 0;
    for (const double v : q)
      scale = std::max(scale, std::abs(v));
    std::vector<double> d(n - 1);
    for (std::size_t i = 0; i + 1 < n; ++i)
      d[i] = q[i + 1] - q[i];
    if (std::all_of(d.begin(), d.end(), [&](const double x) {
          return std::abs(x) <= 1e-12 * scale;
        }))
      {
        e.converged   = true;
        e.uncertainty = std::abs(d.back());
        e.note        = "the same on every mesh (to 1e-12)";
        return e;
      }
    for (std::size_t i = 0; i + 1 < d.size(); ++i)
      {
        std::ostringstream why;
        if (d[i] * d[i + 1] <= 0)
          why << "the differences between successive meshes change sign";
        else
          {
            const double ratio = std::abs(d[i + 1] / d[i]);
            const double shrink =
              std::pow(h[i + 2] / h[i + 1], 0.3); // 2^-0.3 for halving
            if (ratio >= shrink)
              why << "the differences between successive meshes do not "
                     "shrink (ratio "
                  << ratio << "): no mesh limit in sight";
          }
        if (!why.str().empty())
          {
            e.uncertainty = std::abs(d.back());
            e.note        = why.str();
            return e;
          }
      }

    // residual as a function of the order: scan, then golden section
    const auto residual = [&](const double p) {
      return fit_at_order(h, q, p).second;
    };
    const double p_min = 0.3, p_max = 10, dp = 0.05;
    double       best_p = p_min, best_r = residual(p_min);
    for (double p = p_min + dp; p <= p_max + 1e-12; p += dp)
      if (const double r = residual(p); r < best_r)
        {
          best_p = p;
          best_r = r;
        }
    double a = std::max(p_min, best_p - dp), b = std::min(p_max, best_p + dp);
    const double g = 0.5 * (std::sqrt(5.0) - 1);
    for (unsigned int it = 0; it < 100 && b - a > 1e-12; ++it)
      {
        const double c = b - g * (b - a), x = a + g * (b - a);
        if (residual(c) < residual(x))
          b = x;
        else
          a = c;
      }
    const double p       = 0.5 * (a + b);
    const auto [coef, r] = fit_at_order(h, q, p);
    e.converged          = true;
    e.order              = p;
    e.value              = coef(0);
    e.uncertainty        = 1.25 * std::abs(q.back() - e.value) +
                    (n > 3 ? r / std::sqrt(double(n)) : 0.0);
    if (p <= p_min + 1e-6 || p >= p_max - 1e-6)
      e.note = "order at the end of the fitted range";
    return e;
  }

  double
  limit_at_order(const std::vector<double> &h,
                 const std::vector<double> &q,
                 const double               p)
  {
    if (h.size() != q.size() || h.size() < 2)
      throw std::invalid_argument(
        "limit_at_order needs at least two (h, Q) pairs");
    return fit_at_order(h, q, p).first(0);
  }
} // namespace Suture
