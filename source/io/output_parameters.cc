
#include <deal.II/base/utilities.h>

#include <suture/input/parameter_checks.h>
#include <suture/io/output_parameters.h>

#include <cmath>
#include <filesystem>

namespace Suture
{
  using namespace dealii;

  namespace Parameters
  {
    std::string
    Output::run_directory() const
    {
      return (std::filesystem::path(directory) / run_name).string();
    }

    void
    Output::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Output");
      {
        prm.declare_entry("Directory",
                          "output",
                          Patterns::DirectoryName(),
                          "Folder for all runs, relative to the working "
                          "directory; results go to <Directory>/<Run name>/.");
        prm.declare_entry("Run name",
                          "v_wound",
                          Patterns::Anything(),
                          "Name of this run's folder; letters, digits, '_', "
                          "'-' and '.' only.");
        prm.declare_entry("Verbosity",
                          "normal",
                          Patterns::Selection("quiet|normal|verbose"),
                          "'quiet': warnings and errors only; 'normal': the "
                          "scene, a progress line per increment and the "
                          "final summary; 'verbose': also every Newton "
                          "iteration and the mesh details. The warnings "
                          "(flanks crossing, stitches pushing, a law "
                          "outside its range) reach stdout at every level.");
        prm.declare_entry("Test mode",
                          "false",
                          Patterns::Bool(),
                          "Print only deterministic quantities (no timings, "
                          "no paths), for the test suite.");
        prm.declare_entry("Write VTU",
                          "true",
                          Patterns::Bool(),
                          "Write one .vtu per increment and the .pvd record.");
        prm.declare_entry("Checkpoint every",
                          "0",
                          Patterns::Integer(0),
                          "Write the run's state to <run folder>/checkpoint "
                          "after every k-th increment and after the last "
                          "(0: never). 'suture --restart <file.prm>' resumes "
                          "a stopped or killed run from it: the table and "
                          "the VTU series go on from the checkpointed "
                          "increment, and the result is the uninterrupted "
                          "run's. The checkpoint holds the (adaptively "
                          "refined) p4est mesh and resumes on any number "
                          "of MPI ranks.");
        prm.declare_entry("Probe points",
                          "",
                          Patterns::Anything(),
                          "Reference points whose displacement the run "
                          "reports after every increment, as 'x, y; x, y' "
                          "('x, y, z' in 3D) [m]: columns probe_k_ux, "
                          "probe_k_uy (probe_k_uz) of the table, k = 1, 2, "
                          "..., and a line each in the summary. A point "
                          "outside the mesh is refused.");
      }
      prm.leave_subsection();
    }

    void
    Output::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Output");
      {
        directory           = prm.get("Directory");
        run_name            = prm.get("Run name");
        const std::string v = prm.get("Verbosity");
        verbosity           = v == "quiet"  ? Verbosity::quiet :
                              v == "normal" ? Verbosity::normal :
                                              Verbosity::verbose;
        test_mode           = prm.get_bool("Test mode");
        write_vtu           = prm.get_bool("Write VTU");
        checkpoint_every    = prm.get_integer("Checkpoint every");
        probe_points.clear();
        const std::string points = prm.get("Probe points");
        for (const std::string &item :
             Utilities::split_string_list(points, ';'))
          {
            const std::vector<std::string> xyz =
              Utilities::split_string_list(item, ',');
            std::array<double, 3> p{{0, 0, 0}};
            try
              {
                if (xyz.size() < 2 || xyz.size() > 3)
                  throw std::invalid_argument(item);
                for (unsigned int d = 0; d < xyz.size(); ++d)
                  p[d] = Utilities::string_to_double(xyz[d]);
              }
            catch (...)
              {
                reject("Output",
                       "Probe points",
                       "'" + points + "'",
                       "'" + item + "' is not a point 'x, y' or 'x, y, z' [m]");
              }
            probe_points.push_back(p);
          }
      }
      prm.leave_subsection();
    }

    void
    Output::validate(const unsigned int dimension) const
    {
      if (probe_points.size() > 100)
        reject("Output",
               "Probe points",
               to_string(probe_points.size()) + " points",
               "at most 100 points");
      for (const auto &p : probe_points)
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]) ||
            !std::isfinite(p[2]) || (dimension == 2 && p[2] != 0))
          reject("Output",
                 "Probe points",
                 "'" + to_string(p[0]) + ", " + to_string(p[1]) + ", " +
                   to_string(p[2]) + "'",
                 "a point needs finite coordinates, and a 2D scene's points "
                 "have two");
      if (run_name == "." || run_name == "..")
        reject("Output",
               "Run name",
               "'" + run_name + "'",
               "'" + run_name +
                 "' is the output folder itself or its parent, not a run "
                 "folder of its own; give the run a name such as v_wound");
      if (run_name.empty() || run_name.size() > 255 ||
          run_name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                     "abcdefghijklmnopqrstuvwxyz"
                                     "0123456789_.-") != std::string::npos)
        reject("Output",
               "Run name",
               "'" + run_name + "'",
               "use letters, digits, '_', '-' and '.' only (at most 255)");
      if (directory.empty())
        reject("Output", "Directory", "''", "must not be empty");
    }
  } // namespace Parameters
} // namespace Suture
