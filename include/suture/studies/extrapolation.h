#ifndef suture_studies_extrapolation_h
#define suture_studies_extrapolation_h

#include <string>
#include <vector>

/**
 * Richardson extrapolation of a quantity computed on a sequence of meshes:
 * the small dense fit a refinement study needs to estimate the mesh limit
 * of a quantity and the order at which the meshes approach it.
 */
namespace Suture
{
  /** The fit Q(h) = Q* + C h^p of a quantity to its values on meshes h. */
  struct Extrapolation
  {
    /**
     * true: the values converge monotonically (successive differences of
     * one sign, shrinking by at least 2^-0.3 per halving of h, order in
     * [0.3, 10]) and value is the fitted limit Q*; false: value is the
     * finest mesh's and note says why
     */
    bool converged = false;
    /** Q* (or the finest value) */
    double value = 0;
    /** observed order p (0 when not converged) */
    double order = 0;
    /**
     * An error bar of value: Roache's grid convergence index of the finest
     * mesh, 1.25 |Q(h_min) - Q*|, plus the rms residual of the fit when
     * more than three meshes enter it; when not converged the last
     * difference |Q(h_n) - Q(h_n-1)|
     */
    double      uncertainty = 0;
    std::string note;
  };

  /**
   * Fit Q(h) = Q* + C h^p to @p q on the meshes of sizes @p h (at least 3,
   * coarse to fine) by least squares: linear in (Q*, C) for a given p
   * (Eigen's QR), minimised over p by a scan and golden-section search.
   * With exactly three meshes of ratio r the fit is the classical
   * Richardson extrapolation p = ln((Q1 - Q2) / (Q2 - Q3)) / ln r.
   */
  Extrapolation
  richardson_extrapolation(const std::vector<double> &h,
                           const std::vector<double> &q);

  /**
   * The limit Q* of the least-squares fit Q(h) = Q* + C h^p to @p q on
   * @p h at the given order @p p (of another quantity's fit, whose error
   * has the same cause): no check that @p q converges.
   */
  double
  limit_at_order(const std::vector<double> &h,
                 const std::vector<double> &q,
                 const double               p);
} // namespace Suture

#endif
