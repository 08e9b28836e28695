#include <suture/driver/run_scene.h>
#include <suture/input/parameters.h>
#include <suture/io/output.h>
#include <suture/mesh/geometry.h>
#include <suture/solver/newton.h>
#include <suture/stitches/stitches.h>
#include <suture/studies/model_reductions.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace Suture
{
  using namespace dealii;

  namespace
  {
    struct ModelRun
    {
      std::string name;
      StudySample sample;
      double      max_strain = 0;
      std::string failure;
      /** why the reduction does not apply to the scene, empty if it does */
      std::string not_applicable;
    };

    void
    run_model(const Parameters::AllParameters &p,
              ParameterHandler                &prm,
              ModelRun                        &run)
    {
      RunRequest request;
      request.sample           = true;
      request.surface_x        = p.refinement_study.surface_points;
      request.exclusion_radius = p.refinement_study.exclusion_radius;
      const RunResult result   = run_scene(p, prm, request);
      run.failure              = result.failure;
      if (!result.samples.empty())
        run.sample = result.samples.back();
      run.max_strain = result.max_strain;
    }

    /** a stitch tension, not their sum */
    bool
    is_tension(const std::string &name)
    {
      return name.rfind("tension_", 0) == 0 && name != "tension_sum";
    }

    /** One reduction's errors against the full model @p ref (stitch
     * forces against the largest @p t_max) and its verdict. */
    void
    report_reduction(std::ostream   &out,
                     const ModelRun &ref,
                     const ModelRun &r,
                     const double    t_max,
                     const double    tol,
                     const bool      test)
    {
      double worst_tension = 0;
      for (const auto &[n, v] : ref.sample.quantities)
        if (is_tension(n))
          worst_tension =
            std::max(worst_tension, std::abs(r.sample.quantity(n) - v) / t_max);
      const auto rel = [&](const std::string &n) {
        const double q = ref.sample.quantity(n);
        return std::abs(r.sample.quantity(n) - q) / std::abs(q);
      };
      const double e_sum = rel("tension_sum"), e_energy = rel("energy");
      double       e_u = 0, u_scale = 0;
      for (const auto &[n, v] : ref.sample.quantities)
        if (n.rfind("ux(", 0) == 0 || n.rfind("uy(", 0) == 0)
          {
            e_u     = std::max(e_u, std::abs(r.sample.quantity(n) - v));
            u_scale = std::max(u_scale, std::abs(v));
          }
      const double worst = std::max({worst_tension, e_sum, e_energy});
      // errors at round-off level differ between machines: a test run
      // states the bound they stay below
      const double round_off = 1e-8;
      const auto   shown     = [&](const double e) {
        std::ostringstream s;
        if (test && e < round_off)
          s << "below " << round_off;
        else
          s << std::setprecision(3) << e;
        return s.str();
      };
      out << std::endl
          << "    error: stitch tensions " << shown(worst_tension)
          << " of the largest, their sum " << shown(e_sum) << ", energy "
          << shown(e_energy) << ", surface displacements "
          << shown(u_scale > 0 ? e_u / u_scale : 0.0) << " of the largest"
          << std::endl;
      if (r.name == "half_domain")
        out << "    the half model "
            << (worst < round_off ? "reproduces" : "does NOT reproduce")
            << " the full model's stitch forces and energy to solver "
               "tolerance (largest error "
            << shown(worst)
            << (test && worst < round_off ? "" :
                worst < round_off         ? " < 1e-08" :
                                            " >= 1e-08")
            << "), on " << r.sample.dofs << " DoFs against " << ref.sample.dofs
            << std::endl;
      out << "    linear solves " << r.sample.newton_iterations
          << " (full model " << ref.sample.newton_iterations << ")";
      if (!test)
        out << ", wall time " << std::setprecision(3) << r.sample.wall_time
            << " s against " << ref.sample.wall_time << " s (ratio "
            << r.sample.wall_time / ref.sample.wall_time << ")";
      out << std::endl
          << "    " << (worst <= tol ? "ADEQUATE" : "NOT ADEQUATE")
          << " for this scene: largest error " << shown(worst)
          << (worst <= tol ? " <= " : " > ") << tol << std::endl;
    }
  } // namespace

  void
  run_model_reductions(const Parameters::AllParameters &parameters,
                       ParameterHandler                &prm)
  {
    namespace fs = std::filesystem;
    const bool quiet =
      parameters.output.verbosity == Parameters::Verbosity::quiet;
    const bool        test   = parameters.output.test_mode;
    const std::string folder = parameters.output.run_directory();
    prepare_run_directory(folder);

    const auto set =
      [&](const char *section, const char *entry, const std::string &v) {
        Parameters::set_entry(prm, section, entry, v);
      };
    // each run's entries are set in prm, and its parameters parsed from it
    std::vector<ModelRun> runs;
    const auto            run = [&](const std::string &name) {
      set("Output", "Directory", folder);
      set("Output", "Run name", name);
      set("Model reductions", "Reductions", "");
      const Parameters::AllParameters p =
        Parameters::parse(prm, parameters.input_directory);
      if (!quiet)
        std::cout << "=== Model reductions: " << name << std::endl;
      ModelRun r;
      r.name = name;
      run_model(p, prm, r);
      runs.push_back(r);
      return p;
    };

    set("Geometry", "Domain", "full");
    const Parameters::AllParameters full = run("full");
    for (const std::string &name : parameters.model_reductions.reductions)
      {
        set("Geometry", "Domain", "full");
        set("Material", "Kinematics", "finite_strain");
        set("Solver", "Solution mode", "newton");
        set("Stitches",
            "Increments per stitch",
            std::to_string(parameters.stitches.increments_per_stitch));
        if (name == "small_strain")
          set("Material", "Kinematics", "small_strain");
        else if (name == "half_domain")
          {
            const std::string defect = mirror_symmetry_defect(full);
            if (!defect.empty())
              {
                ModelRun r;
                r.name           = name;
                r.not_applicable = defect;
                runs.push_back(r);
                continue;
              }
            set("Geometry", "Domain", "left_half");
          }
        else
          {
            // as many increments as Newton needed linear solves: equal cost
            const unsigned int solves = runs.front().sample.newton_iterations;
            const unsigned int n_increments =
              LoadSequence(parameters.stitches).n_increments();
            set("Solver", "Solution mode", "incremental");
            set("Stitches",
                "Increments per stitch",
                std::to_string(std::max<long>(
                  1,
                  std::lround(
                    double(parameters.stitches.increments_per_stitch) * solves /
                    n_increments))));
          }
        run(name);
      }

    // ---- the comparison
    const ModelRun    &ref = runs.front();
    std::ostringstream out;
    const double       tol = parameters.model_reductions.tolerance;
    out << "Model reductions against the full model (Newton, finite strain; "
        << ref.sample.dofs << " DoFs), tolerance " << tol
        << " on the stitch forces and the energy:" << std::endl;
    if (!ref.failure.empty())
      {
        out << "  the full model FAILED: " << ref.failure << std::endl;
      }
    double t_max = 0;
    for (const auto &[n, v] : ref.sample.quantities)
      if (is_tension(n))
        t_max = std::max(t_max, std::abs(v));
    out << "  full model: max |Green-Lagrange strain| " << std::setprecision(3)
        << ref.max_strain << ", stitch-force sum " << std::setprecision(7)
        << ref.sample.quantity("tension_sum") << ", energy "
        << ref.sample.quantity("energy") << std::endl;
    bool any_failed = !ref.failure.empty();
    for (unsigned int i = 1; i < runs.size() && ref.failure.empty(); ++i)
      {
        const ModelRun &r = runs[i];
        out << "  " << r.name << ":";
        if (!r.not_applicable.empty())
          {
            out << " not applicable: the scene is not mirror-symmetric ("
                << r.not_applicable << ")" << std::endl;
            continue;
          }
        if (!r.failure.empty())
          {
            out << " FAILED: " << r.failure << std::endl;
            any_failed = true;
            continue;
          }
        report_reduction(out, ref, r, t_max, tol, test);
      }

    const fs::path report = fs::path(folder) / "model_reductions.txt";
    write_report(report.string(), out.str());
    if (!quiet)
      std::cout << out.str()
                << (test ? std::string() :
                           "Written to " + report.string() + "\n");
    if (any_failed)
      throw SolveFailure("a model of the comparison failed (see above)");
  }
} // namespace Suture
