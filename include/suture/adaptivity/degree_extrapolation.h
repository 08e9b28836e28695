#ifndef suture_adaptivity_degree_extrapolation_h
#define suture_adaptivity_degree_extrapolation_h

#include <suture/adaptivity/error_estimate.h>

#include <string>
#include <vector>

/**
 * The stitch forces' error estimate extrapolated in the degree ('Error
 * estimate/Extrapolation in degree').  The estimate of error_estimate.h is
 * Q_{p+1} - Q_p on the same mesh: where the mesh does not resolve a
 * singular field (the bite ends), the spaces of higher degree approach it
 * only algebraically, and one degree higher captures a fraction of the
 * error (about half on the contact scene's graded mesh, and in the linear
 * bite of tests/unit/error_estimate).  With the estimate two degrees
 * higher too, the three values Q_p, Q_{p+1}, Q_{p+2} determine the fit
 * Q_q = Q* + C (p / q)^g in the degree q: extrapolation in p (Szabo &
 * Babuska, Finite Element Analysis, Wiley 1991, ch. 6, where the fit is in
 * the DoFs, which on a fixed mesh grow as q^d).
 */
namespace Suture
{
  /**
   * Extrapolate the estimates @p one (one degree above the primal degree
   * @p p; their error becomes the extrapolated one, GoalEstimate::
   * in_degree keeps both) with the same goals' estimates @p two (two
   * degrees above).  The sum of the goals is fitted
   * (richardson_extrapolation() with h = p / q, which refuses differences
   * that change sign or do not shrink), and every goal at the sum's order:
   * their errors have one cause, the bite ends' singular fields, all of
   * one kind, and a small stitch's three values need not be monotone (its
   * error is the difference of larger contributions of either sign).
   * Where the sum does not fit, or @p refused gives a reason not to fit
   * (the enriched Newton of either degree did not converge: a fit through
   * such a value amplifies its error), every error stays the one-degree
   * one.
   */
  void
  extrapolate_in_degree(std::vector<GoalEstimate>       &one,
                        const std::vector<GoalEstimate> &two,
                        const unsigned int               p,
                        const std::string               &refused = "");

  /** The sum of the goals @p estimates: value, errors and, where they
   * were extrapolated, their one- and two-degree errors (the sum of
   * limits at one order is the limit of the sum). */
  GoalEstimate
  sum_of(const std::vector<GoalEstimate> &estimates);
} // namespace Suture

#endif
