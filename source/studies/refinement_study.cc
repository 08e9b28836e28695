#include <suture/driver/run_scene.h>
#include <suture/input/parameters.h>
#include <suture/io/output.h>
#include <suture/solver/newton.h>
#include <suture/studies/extrapolation.h>
#include <suture/studies/refinement_study.h>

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
    using Parameters::Discretisation;
    using Parameters::StudyRefinement;

    /** One converged state of the study: a level or an adaptive cycle. */
    struct StudyRow
    {
      const Discretisation *discretisation;
      unsigned int          level;
      StudySample           sample;
      /** relative error of every quantity against the reference */
      std::vector<double> error;
    };

    struct FailedRun
    {
      std::string  label;
      unsigned int level;
      std::string  message;
    };

    std::string
    run_one(const Parameters::AllParameters &p,
            ParameterHandler                &prm,
            std::vector<StudySample>        &samples)
    {
      RunRequest request;
      request.sample           = true;
      request.surface_x        = p.refinement_study.surface_points;
      request.exclusion_radius = p.refinement_study.exclusion_radius;
      RunResult result         = run_scene(p, prm, request);
      samples                  = std::move(result.samples);
      return result.failure;
    }

    /** Set the entries of one run in @p prm; returns its parameters. */
    Parameters::AllParameters
    set_run(const Discretisation            &d,
            const unsigned int               level,
            const std::string               &directory,
            const std::string               &name,
            const Parameters::AllParameters &study,
            ParameterHandler                &prm)
    {
      const bool adaptive = d.refinement == StudyRefinement::adaptive;
      const auto set =
        [&](const char *section, const char *entry, const std::string &v) {
          Parameters::set_entry(prm, section, entry, v);
        };
      set("Finite element", "Polynomial degree", std::to_string(d.degree));
      set("Finite element", "Quadrature order", "0");
      set("Mesh", "Global refinements", std::to_string(level));
      set("Adaptivity", "Refinement", adaptive ? "final_state" : "none");
      set("Adaptivity", "Cycles", std::to_string(adaptive ? d.cycles : 1));
      // the goal of a goal-oriented indicator steers the adaptive runs; a
      // uniform run has none
      const unsigned int goal = study.adaptivity.goal_stitch;
      set("Adaptivity",
          "Goal",
          adaptive && goal != 0 ? "stitch " + std::to_string(goal) : "sum");
      // the study's reference is the limit of its runs: their estimates
      // stay one degree up unless extrapolation is asked for ('auto'
      // would add a space two degrees up to every run, 9 times the DoFs
      // of a Q1 run)
      if (study.error_estimate.extrapolation ==
          Parameters::ErrorEstimate::InDegree::automatic)
        set("Error estimate", "Extrapolation in degree", "false");
      set("Output", "Directory", directory);
      set("Output", "Run name", name);
      set("Refinement study", "Discretisations", "");
      return Parameters::parse(prm, study.input_directory);
    }

    std::string
    describe(const Discretisation &d)
    {
      std::ostringstream s;
      s << "Q" << d.degree << ' '
        << (d.refinement == StudyRefinement::uniform ? "uniform" : "adaptive");
      return s.str();
    }

    /** Every discretisation's levels in turn (a failed level ends its
     * discretisation). */
    void
    run_all(const Parameters::AllParameters &parameters,
            ParameterHandler                &prm,
            const std::string               &study_directory,
            std::vector<StudyRow>           &rows,
            std::vector<FailedRun>          &failed)
    {
      const auto &rs = parameters.refinement_study;
      const bool  quiet =
        parameters.output.verbosity == Parameters::Verbosity::quiet;
      for (const Discretisation &d : rs.discretisations)
        for (unsigned int level = d.first_level; level <= d.last_level; ++level)
          {
            const std::string name = d.label() + "_" + std::to_string(level);
            const Parameters::AllParameters p =
              set_run(d, level, study_directory, name, parameters, prm);
            if (!quiet)
              std::cout << "=== Refinement study: " << describe(d) << ", level "
                        << level
                        << (d.cycles > 0 ?
                              ", " + std::to_string(d.cycles) + " cycles" :
                              std::string())
                        << std::endl;
            std::vector<StudySample> samples;
            const std::string        failure = run_one(p, prm, samples);
            for (const StudySample &s : samples)
              rows.push_back({&d, level, s, {}});
            if (!failure.empty())
              {
                failed.push_back({d.label(), level, failure});
                std::cerr << "Solve failed (" << name << "): " << failure
                          << std::endl;
                break; // finer levels of this discretisation are skipped
              }
          }
    }

    /** The study's reference: the quantities extrapolated from the finest
     * levels of the reference discretisation (or its finest run, with
     * fewer than three levels), and every row's error against it. */
    struct Reference
    {
      unsigned int                  ref_degree = 0;
      std::vector<const StudyRow *> ref_rows;
      std::vector<std::string>      names;
      std::vector<Extrapolation>    reference;
      bool                          extrapolated = false;
      /** index of the stitch-force sum in names (names.size(): none) */
      long sum_index = 0;
    };

    Reference
    make_reference(const Parameters::RefinementStudy &rs,
                   std::vector<StudyRow>             &rows)
    {
      Reference                      result;
      unsigned int                  &ref_degree = result.ref_degree;
      std::vector<const StudyRow *> &ref_rows   = result.ref_rows;
      std::vector<std::string>      &names      = result.names;
      // ---- the reference: extrapolated from the reference discretisation
      ref_degree = rs.reference_degree;
      if (ref_degree == 0)
        for (const Discretisation &d : rs.discretisations)
          if (d.refinement == StudyRefinement::uniform)
            ref_degree = std::max(ref_degree, d.degree);
      for (const StudyRow &r : rows)
        if (r.discretisation->refinement == StudyRefinement::uniform &&
            r.discretisation->degree == ref_degree &&
            (ref_rows.empty() || r.level > ref_rows.back()->level))
          ref_rows.push_back(&r);
      if (ref_rows.size() > rs.richardson_levels)
        ref_rows.erase(ref_rows.begin(), ref_rows.end() - rs.richardson_levels);

      if (!rows.empty())
        for (const auto &[n, v] : rows.front().sample.quantities)
          names.push_back(n);
      std::vector<Extrapolation> &reference = result.reference;
      reference.resize(names.size());
      result.extrapolated = ref_rows.size() >= 3;
      if (result.extrapolated)
        for (unsigned int i = 0; i < names.size(); ++i)
          {
            std::vector<double> h, q;
            for (const StudyRow *r : ref_rows)
              {
                h.push_back(std::pow(0.5, r->level));
                q.push_back(r->sample.quantity(names[i]));
              }
            reference[i] = richardson_extrapolation(h, q);
          }
      else
        for (unsigned int i = 0; i < names.size(); ++i)
          if (!ref_rows.empty())
            reference[i].value = ref_rows.back()->sample.quantity(names[i]);
      for (StudyRow &r : rows)
        for (unsigned int i = 0; i < names.size(); ++i)
          {
            const double q     = r.sample.quantity(names[i]),
                         q_ref = reference[i].value;
            r.error.push_back(
              q_ref != 0 ? std::abs(q - q_ref) / std::abs(q_ref) : std::abs(q));
          }
      result.sum_index =
        std::find(names.begin(), names.end(), "tension_sum") - names.begin();

      return result;
    }

    /** The reference's lines of the report. */
    void
    report_reference(std::ostream                    &out,
                     const Reference                 &ref,
                     const Parameters::AllParameters &parameters)
    {
      const auto &ref_degree   = ref.ref_degree;
      const auto &ref_rows     = ref.ref_rows;
      const auto &names        = ref.names;
      const auto &reference    = ref.reference;
      const auto &extrapolated = ref.extrapolated;
      const char *force_unit = parameters.geometry.dimension == 2 ? "N/m" : "N";
      if (extrapolated)
        {
          out << "Reference: Richardson extrapolation Q(h) = Q* + C h^p from Q"
              << ref_degree << " uniform levels";
          for (const StudyRow *r : ref_rows)
            out << ' ' << r->level;
          out << " (h = 2^-level; uncertainty: 1.25 |Q_finest - Q*|, Roache's "
                 "grid convergence index)"
              << std::endl;
        }
      else
        {
          out << "Reference: NOT extrapolated: Q" << ref_degree
              << " uniform converged on " << ref_rows.size()
              << " levels, fewer than the 3 an extrapolation needs; the "
                 "errors below are against its finest run."
              << std::endl;
        }
      out << "  quantity                    Q*            uncertainty  order  "
             "note"
          << std::endl;
      for (unsigned int i = 0; i < names.size(); ++i)
        {
          const Extrapolation &e = reference[i];
          out << "  " << std::left << std::setw(24) << names[i] << std::right
              << std::setw(14) << std::setprecision(7) << e.value << "  "
              << std::setw(11) << std::setprecision(2) << e.uncertainty << "  "
              << std::setw(5) << std::setprecision(3)
              << (e.converged && extrapolated ? e.order : 0.0) << "  "
              << (extrapolated && !e.converged ? "NOT CONVERGING: " : "")
              << e.note << std::endl;
        }
      out << "  (tensions in " << force_unit << ", energy in "
          << (parameters.geometry.dimension == 2 ? "J/m" : "J")
          << ", displacements in m, stress in Pa)" << std::endl;
    }

    /** The converged runs and the failed ones, in the report. */
    void
    report_runs(std::ostream                 &out,
                const std::vector<StudyRow>  &rows,
                const std::vector<FailedRun> &failed,
                const Reference              &ref,
                const bool                    test_mode)
    {
      const auto &names     = ref.names;
      const long  sum_index = ref.sum_index;
      // ---- the runs, in the report
      out << "Runs (error: relative, of the stitch-force sum";
      if (!test_mode)
        out << "; times: wall clock so far, s";
      // the program's own estimate of the sum's error, if it made one:
      // relative and signed (Q - Q_h) / Q*, and its effectivity against the
      // reference
      const bool estimated = !rows.empty() &&
                             !rows.front().sample.estimated_errors.empty() &&
                             sum_index < long(names.size());
      out << (estimated ? "; estimated: the program's own estimate of the "
                          "sum's error, relative and signed, and its "
                          "effectivity against the reference" :
                          "")
          << "):" << std::endl
          << "  discretisation  level cycle   cells     DoFs  newton  "
             "tension_sum      error";
      if (estimated)
        out << "  estimated  effectivity";
      if (!test_mode)
        out << "     wall  assembly     solve    output";
      out << std::endl;
      for (const StudyRow &r : rows)
        {
          const StudySample &s = r.sample;
          out << "  " << std::left << std::setw(14) << r.discretisation->label()
              << std::right << std::setw(7) << r.level << std::setw(6)
              << s.cycle << std::setw(8) << s.cells << std::setw(9) << s.dofs
              << std::setw(8) << s.newton_iterations << std::setw(13)
              << std::setprecision(7) << r.sample.quantity("tension_sum")
              << std::setw(11) << std::setprecision(3)
              << (sum_index < long(names.size()) ? r.error[sum_index] : 0.0);
          if (estimated)
            {
              const double q_ref = ref.reference[sum_index].value,
                           q     = s.quantity("tension_sum"),
                           eta   = s.estimated_error("tension_sum");
              out << std::setw(11) << std::setprecision(3)
                  << (q_ref != 0 ? eta / std::abs(q_ref) : eta) << std::setw(13)
                  << std::setprecision(3)
                  << (q_ref != q ? eta / (q_ref - q) : 0.0);
            }
          if (!test_mode)
            out << std::fixed << std::setprecision(2) << std::setw(9)
                << s.wall_time << std::setw(10) << s.assembly_time
                << std::setw(10) << s.solve_time << std::setw(10)
                << s.output_time << std::defaultfloat;
          out << std::endl;
        }
      for (const FailedRun &f : failed)
        out << "  " << std::left << std::setw(14) << f.label << std::right
            << std::setw(7) << f.level
            << "  FAILED (finer levels skipped): " << f.message << std::endl;

      // ---- the finest level at which every stitch closed, per
      // discretisation that failed
      for (const FailedRun &f : failed)
        {
          int finest = -1, cycles = -1;
          for (const StudyRow &r : rows)
            if (r.discretisation->label() == f.label)
              {
                finest = std::max(finest, int(r.level));
                cycles = std::max(cycles, int(r.sample.cycle));
              }
          if (f.label.find("adaptive") != std::string::npos)
            {
              out << f.label << ": ";
              if (cycles >= 0)
                out << "converged through cycle " << cycles << "; cycle "
                    << cycles + 1 << " failed." << std::endl;
              else
                out << "the first solve failed." << std::endl;
              continue;
            }
          out << f.label << ": closes every stitch up to level ";
          if (finest >= 0)
            out << finest;
          else
            out << "none";
          out << "; level " << f.level << " fails." << std::endl;
        }
    }

    /** The cheapest run of each discretisation per error tolerance. */
    void
    report_tolerances(std::ostream                      &out,
                      const Parameters::RefinementStudy &rs,
                      const std::vector<StudyRow>       &rows,
                      const Reference                   &ref,
                      const bool                         test_mode)
    {
      const auto &names        = ref.names;
      const auto &reference    = ref.reference;
      const auto &extrapolated = ref.extrapolated;
      const auto &sum_index    = ref.sum_index;
      // ---- the cheapest run per tolerance
      if (sum_index >= long(names.size()))
        return;
      for (const double tol : rs.tolerances)
        {
          out << "To reach " << 100 * tol << "% error in the stitch-force sum";
          const double ref_uncertainty =
            reference[sum_index].value != 0 ?
              reference[sum_index].uncertainty /
                std::abs(reference[sum_index].value) :
              0;
          if (ref_uncertainty > tol)
            out << " (NOT resolved: the reference itself is uncertain by "
                << std::setprecision(2) << 100 * ref_uncertainty << "%)";
          if (extrapolated && !reference[sum_index].converged)
            {
              out << ": not assessable, the sum has no mesh limit in this "
                     "study (see the reference above)."
                  << std::endl;
              continue;
            }
          out << ":" << std::endl;
          const StudyRow *fastest = nullptr, *smallest = nullptr;
          for (const Discretisation &d : rs.discretisations)
            {
              const StudyRow *first = nullptr;
              for (const StudyRow &r : rows)
                if (r.discretisation == &d && r.error[sum_index] <= tol)
                  {
                    first = &r;
                    break;
                  }
              out << "  " << std::left << std::setw(14) << d.label()
                  << std::right;
              if (!first)
                {
                  out << "  not reached" << std::endl;
                  continue;
                }
              out << "  level " << first->level << " cycle "
                  << first->sample.cycle << ": " << first->sample.dofs
                  << " DoFs";
              if (!test_mode)
                out << ", " << std::setprecision(3) << first->sample.wall_time
                    << " s";
              out << std::endl;
              if (!fastest ||
                  first->sample.wall_time < fastest->sample.wall_time)
                fastest = first;
              if (!smallest || first->sample.dofs < smallest->sample.dofs)
                smallest = first;
            }
          if (smallest)
            out << "  fewest DoFs: " << smallest->discretisation->label()
                << std::endl;
          if (fastest && !test_mode)
            out << "  fastest: " << fastest->discretisation->label()
                << std::endl;
        }
    }

    /** refinement_study.csv (every row) and reference.csv; returns the
     * first's path. */
    std::filesystem::path
    write_tables(const std::string           &study_directory,
                 const std::vector<StudyRow> &rows,
                 const Reference             &ref)
    {
      namespace fs                = std::filesystem;
      const auto    &names        = ref.names;
      const auto    &reference    = ref.reference;
      const auto    &extrapolated = ref.extrapolated;
      const fs::path csv = fs::path(study_directory) / "refinement_study.csv";
      {
        std::ostringstream f;
        f << "discretisation,degree,refinement,level,cycle,cells,dofs,"
             "newton_iterations,wall_time,assembly_time,solve_time,output_time";
        for (const std::string &n : names)
          f << ',' << n;
        for (const std::string &n : names)
          f << ",error_" << n;
        const bool estimated =
          !rows.empty() && !rows.front().sample.estimated_errors.empty();
        if (estimated)
          for (const auto &[n, v] : rows.front().sample.estimated_errors)
            f << ",estimated_error_" << n;
        f << std::endl << std::setprecision(12);
        for (const StudyRow &r : rows)
          {
            const StudySample &s = r.sample;
            f << r.discretisation->label() << ',' << r.discretisation->degree
              << ','
              << (r.discretisation->refinement == StudyRefinement::uniform ?
                    "uniform" :
                    "adaptive")
              << ',' << r.level << ',' << s.cycle << ',' << s.cells << ','
              << s.dofs << ',' << s.newton_iterations << ',' << s.wall_time
              << ',' << s.assembly_time << ',' << s.solve_time << ','
              << s.output_time;
            for (const auto &[n, v] : s.quantities)
              f << ',' << v;
            for (const double e : r.error)
              f << ',' << e;
            if (estimated)
              for (const auto &[n, v] : s.estimated_errors)
                f << ',' << v;
            f << std::endl;
          }
        write_report(csv.string(), f.str());
      }
      {
        std::ostringstream f;
        f << "quantity,value,uncertainty,order,converged" << std::endl
          << std::setprecision(12);
        for (unsigned int i = 0; i < names.size(); ++i)
          f << names[i] << ',' << reference[i].value << ','
            << reference[i].uncertainty << ',' << reference[i].order << ','
            << (extrapolated && reference[i].converged ? 1 : 0) << std::endl;
        write_report((fs::path(study_directory) / "reference.csv").string(),
                     f.str());
      }
      return csv;
    }
  } // namespace

  void
  run_refinement_study(const Parameters::AllParameters &parameters,
                       ParameterHandler                &prm)
  {
    namespace fs          = std::filesystem;
    const auto &rs        = parameters.refinement_study;
    const bool  test_mode = parameters.output.test_mode;
    const bool  quiet =
      parameters.output.verbosity == Parameters::Verbosity::quiet;
    const std::string study_directory = parameters.output.run_directory();
    prepare_run_directory(study_directory);
    std::ostringstream warnings;
    if (parameters.stitches.bite_width == 0)
      warnings << "Warning: this is a refinement study of node-pair stitches "
                  "('Stitches/Bite width = 0'). A tie of single node pairs "
                  "is a point load, whose force has no mesh limit in 2D "
                  "(the elastic field of a point force is singular): the "
                  "stitch forces keep changing under refinement and their "
                  "'errors' below measure nothing. Give the stitches a bite "
                  "width > 0 for forces that converge."
               << std::endl;
    if (!quiet)
      std::cout << warnings.str();

    // ---- the runs
    std::vector<StudyRow>  rows;
    std::vector<FailedRun> failed;
    run_all(parameters, prm, study_directory, rows, failed);

    const Reference    ref = make_reference(rs, rows);
    std::ostringstream out;
    out << "Refinement study: " << rows.size() << " converged runs of "
        << rs.discretisations.size() << " discretisations, "
        << parameters.stitches.sequence().size() << " stitches, law "
        << create_material<2>(parameters.material)->name() << ", bite "
        << parameters.stitches.bite_width * 1e3 << " mm" << std::endl
        << warnings.str();

    report_reference(out, ref, parameters);
    report_runs(out, rows, failed, ref, test_mode);
    report_tolerances(out, rs, rows, ref, test_mode);
    const fs::path csv    = write_tables(study_directory, rows, ref);
    const fs::path report = fs::path(study_directory) / "refinement_study.txt";
    write_report(report.string(), out.str());
    if (!quiet)
      std::cout << out.str()
                << (test_mode ? std::string() :
                                "Written to " + csv.string() + " and " +
                                  report.string() + "\n");
    if (!failed.empty())
      throw SolveFailure("the refinement study has runs that failed (see "
                         "above); the report lists them and the finest level "
                         "that converged");
  }
} // namespace Suture
