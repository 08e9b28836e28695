#include <suture/driver/run_scene.h>
#include <suture/input/parameters.h>
#include <suture/io/output.h>
#include <suture/mesh/geometry.h>
#include <suture/solver/newton.h>
#include <suture/studies/sequence_study.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

namespace Suture
{
  using namespace dealii;

  namespace
  {
    struct OrderRun
    {
      std::string               label;
      std::vector<unsigned int> sequence;
      RunHistory                history;
      std::string               failure;
    };

    /** a folder name for an order: its name, or order_4_1_7 */
    std::string
    label_of(const std::string &spec, const std::vector<unsigned int> &seq)
    {
      if (spec == "bottom_up" || spec == "top_down" || spec == "centre_out")
        return spec;
      std::string l = "order";
      for (const unsigned int k : seq)
        l += "_" + std::to_string(k);
      return l;
    }

    void
    run_order(const Parameters::AllParameters &p,
              ParameterHandler                &prm,
              OrderRun                        &run)
    {
      const RunResult result = run_scene(p, prm, RunRequest());
      run.failure            = result.failure;
      run.history            = result.history;
      if (!run.failure.empty() &&
          dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
        std::cerr << "Solve failed (order " << run.label << "): " << run.failure
                  << std::endl;
    }
  } // namespace

  void
  run_sequence_study(const Parameters::AllParameters &parameters,
                     ParameterHandler                &prm)
  {
    namespace fs                      = std::filesystem;
    const bool        test_mode       = parameters.output.test_mode;
    const std::string study_directory = parameters.output.run_directory();
    prepare_run_directory(study_directory);

    std::vector<OrderRun> runs;
    for (const std::string &spec : parameters.sequence_study.orders)
      {
        OrderRun run;
        run.sequence =
          parameters.stitches.sequence_of(spec, "Sequence study/Orders");
        run.label = label_of(spec, run.sequence);

        std::string order_list;
        for (const unsigned int k : run.sequence)
          order_list += (order_list.empty() ? "" : ", ") + std::to_string(k);
        Parameters::set_entry(prm, "Stitches", "Insertion order", "custom");
        Parameters::set_entry(prm, "Stitches", "Custom order", order_list);
        Parameters::set_entry(prm, "Output", "Directory", study_directory);
        Parameters::set_entry(prm, "Output", "Run name", run.label);
        Parameters::set_entry(prm, "Sequence study", "Orders", "");
        const Parameters::AllParameters p =
          Parameters::parse(prm, parameters.input_directory);

        if (parameters.output.verbosity != Parameters::Verbosity::quiet)
          std::cout << "=== Sequence study: order " << run.label << " ("
                    << order_list << ")" << std::endl;
        run_order(p, prm, run);
        runs.push_back(run);
      }

    // the report
    std::ostringstream out;
    const char        *unit = parameters.geometry.dimension == 2 ? "N/m" : "N";
    out << "Suture-sequence study: " << runs.size() << " orders of stitches";
    for (const unsigned int k : runs.front().history.sites)
      out << ' ' << k;
    out << std::endl;
    double      worst_tension = 0, worst_gap = 0, tension_scale = 0;
    const auto &reference = runs.front();
    // the scale of the gaps: the V's opening, or a scene's widest initial
    // gap
    const VWound wound(parameters.geometry, parameters.stitches.n_sites);
    double       gap_scale = wound.left_half_width + wound.right_half_width;
    if (parameters.mesh.generator == Parameters::MeshGenerator::file &&
        !reference.history.gap.empty())
      gap_scale = *std::max_element(reference.history.gap.front().begin(),
                                    reference.history.gap.front().end());
    for (const OrderRun &run : runs)
      {
        out << "order " << run.label << ":";
        for (const unsigned int k : run.sequence)
          out << ' ' << k;
        if (!run.failure.empty())
          {
            out << "  FAILED: " << run.failure << std::endl;
            continue;
          }
        out << std::endl
            << "  stitch  peak tension [" << unit << "]  final tension ["
            << unit << "]   (peak: largest magnitude while tied)" << std::endl;
        const auto &h = run.history;
        for (unsigned int j = 0; j < h.sites.size(); ++j)
          {
            // the tension of largest magnitude while the stitch is tied
            double peak = 0;
            for (unsigned int i = 0; i < h.tension.size(); ++i)
              if (h.inserted[i][j] &&
                  std::abs(h.tension[i][j]) > std::abs(peak))
                peak = h.tension[i][j];
            const double final_t = h.tension.back()[j];
            tension_scale        = std::max(tension_scale, std::abs(final_t));
            out << "  " << std::setw(6) << h.sites[j] << "  " << std::setw(19)
                << std::setprecision(6) << peak << "  " << std::setw(20)
                << final_t << std::endl;
            if (reference.failure.empty())
              worst_tension =
                std::max(worst_tension,
                         std::abs(final_t -
                                  reference.history.tension.back()[j]));
          }
        out << "  final gap of the open sites [mm]:";
        bool any = false;
        for (unsigned int k = 1; k <= h.gap.back().size(); ++k)
          if (std::find(h.sites.begin(), h.sites.end(), k) == h.sites.end())
            {
              out << "  " << k << ": " << std::setprecision(6)
                  << 1e3 * h.gap.back()[k - 1];
              any = true;
            }
        out << (any ? "" : " none") << std::endl;
        if (reference.failure.empty())
          for (unsigned int k = 0; k < h.gap.back().size(); ++k)
            worst_gap = std::max(worst_gap,
                                 std::abs(h.gap.back()[k] -
                                          reference.history.gap.back()[k]));
      }

    const bool all_converged =
      std::all_of(runs.begin(), runs.end(), [](const OrderRun &r) {
        return r.failure.empty();
      });
    if (all_converged && runs.size() > 1)
      {
        const double rel_t =
          tension_scale > 0 ? worst_tension / tension_scale : 0;
        const double rel_g = worst_gap / gap_scale;
        const bool   same  = rel_t < 1e-6 && rel_g < 1e-6;
        out << "Final state across the orders: tensions differ by ";
        if (test_mode)
          out << (rel_t < 1e-6 ? "less" : "MORE") << " than 1e-6";
        else
          out << std::setprecision(2) << std::scientific << rel_t
              << std::defaultfloat;
        out << " of the largest, gaps by ";
        if (test_mode)
          out << (rel_g < 1e-6 ? "less" : "MORE") << " than 1e-6";
        else
          out << std::setprecision(2) << std::scientific << rel_g
              << std::defaultfloat;
        out << " of the opening: "
            << (same ? "the final state does not depend on the order." :
                       "the final state DEPENDS on the order (a closure "
                       "fraction below 1 ties what each stitch finds; "
                       "otherwise Newton reached different equilibria).")
            << std::endl;
      }

    const fs::path report = fs::path(study_directory) / "sequence_study.txt";
    write_report(report.string(), out.str());
    if (parameters.output.verbosity != Parameters::Verbosity::quiet)
      std::cout << out.str()
                << (test_mode ? std::string() :
                                "Written to " + report.string() + "\n");
    if (!all_converged)
      throw SolveFailure("the sequence study has orders whose runs failed "
                         "(see above); the report lists them");
  }
} // namespace Suture
