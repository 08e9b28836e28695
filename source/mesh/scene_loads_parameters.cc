// The Scene section's loads: the expressions of prescribed displacements,
// tractions, pressures and the body force checked before a run (each is
// evaluated where muparser can say what is wrong with it).

#include <deal.II/base/function_parser.h>
#include <deal.II/base/utilities.h>
#include <deal.II/lac/vector.h>

#include <suture/input/parameter_checks.h>
#include <suture/input/parameters.h>
#include <suture/mesh/scene_parameters.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

namespace Suture
{
  namespace Parameters
  {
    using namespace dealii;

    namespace
    {
      /** The first number written in @p expression that a double cannot
       * hold (e.g. 1e400, which muparser would read as inf), or empty. */
      std::string
      overflowing_number(const std::string &expression)
      {
        for (std::size_t i = 0; i < expression.size(); ++i)
          {
            const char c = expression[i];
            const bool in_name =
              i > 0 &&
              (std::isalnum(static_cast<unsigned char>(expression[i - 1])) ||
               expression[i - 1] == '_' || expression[i - 1] == '.');
            if (!std::isdigit(static_cast<unsigned char>(c)) || in_name)
              continue;
            char *end           = nullptr;
            errno               = 0;
            const double      x = std::strtod(expression.c_str() + i, &end);
            const std::size_t n = end - (expression.c_str() + i);
            if (errno == ERANGE && std::abs(x) > 1)
              return expression.substr(i, n);
            i += n > 0 ? n - 1 : 0;
          }
        return "";
      }

      /** Parse @p expressions of x, y (z) and lambda as muparser does and
       * evaluate every one, or reject @p entry naming the reason. */
      template <int dim>
      void
      check_expressions(const std::string              &entry,
                        const std::string              &value,
                        const std::vector<std::string> &expressions)
      {
        for (const std::string &e : expressions)
          if (const std::string n = overflowing_number(e); !n.empty())
            reject("Scene",
                   entry,
                   "'" + value + "'",
                   "the number " + n +
                     " is beyond the largest double (about 1.8e308)");
        // deal.II prints the parser's report to stderr before it throws;
        // the message below says it once
        struct Quiet
        {
          std::streambuf *saved = std::cerr.rdbuf(nullptr);
          ~Quiet()
          {
            std::cerr.rdbuf(saved);
          }
        };
        try
          {
            const Quiet         quiet;
            FunctionParser<dim> f(expressions.size());
            f.initialize(expression_variables(dim), expressions, {}, true);
            // the variables and functions are resolved at the first value
            // of each component
            Vector<double> v(expressions.size());
            f.vector_value(Point<dim>(), v);
          }
        catch (const std::exception &e)
          {
            // deal.II's exception text ends with the parser's reason
            std::string why  = e.what();
            const auto  info = why.find("Additional information:");
            if (info != std::string::npos)
              why = why.substr(info + 23);
            why = why.substr(0, why.find("Stacktrace:"));
            why = squeeze(why);
            reject("Scene",
                   entry,
                   "'" + value + "'",
                   "it is not an expression of " +
                     std::string(dim == 2 ? "x, y" : "x, y, z") +
                     " and lambda that muparser can evaluate (" +
                     Utilities::trim(why) + ")");
          }
      }
    } // namespace

    void
    Scene::validate_loads(const AllParameters &all) const
    {
      const unsigned int dim   = all.geometry.dimension;
      const auto         check = [&](const std::string              &entry,
                             const std::string              &value,
                             const std::vector<std::string> &e) {
        if (dim == 2)
          check_expressions<2>(entry, value, e);
        else
          check_expressions<3>(entry, value, e);
      };
      std::set<std::pair<std::string, unsigned int>> seen;
      for (const Prescribed &p : prescribed)
        {
          const std::string item = p.group + ": " +
                                   std::string(1, char('x' + p.component)) +
                                   " = " + p.expression;
          if (p.component >= dim)
            reject("Scene",
                   "Prescribed displacements",
                   "'" + item + "'",
                   "prescribes z, which a 2D scene does not have");
          if (is_wound_face(p.group))
            reject("Scene",
                   "Prescribed displacements",
                   "'" + item + "'",
                   "is on a wound face, which the stitches move");
          if (!seen.insert({p.group, p.component}).second)
            reject("Scene",
                   "Prescribed displacements",
                   "'" + item + "'",
                   "prescribes that component of '" + p.group +
                     "' a second time");
          for (const Support &s : supports)
            if (s.group == p.group && s.component[p.component])
              reject("Scene",
                     "Prescribed displacements",
                     "'" + item + "'",
                     "prescribes a component that 'Supports' holds at "
                     "zero; give it once");
          check("Prescribed displacements", item, {p.expression});
        }
      for (const Traction &t : tractions)
        {
          std::string item = t.group + ":";
          for (const std::string &e : t.expressions)
            item += " " + e + (&e == &t.expressions.back() ? "" : ",");
          if (t.expressions.size() != dim)
            reject("Scene",
                   "Tractions",
                   "'" + item + "'",
                   "needs " + to_string(dim) +
                     " components, one per coordinate direction");
          check("Tractions", item, t.expressions);
        }
      if (!body_force.empty())
        {
          std::string value;
          for (const std::string &e : body_force)
            value += (value.empty() ? "" : ", ") + e;
          if (body_force.size() != dim)
            reject("Scene",
                   "Body force",
                   "'" + value + "'",
                   "needs " + to_string(dim) +
                     " components, one per coordinate direction");
          check("Body force", value, body_force);
        }
      if (load_curve.empty())
        reject("Scene",
               "Load curve",
               "''",
               "needs at least one point 'load factor'");
      for (std::size_t k = 0; k < load_curve.size(); ++k)
        {
          const auto &[tau, f] = load_curve[k];
          if (!std::isfinite(tau) || !std::isfinite(f) || tau < 0 ||
              (k > 0 && !(tau > load_curve[k - 1].first)))
            reject("Scene",
                   "Load curve",
                   "'" + to_string(tau) + " " + to_string(f) + "'",
                   "the points need finite factors at loads >= 0 that "
                   "increase from point to point");
        }
      std::set<std::string> loaded;
      for (const Traction &t : tractions)
        if (!loaded.insert(t.group).second)
          reject("Scene",
                 "Tractions",
                 "'" + t.group + ": ...'",
                 "loads that boundary a second time; give its traction "
                 "once");
      for (const Pressure &p : pressures)
        {
          if (!loaded.insert(p.group).second)
            reject("Scene",
                   "Pressures",
                   "'" + p.group + ": " + p.expression + "'",
                   "loads a boundary that already has a traction or a "
                   "pressure; give it one load");
          check("Pressures", p.group + ": " + p.expression, {p.expression});
        }
      if ((!tractions.empty() || !pressures.empty()) &&
          all.error_estimate.needed(all.adaptivity))
        reject("Error estimate",
               "Stitch forces",
               "true",
               "the estimate's residual does not carry 'Scene/Tractions' "
               "and 'Pressures' yet; estimate without them");
      if (!pressures.empty() &&
          all.linear_solver.type == LinearSolverType::amg_cg)
        reject("Linear solver",
               "Type",
               "amg_cg",
               "follower pressures ('Scene/Pressures') make the tangent "
               "non-symmetric, which CG cannot solve; use 'direct' or "
               "'auto'");
      if ((!tractions.empty() || !pressures.empty() || !body_force.empty()) &&
          all.solver.mode == SolutionMode::incremental)
        reject("Solver",
               "Solution mode",
               "incremental",
               "the seed paper's incremental scheme carries prescribed "
               "displacements (the stitches' and 'Scene/Prescribed "
               "displacements'), not forces; 'Scene/Tractions', "
               "'Pressures' and 'Body force' need 'newton'");
    }
  } // namespace Parameters
} // namespace Suture
