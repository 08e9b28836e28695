#include <deal.II/base/convergence_table.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>

#include <suture/input/parameters.h>
#include <suture/io/output.h>
#include <suture/mesh/geometry.h>
#include <suture/studies/manufactured.h>
#include <suture/studies/verification.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>

namespace Suture
{
  using namespace dealii;

  void
  run_manufactured_study(const Parameters::AllParameters &parameters,
                         const ParameterHandler          &prm)
  {
    const auto &v      = parameters.verification;
    const bool  square = v.domain == Parameters::ManufacturedDomain::square;
    const unsigned int degree   = parameters.finite_element.polynomial_degree;
    const double       length   = parameters.geometry.height;
    const auto         material = create_material<2>(parameters.material);
    const bool         quiet =
      parameters.output.verbosity == Parameters::Verbosity::quiet;

    const std::string directory = parameters.output.run_directory();
    prepare_run_directory(directory);
    write_resolved_parameters(prm, directory);

    if (!quiet)
      std::cout << "Manufactured solution on the "
                << (square ? "square [0, H]^2" : "V-wound section")
                << ", H = " << length << " m, Q" << degree << ", "
                << material->name() << ", " << v.load_steps
                << " Newton load steps, " << v.levels << " levels" << std::endl;

    ConvergenceTable    table;
    std::vector<double> l2, h1;
    for (unsigned int level = 0; level < v.levels; ++level)
      {
        Triangulation<2> tria;
        if (square)
          {
            GridGenerator::subdivided_hyper_cube(tria, 4, 0, length);
            tria.refine_global(level);
          }
        else
          {
            Parameters::AllParameters p = parameters;
            p.mesh.global_refinements += level;
            make_mesh(p, tria);
          }
        const ManufacturedResult r =
          solve_manufactured(tria,
                             degree,
                             parameters.finite_element.n_quadrature_points_1d(),
                             *material,
                             v.load_steps,
                             length);
        l2.push_back(r.l2_error / r.l2_norm);
        h1.push_back(r.h1_error / r.h1_norm);
        table.add_value("level", level);
        table.add_value("cells", r.n_cells);
        table.add_value("dofs", r.n_dofs);
        table.add_value("newton", r.newton_iterations);
        table.add_value("L2", l2.back());
        table.add_value("H1", h1.back());
      }
    for (const char *c : {"L2", "H1"})
      {
        table.set_scientific(c, true);
        table.set_precision(c, 3);
        table.evaluate_convergence_rates(c,
                                         "cells",
                                         ConvergenceTable::reduction_rate_log2,
                                         2);
      }

    const auto rate = [](const std::vector<double> &e, const unsigned int k) {
      return std::log2(e[k - 1] / e[k]);
    };
    const unsigned int n  = l2.size();
    const double       q0 = rate(l2, n - 1), q1 = rate(h1, n - 1);
    const bool         ok0 = std::abs(q0 - (degree + 1)) <= 0.15;
    const bool         ok1 = std::abs(q1 - degree) <= 0.15;

    std::ostringstream verdict;
    verdict << "finest rates: L2 " << std::fixed << std::setprecision(2) << q0
            << " (optimal " << degree + 1 << (ok0 ? ", within" : ", NOT within")
            << " 0.15), H1 " << q1 << " (optimal " << degree
            << (ok1 ? ", within" : ", NOT within") << " 0.15)" << std::endl;
    {
      std::ostringstream f;
      f << "# relative errors |u - u_h| / |u| (L2) and |Grad(u - u_h)| / "
           "|Grad u| (H1)\n";
      table.write_text(f);
      f << "# " << verdict.str();
      write_report(
        (std::filesystem::path(directory) / "convergence.txt").string(),
        f.str());
    }
    if (!quiet)
      {
        table.write_text(std::cout);
        std::cout << verdict.str();
      }
  }
} // namespace Suture
