#include <deal.II/base/function.h>
#include <deal.II/base/function_parser.h>
#include <deal.II/grid/tria.h>
#include <deal.II/numerics/vector_tools.h>

#include <suture/assembly/loads.h>
#include <suture/input/parameter_checks.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace Suture
{
  using namespace dealii;

  // ------------------------------------------------------------ LoadCurve
  LoadCurve::LoadCurve(std::vector<std::pair<double, double>> points)
    : points(std::move(points))
  {
    Assert(!this->points.empty(), ExcInternalError());
  }

  double
  LoadCurve::operator()(const double t) const
  {
    if (t <= points.front().first)
      return points.front().second;
    for (std::size_t k = 1; k < points.size(); ++k)
      if (t <= points[k].first)
        {
          const auto &[t0, f0] = points[k - 1];
          const auto &[t1, f1] = points[k];
          return f0 + (f1 - f0) * (t - t0) / (t1 - t0);
        }
    return points.back().second;
  }

  // --------------------------------------------------------- ParsedVector
  template <int dim>
  ParsedVector<dim>::ParsedVector(const std::vector<std::string> &expressions)
    : f(dim)
  {
    AssertDimension(expressions.size(), dim);
    f.initialize(Parameters::expression_variables(dim), expressions, {}, true);
  }

  template <int dim>
  Tensor<1, dim>
  ParsedVector<dim>::value(const Point<dim> &p) const
  {
    Tensor<1, dim> v;
    for (unsigned int d = 0; d < dim; ++d)
      v[d] = f.value(p, d);
    return v;
  }

  template <int dim>
  void
  ParsedVector<dim>::set_factor(const double lambda)
  {
    f.set_time(lambda);
  }

  // ----------------------------------------------------------- SceneLoads
  template <int dim>
  SceneLoads<dim>::SceneLoads(const Parameters::Scene &scene,
                              const BoundaryNames     &names)
    : curve(scene.load_curve)
  {
    std::map<std::string, std::vector<std::string>> by_group;
    for (const auto &p : scene.prescribed)
      {
        auto &e = by_group[p.group];
        e.resize(dim, "0");
        e[p.component] = p.expression;
      }
    for (const auto &[group, expressions] : by_group)
      {
        Prescribed p;
        p.id = names.at(group);
        p.mask.assign(dim, false);
        for (const auto &q : scene.prescribed)
          if (q.group == group)
            p.mask[q.component] = true;
        p.function = std::make_unique<FunctionParser<dim>>(dim);
        p.function->initialize(Parameters::expression_variables(dim),
                               expressions,
                               {},
                               true);
        prescribed.push_back(std::move(p));
      }
    for (const auto &t : scene.tractions)
      {
        traction_functions.push_back(
          std::make_unique<ParsedVector<dim>>(t.expressions));
        traction_by_id[names.at(t.group)] = traction_functions.back().get();
      }
    for (const auto &p : scene.pressures)
      {
        pressure_functions.push_back(std::make_unique<FunctionParser<dim>>(1));
        pressure_functions.back()->initialize(
          Parameters::expression_variables(dim), p.expression, {}, true);
        pressure_by_id[names.at(p.group)] = pressure_functions.back().get();
      }
    if (!scene.body_force.empty())
      body = std::make_unique<ParsedVector<dim>>(scene.body_force);
    set_load(0);
  }

  template <int dim>
  void
  SceneLoads<dim>::set_load(const double t)
  {
    lambda = curve(t);
    for (auto &p : prescribed)
      p.function->set_time(lambda);
    for (auto &f : traction_functions)
      f->set_factor(lambda);
    if (body)
      body->set_factor(lambda);
    for (auto &f : pressure_functions)
      f->set_time(lambda);
  }

  template <int dim>
  double
  SceneLoads<dim>::factor() const
  {
    return lambda;
  }

  template <int dim>
  bool
  SceneLoads<dim>::has_forces() const
  {
    return body != nullptr || !traction_by_id.empty() ||
           !pressure_by_id.empty();
  }

  template <int dim>
  bool
  SceneLoads<dim>::has_prescribed() const
  {
    return !prescribed.empty();
  }

  template <int dim>
  const TensorFunction<1, dim> *
  SceneLoads<dim>::body_force() const
  {
    return body.get();
  }

  template <int dim>
  const std::map<types::boundary_id, const TensorFunction<1, dim> *> &
  SceneLoads<dim>::tractions() const
  {
    return traction_by_id;
  }

  template <int dim>
  const std::map<types::boundary_id, const Function<dim> *> &
  SceneLoads<dim>::pressures() const
  {
    return pressure_by_id;
  }

  template <int dim>
  void
  SceneLoads<dim>::add_homogeneous(const Mapping<dim>        &mapping,
                                   const DoFHandler<dim>     &dofs,
                                   AffineConstraints<double> &constraints) const
  {
    for (const auto &p : prescribed)
      VectorTools::interpolate_boundary_values(mapping,
                                               dofs,
                                               p.id,
                                               Functions::ZeroFunction<dim>(
                                                 dim),
                                               constraints,
                                               ComponentMask(p.mask));
  }

  template <int dim>
  std::map<types::global_dof_index, double>
  SceneLoads<dim>::prescribed_values(const Mapping<dim>    &mapping,
                                     const DoFHandler<dim> &dofs) const
  {
    std::map<types::global_dof_index, double> values;
    for (const auto &p : prescribed)
      VectorTools::interpolate_boundary_values(
        mapping, dofs, p.id, *p.function, values, ComponentMask(p.mask));
    return values;
  }

  // ---------------------------------------------------- finite loads
  template <int dim>
  void
  check_loads_finite(const Parameters::Scene  &scene,
                     const BoundaryNames      &names,
                     const Triangulation<dim> &coarse)
  {
    // every factor the curve reaches: its points' and 64 steps between the
    // smallest and the largest
    std::vector<double> factors;
    double              lo = 0, hi = 0;
    for (const auto &[t, f] : scene.load_curve)
      {
        factors.push_back(f);
        lo = std::min(lo, f);
        hi = std::max(hi, f);
      }
    for (unsigned int k = 0; k <= 64; ++k)
      factors.push_back(lo + (hi - lo) * k / 64.0);

    // points of a boundary group: its faces' vertices and points between
    // them (a refined mesh's nodes lie near them); of the body: the cells'
    const auto face_points = [&](const types::boundary_id id) {
      std::vector<Point<dim>> points;
      for (const auto &cell : coarse.active_cell_iterators())
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary() && face->boundary_id() == id)
            for (const unsigned int v : face->vertex_indices())
              for (unsigned int k = 0; k < 8; ++k)
                points.push_back(face->vertex(v) +
                                 (k / 8.0) *
                                   (face->center() - face->vertex(v)));
      return points;
    };
    std::vector<Point<dim>> body_points;
    for (const auto &cell : coarse.active_cell_iterators())
      for (const unsigned int v : cell->vertex_indices())
        for (unsigned int k = 0; k < 4; ++k)
          body_points.push_back(cell->vertex(v) +
                                (k / 4.0) * (cell->center() - cell->vertex(v)));

    const auto check = [&](const std::string              &entry,
                           const std::string              &item,
                           const std::vector<std::string> &expressions,
                           const std::vector<Point<dim>>  &points) {
      FunctionParser<dim> f(expressions.size());
      f.initialize(Parameters::expression_variables(dim),
                   expressions,
                   {},
                   true);
      Vector<double> value(expressions.size());
      for (const double lambda : factors)
        {
          f.set_time(lambda);
          for (const Point<dim> &x : points)
            {
              f.vector_value(x, value);
              for (unsigned int c = 0; c < value.size(); ++c)
                if (!std::isfinite(value[c]))
                  {
                    std::ostringstream m;
                    m << "parameter 'Scene/" << entry << "' = '" << item
                      << "' is not allowed: '" << expressions[c]
                      << "' evaluates to "
                      << (std::isnan(value[c]) ? "NaN" :
                          value[c] > 0         ? "inf" :
                                                 "-inf")
                      << " at (";
                    for (unsigned int d = 0; d < dim; ++d)
                      m << (d > 0 ? ", " : "") << x[d];
                    m << ") with lambda = " << lambda
                      << "; a load must be finite on all of its boundary "
                         "(the body) for every factor of the load curve";
                    throw InputError(m.str());
                  }
            }
        }
    };
    const auto joined = [](const std::vector<std::string> &e) {
      std::string out;
      for (const auto &s : e)
        out += (out.empty() ? "" : ", ") + s;
      return out;
    };
    const char *axes = "xyz";
    for (const auto &p : scene.prescribed)
      check("Prescribed displacements",
            p.group + ": " + axes[p.component] + " = " + p.expression,
            {p.expression},
            face_points(names.at(p.group)));
    for (const auto &t : scene.tractions)
      check("Tractions",
            t.group + ": " + joined(t.expressions),
            t.expressions,
            face_points(names.at(t.group)));
    for (const auto &p : scene.pressures)
      check("Pressures",
            p.group + ": " + p.expression,
            {p.expression},
            face_points(names.at(p.group)));
    if (!scene.body_force.empty())
      check("Body force",
            joined(scene.body_force),
            scene.body_force,
            body_points);
  }

  template void
  check_loads_finite(const Parameters::Scene &,
                     const BoundaryNames &,
                     const Triangulation<2> &);
  template void
  check_loads_finite(const Parameters::Scene &,
                     const BoundaryNames &,
                     const Triangulation<3> &);

  template class ParsedVector<2>;
  template class ParsedVector<3>;
  template class SceneLoads<2>;
  template class SceneLoads<3>;
} // namespace Suture
