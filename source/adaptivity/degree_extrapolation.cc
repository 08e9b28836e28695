// The stitch forces' error estimate extrapolated in the degree
// (degree_extrapolation.h).
#include <suture/adaptivity/degree_extrapolation.h>
#include <suture/studies/extrapolation.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace Suture
{
  void
  extrapolate_in_degree(std::vector<GoalEstimate>       &one,
                        const std::vector<GoalEstimate> &two,
                        const unsigned int               p,
                        const std::string               &refused)
  {
    if (one.size() != two.size() || p == 0)
      throw std::invalid_argument(
        "extrapolate_in_degree needs the same goals in both degrees");
    double value = 0, sum_one = 0, sum_two = 0;
    for (unsigned int k = 0; k < one.size(); ++k)
      {
        value += one[k].value;
        sum_one += one[k].one_degree_error();
        sum_two += two[k].error;
      }
    const double              q = p;
    const std::vector<double> h = {1.0, q / (q + 1), q / (q + 2)};
    Extrapolation             fit;
    if (!refused.empty())
      fit.note = refused;
    else if (std::max(std::abs(sum_one), std::abs(sum_two)) <=
             1e-12 * std::max(1.0, std::abs(value)))
      {
        fit.converged = true; // the same in every degree: nothing to fit
        fit.note      = "the same in all three degrees";
      }
    else
      fit =
        richardson_extrapolation(h, {value, value + sum_one, value + sum_two});
    for (unsigned int k = 0; k < one.size(); ++k)
      {
        GoalEstimate          &e = one[k];
        GoalEstimate::InDegree d;
        d.enriched_error = e.one_degree_error();
        d.further_error  = two[k].error;
        d.fitted         = fit.converged;
        d.exponent       = fit.order;
        d.note           = fit.note;
        e.error          = d.enriched_error;
        if (fit.converged && fit.order > 0)
          e.error = limit_at_order(h,
                                   {e.value,
                                    e.value + d.enriched_error,
                                    e.value + d.further_error},
                                   fit.order) -
                    e.value;
        e.in_degree = d;
      }
  }

  GoalEstimate
  sum_of(const std::vector<GoalEstimate> &estimates)
  {
    GoalEstimate sum;
    for (const GoalEstimate &e : estimates)
      {
        sum.value += e.value;
        sum.error += e.error;
        sum.first_order_error += e.first_order_error;
        if (e.in_degree)
          {
            if (!sum.in_degree)
              {
                sum.in_degree                 = *e.in_degree;
                sum.in_degree->enriched_error = 0;
                sum.in_degree->further_error  = 0;
              }
            sum.in_degree->enriched_error += e.in_degree->enriched_error;
            sum.in_degree->further_error += e.in_degree->further_error;
          }
      }
    return sum;
  }
} // namespace Suture
