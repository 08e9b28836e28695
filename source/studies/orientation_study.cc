#include <deal.II/grid/tria.h>

#include <suture/driver/run_scene.h>
#include <suture/input/parameter_checks.h>
#include <suture/input/parameters.h>
#include <suture/io/output.h>
#include <suture/io/run_folder.h>
#include <suture/mesh/geometry.h>
#include <suture/solver/newton.h>
#include <suture/studies/orientation_study.h>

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
    /** What the study keeps of one angle's run. */
    struct AngleRun
    {
      double     angle;
      RunHistory history;
      /** the final state's energy, stress and stitch-force sum */
      StudySample final_state;
      /** the skin surface's largest and smallest displacement along the
       * normal [m] (NaN: no surface) */
      double      un_max = std::numeric_limits<double>::quiet_NaN();
      double      un_min = std::numeric_limits<double>::quiet_NaN();
      std::string failure;

      /** peak: the tension of largest magnitude while tied */
      double
      peak(const unsigned int j) const
      {
        double p = 0;
        for (unsigned int i = 0; i < history.tension.size(); ++i)
          if (history.inserted[i][j] &&
              std::abs(history.tension[i][j]) > std::abs(p))
            p = history.tension[i][j];
        return p;
      }
    };

    using Parameters::to_string;

    /** the mean and the largest of the stitch sites' gaps @p g [mm] */
    std::pair<double, double>
    mean_and_widest(const std::vector<double> &g)
    {
      double mean = 0;
      for (const double x : g)
        mean += x / g.size();
      return {1e3 * mean, 1e3 * *std::max_element(g.begin(), g.end())};
    }

    /** the (non-empty) profile as CSV with a units row (rank 0) */
    void
    write_profile(const std::vector<ProfilePoint> &profile,
                  const std::string               &file)
    {
      const std::size_t  dim = profile.front().first.size();
      std::ostringstream f;
      const char        *names[] = {"x", "y", "z"};
      for (unsigned int d = 0; d < dim; ++d)
        f << names[d] << ',';
      f << "u_n\n";
      for (unsigned int d = 0; d <= dim; ++d)
        f << (d > 0 ? "," : "") << 'm';
      f << '\n' << std::setprecision(10);
      for (const auto &[x, un] : profile)
        {
          for (const double c : x)
            f << c << ',';
          f << un << '\n';
        }
      write_report(file, f.str());
    }

    void
    run_angle(const Parameters::AllParameters &p,
              ParameterHandler                &prm,
              const std::string               &folder,
              AngleRun                        &run)
    {
      const auto &study = p.orientation_study;
      RunRequest  request;
      request.sample           = true;
      request.exclusion_radius = study.exclusion_radius;
      request.profile_surface  = study.skin_surface;
      request.profile_normal   = p.material.fibre_plane_normal;
      const RunResult result   = run_scene(p, prm, request);
      run.failure              = result.failure;
      run.history              = result.history;
      if (!result.samples.empty())
        run.final_state = result.samples.back();
      // a converged run's profile (a failed run's would not be of an
      // equilibrium)
      if (!result.profile.empty())
        {
          write_profile(result.profile, folder + "/surface_profile.csv");
          for (const auto &[x, un] : result.profile)
            {
              run.un_max =
                std::isnan(run.un_max) ? un : std::max(run.un_max, un);
              run.un_min =
                std::isnan(run.un_min) ? un : std::min(run.un_min, un);
            }
        }
      if (!run.failure.empty() &&
          dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
        std::cerr << "Solve failed (angle " << to_string(run.angle)
                  << "): " << run.failure << std::endl;
    }
    /** The study's report as text and as CSV. */
    std::pair<std::string, std::string>
    report(const Parameters::AllParameters &parameters,
           const std::vector<AngleRun>     &runs)
    {
      const auto        &study       = parameters.orientation_study;
      const unsigned int loading     = parameters.scene.load_increments;
      const bool         two_d       = parameters.geometry.dimension == 2;
      const char        *force       = two_d ? "N/m" : "N";
      const char        *energy_unit = two_d ? "J/m" : "J";
      const auto        &m           = parameters.material;
      std::ostringstream out;
      out << "Wound-orientation study: " << runs.size()
          << " angles of the fibres to the wound's long axis (at "
          << to_string(study.wound_axis) << " degrees in the plane normal to ("
          << m.fibre_plane_normal << ")); families at the angle";
      for (const double a : m.fibre_angles)
        out << (a < 0 ? " - " : " + ") << to_string(std::abs(a));
      out << " degrees; k1 = " << to_string(m.fibre_k1)
          << " Pa, k2 = " << to_string(m.fibre_k2) << ", dispersion "
          << to_string(m.fibre_dispersion) << std::endl;
      out << "Stress: the largest first principal Cauchy stress farther than "
          << to_string(1e3 * study.exclusion_radius)
          << " mm from the apex and the tied sites."
          << (study.skin_surface.empty() ?
                std::string() :
                " Surface: the largest and smallest displacement u_n of '" +
                  study.skin_surface + "' along the plane's normal.")
          << std::endl;
      // the gap before any load is the same at every angle
      for (const AngleRun &run : runs)
        if (loading > 0 && !run.history.gap.empty())
          {
            const auto [mean, widest] =
              mean_and_widest(run.history.gap.front());
            out << "Gape: the stitch sites' mean and widest gap at the end of "
                   "the loading phase (before it: "
                << std::setprecision(6) << mean << " and " << widest << " mm)."
                << std::endl;
            break;
          }
      std::vector<std::string> head = {"angle [deg]",
                                       std::string("final sum [") + force + "]",
                                       std::string("largest peak [") + force +
                                         "]",
                                       std::string("energy [") + energy_unit +
                                         "]",
                                       "stress [Pa]"};
      // the error bars of 'Error estimate/Stitch forces'
      const bool estimated = parameters.error_estimate.stitch_forces;
      if (estimated)
        head.insert(head.begin() + 2,
                    std::string("estimated error [") + force + "]");
      if (!study.skin_surface.empty())
        {
          head.push_back("surface max u_n [mm]");
          head.push_back("min u_n [mm]");
        }
      if (loading > 0)
        {
          head.push_back("gape mean [mm]");
          head.push_back("gape max [mm]");
        }
      std::ostringstream csv;
      csv << "angle,tension_sum" << (estimated ? ",tension_sum_error" : "")
          << ",peak_max,energy,max_principal_stress";
      if (!study.skin_surface.empty())
        csv << ",surface_un_max,surface_un_min";
      if (loading > 0)
        csv << ",gape_mean,gape_max";
      if (!runs.empty())
        for (const unsigned int k : runs.front().history.sites)
          csv << ",final_" << k << ",peak_" << k
              << (estimated ? ",error_" + std::to_string(k) : "");
      csv << '\n' << std::setprecision(10);
      for (const std::string &h : head)
        out << std::setw(std::max<std::size_t>(h.size(), 12) + 2) << h;
      out << std::endl;

      for (const AngleRun &run : runs)
        {
          const auto &h = run.history;
          out << std::setw(13) << to_string(run.angle);
          if (!run.failure.empty())
            {
              out << "  FAILED: " << run.failure << std::endl;
              continue;
            }
          double largest_peak = 0;
          for (unsigned int j = 0; j < h.sites.size(); ++j)
            if (std::abs(run.peak(j)) > std::abs(largest_peak))
              largest_peak = run.peak(j);
          std::vector<double> row = {run.final_state.quantity("tension_sum"),
                                     largest_peak,
                                     run.final_state.quantity("energy"),
                                     run.final_state.quantity(
                                       "max_principal_stress")};
          if (estimated)
            row.insert(row.begin() + 1,
                       run.final_state.estimated_error("tension_sum"));
          if (!study.skin_surface.empty())
            {
              row.push_back(1e3 * run.un_max);
              row.push_back(1e3 * run.un_min);
            }
          if (loading > 0 && h.gap.size() > loading)
            {
              const auto [mean, widest] = mean_and_widest(h.gap[loading]);
              row.push_back(mean);
              row.push_back(widest);
            }
          csv << to_string(run.angle);
          for (unsigned int c = 0; c < row.size(); ++c)
            {
              out << std::setw(std::max<std::size_t>(head[c + 1].size(), 12) +
                               2)
                  << std::setprecision(6) << row[c];
              csv << ',' << row[c];
            }
          for (unsigned int j = 0; j < h.sites.size(); ++j)
            {
              csv << ',' << h.tension.back()[j] << ',' << run.peak(j);
              if (estimated)
                csv << ','
                    << run.final_state.estimated_error(
                         "tension_" + std::to_string(h.sites[j]));
            }
          csv << '\n';
          out << std::endl;
        }

      // per stitch
      enum Table
      {
        final,
        estimated_error,
        peak
      };
      std::vector<Table> tables = {final, peak};
      if (estimated)
        tables.insert(tables.begin() + 1, estimated_error);
      if (!runs.empty())
        for (const Table table : tables)
          {
            out << (table == final           ? "Final tension" :
                    table == estimated_error ? "Estimated error of the "
                                               "final tension" :
                                               "Peak tension")
                << " per stitch [" << force << "]"
                << (table == peak ? " (largest magnitude while tied)" : "")
                << ":" << std::endl
                << std::setw(13) << "angle [deg]";
            for (const unsigned int k : runs.front().history.sites)
              out << std::setw(12) << k;
            out << std::endl;
            for (const AngleRun &run : runs)
              if (run.failure.empty())
                {
                  out << std::setw(13) << to_string(run.angle);
                  for (unsigned int j = 0; j < run.history.sites.size(); ++j)
                    out << std::setw(12) << std::setprecision(6)
                        << (table == final ?
                              run.history.tension.back()[j] :
                            table == peak ?
                              run.peak(j) :
                              run.final_state.estimated_error(
                                "tension_" +
                                std::to_string(run.history.sites[j])));
                  out << std::endl;
                }
          }

      // the spread across the angles
      const AngleRun *low = nullptr, *high = nullptr;
      for (const AngleRun &run : runs)
        if (run.failure.empty())
          {
            const double s = run.final_state.quantity("tension_sum");
            if (low == nullptr || s < low->final_state.quantity("tension_sum"))
              low = &run;
            if (high == nullptr ||
                s > high->final_state.quantity("tension_sum"))
              high = &run;
          }
      if (low != nullptr && runs.size() > 1)
        {
          const double a = low->final_state.quantity("tension_sum");
          const double b = high->final_state.quantity("tension_sum");
          if (b - a <= 1e-6 * std::abs(b))
            out << "The final stitch-force sum is the same at every angle "
                   "(within 1e-6, solver tolerance)."
                << std::endl;
          else
            out << "The final stitch-force sum is lowest at "
                << to_string(low->angle) << " degrees (" << std::setprecision(6)
                << a << ' ' << force << ") and highest at "
                << to_string(high->angle) << " degrees (" << b << ' ' << force
                << "), " << std::setprecision(4) << b / a << " times as much."
                << std::endl;
        }

      return {out.str(), csv.str()};
    }
  } // namespace

  void
  run_orientation_study(const Parameters::AllParameters &parameters,
                        ParameterHandler                &prm)
  {
    namespace fs                      = std::filesystem;
    const auto       &study           = parameters.orientation_study;
    const std::string study_directory = parameters.output.run_directory();
    // a file scene's mesh must name the skin surface: refused before
    // anything is written
    if (parameters.mesh.generator == Parameters::MeshGenerator::file)
      {
        if (parameters.geometry.dimension == 2)
          {
            Triangulation<2> coarse;
            make_coarse_mesh(parameters, coarse);
          }
        else
          {
            Triangulation<3> coarse;
            make_coarse_mesh(parameters, coarse);
          }
      }
    prepare_run_directory(study_directory);

    std::vector<AngleRun> runs;
    for (const double angle : study.angles)
      {
        AngleRun run;
        run.angle = angle;
        std::string families;
        for (const double a : parameters.material.fibre_angles)
          // in [-180, 180], as 'Fibre angles' takes them
          families +=
            (families.empty() ? "" : ", ") +
            to_string(std::remainder(study.wound_axis + angle + a, 360.));
        Parameters::set_entry(prm, "Material", "Fibre angles", families);
        Parameters::set_entry(prm, "Output", "Directory", study_directory);
        // angle_30, angle_-15, angle_22.5
        Parameters::set_entry(prm,
                              "Output",
                              "Run name",
                              "angle_" + to_string(angle));
        Parameters::set_entry(prm, "Orientation study", "Angles", "");
        const Parameters::AllParameters p =
          Parameters::parse(prm, parameters.input_directory);

        if (parameters.output.verbosity != Parameters::Verbosity::quiet)
          std::cout << "=== Orientation study: fibres at " << to_string(angle)
                    << " degrees to the wound's long axis (families at "
                    << families << " degrees)" << std::endl;
        run_angle(p, prm, p.output.run_directory(), run);
        runs.push_back(run);
      }

    const auto [text, table] = report(parameters, runs);
    const fs::path report = fs::path(study_directory) / "orientation_study.txt";
    for (const auto &[file, text] :
         {std::pair{report, text},
          std::pair{fs::path(study_directory) / "orientation_study.csv",
                    table}})
      write_report(file.string(), text);
    if (parameters.output.verbosity != Parameters::Verbosity::quiet)
      std::cout << text
                << (parameters.output.test_mode ?
                      std::string() :
                      "Written to " + report.string() + "\n");
    const bool all_converged =
      std::all_of(runs.begin(), runs.end(), [](const AngleRun &r) {
        return r.failure.empty();
      });
    if (!all_converged)
      throw SolveFailure("the orientation study has angles whose runs "
                         "failed (see above); the report lists them");
  }
} // namespace Suture
