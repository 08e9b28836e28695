#include <deal.II/physics/elasticity/standard_tensors.h>

#include <suture/manufactured.h>

#include <cmath>

namespace Suture
{
  using namespace dealii;

  namespace
  {
    constexpr double a = 0.1, b = 0.05;
  }

  Tensor<1, 2>
  ManufacturedDisplacement::value(const Point<2> &X, const double s) const
  {
    const double x = X[0], y = X[1], p = M_PI;
    Tensor<1, 2> u;
    u[0] = a * std::sin(p * y) + b * x * x;
    u[1] = a * std::sin(p * x) + b * x * y;
    return s * u;
  }

  Tensor<2, 2>
  ManufacturedDisplacement::gradient(const Point<2> &X, const double s) const
  {
    const double x = X[0], y = X[1], p = M_PI;
    Tensor<2, 2> g;
    g[0][0] = 2 * b * x;
    g[0][1] = a * p * std::cos(p * y);
    g[1][0] = a * p * std::cos(p * x) + b * y;
    g[1][1] = b * x;
    return s * g;
  }

  Tensor<3, 2>
  ManufacturedDisplacement::hessian(const Point<2> &X, const double s) const
  {
    const double x = X[0], y = X[1], p2 = M_PI * M_PI;
    Tensor<3, 2> h;
    // u_x = a sin(pi y) + b x^2
    h[0][0][0] = 2 * b;
    h[0][1][1] = -a * p2 * std::sin(M_PI * y);
    // u_y = a sin(pi x) + b x y
    h[1][0][0] = -a * p2 * std::sin(M_PI * x);
    h[1][0][1] = h[1][1][0] = b;
    (void)y;
    return s * h;
  }

  Tensor<1, 2>
  ManufacturedDisplacement::body_force(const Material<2> &material,
                                       const Point<2>    &X,
                                       const double       s) const
  {
    const Tensor<2, 2> F =
      Physics::Elasticity::StandardTensors<2>::I + gradient(X, s);
    const MaterialState<2> state = material.evaluate(F);
    const Tensor<3, 2>     H     = hessian(X, s);
    Tensor<1, 2>           div_P;
    for (unsigned int i = 0; i < 2; ++i)
      for (unsigned int J = 0; J < 2; ++J)
        for (unsigned int k = 0; k < 2; ++k)
          for (unsigned int L = 0; L < 2; ++L)
            {
              double A = (i == k) ? state.S[J][L] : 0.0;
              for (unsigned int M = 0; M < 2; ++M)
                for (unsigned int N = 0; N < 2; ++N)
                  A += F[i][M] * state.D[M][J][N][L] * F[k][N];
              div_P[i] += A * H[k][L][J];
            }
    return -div_P;
  }

  ManufacturedFunction::ManufacturedFunction(const double s)
    : Function<2>(2)
    , s(s)
  {}

  double
  ManufacturedFunction::value(const Point<2> &p, const unsigned int c) const
  {
    return u.value(p, s)[c];
  }

  Tensor<1, 2>
  ManufacturedFunction::gradient(const Point<2> &p, const unsigned int c) const
  {
    return u.gradient(p, s)[c];
  }

  ManufacturedBodyForce::ManufacturedBodyForce(const Material<2> &material,
                                               const double       s)
    : material(material)
    , s(s)
  {}

  Tensor<1, 2>
  ManufacturedBodyForce::value(const Point<2> &p) const
  {
    return u.body_force(material, p, s);
  }
} // namespace Suture
