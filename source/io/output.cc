#include <deal.II/base/data_out_base.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>
#include <deal.II/distributed/tria_base.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/numerics/data_out.h>

#include <suture/io/output.h>
#include <suture/solver/newton.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace Suture
{
  using namespace dealii;

  bool
  writing_rank()
  {
    return Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  }

  void
  write_resolved_parameters(const ParameterHandler &prm,
                            const std::string      &directory)
  {
    if (!writing_rank())
      return;
    std::ostringstream out;
    out << "# Resolved parameters of this run: every entry with the value "
           "used.\n";
    prm.print_parameters(out, ParameterHandler::Text);
    write_run_file(
      (std::filesystem::path(directory) / "parameters.prm").string(),
      out.str());
  }

  std::string
  memory_summary(const MPI_Comm comm, const std::size_t n_dofs)
  {
    Utilities::System::MemoryStats stats;
    Utilities::System::get_memory_stats(stats);
    const double       mb    = Utilities::MPI::sum(stats.VmHWM / 1024.0, comm);
    const unsigned int ranks = Utilities::MPI::n_mpi_processes(comm);
    std::ostringstream out;
    out << "Memory: peak " << std::setprecision(4) << mb << " MB over " << ranks
        << (ranks == 1 ? " rank (" : " ranks (") << std::setprecision(3)
        << mb * 1048576.0 / n_dofs << " bytes per DoF)";
    return out.str();
  }

  namespace
  {
    /**
     * DataOut whose 2D "cauchy_stress" is written as the full 3x3 tensor,
     * sigma_zz (the "cauchy_stress_zz" field) included: deal.II's writer
     * pads a 2D tensor with zeros, so the patches are widened by five rows
     * after build_patches() (the VTU writer writes a 9-component tensor as
     * it is).  In 3D, or without those fields, it is DataOut.
     */
    template <int dim>
    class FullTensorDataOut : public DataOut<dim>
    {
    public:
      using Range =
        std::tuple<unsigned int,
                   unsigned int,
                   std::string,
                   DataComponentInterpretation::DataComponentInterpretation>;

      void
      widen(const std::string &tensor, const std::string &zz)
      {
        const auto &source = DataOut<dim>::get_patches();
        names              = DataOut<dim>::get_dataset_names();
        ranges             = DataOut<dim>::get_nonscalar_data_ranges();
        const auto at =
          std::find_if(ranges.begin(), ranges.end(), [&](const Range &r) {
            return std::get<2>(r) == tensor;
          });
        const auto z = std::find(names.begin(), names.end(), zz);
        if (dim != 2 || at == ranges.end() || z == names.end())
          return;
        const unsigned int first = std::get<0>(*at), n_old = names.size(),
                           k_zz = z - names.begin();
        // the 2x2 rows go, the 3x3 tensor is appended: xx xy 0 / yx yy 0 /
        // 0 0 zz; the rows after the 2x2 ones move up by 4
        const auto moved = [&](const unsigned int i) {
          return i > first + 3 ? i - 4 : i;
        };
        ranges.erase(at);
        for (Range &r : ranges)
          r = Range(moved(std::get<0>(r)),
                    moved(std::get<1>(r)),
                    std::get<2>(r),
                    std::get<3>(r));
        names.erase(names.begin() + first, names.begin() + first + 4);
        const unsigned int n_kept = names.size();
        names.insert(names.end(), 9, tensor);
        ranges.emplace_back(
          n_kept,
          n_kept + 8,
          tensor,
          DataComponentInterpretation::component_is_part_of_tensor);
        const int rows[9] = {int(first),
                             int(first + 1),
                             -1,
                             int(first + 2),
                             int(first + 3),
                             -1,
                             -1,
                             -1,
                             int(k_zz)};
        patches           = source;
        for (auto &patch : patches)
          {
            Table<2, float> data(n_kept + 9, patch.data.n_cols());
            for (unsigned int j = 0; j < patch.data.n_cols(); ++j)
              {
                for (unsigned int i = 0; i < n_old; ++i)
                  if (i < first || i > first + 3)
                    data(moved(i), j) = patch.data(i, j);
                for (unsigned int c = 0; c < 9; ++c)
                  data(n_kept + c, j) =
                    rows[c] < 0 ? 0.f : patch.data(rows[c], j);
              }
            patch.data.swap(data);
          }
        widened = true;
      }

      const std::vector<typename DataOut<dim>::Patch> &
      get_patches() const override
      {
        return widened ? patches : DataOut<dim>::get_patches();
      }

    protected:
      std::vector<std::string>
      get_dataset_names() const override
      {
        return widened ? names : DataOut<dim>::get_dataset_names();
      }

      std::vector<Range>
      get_nonscalar_data_ranges() const override
      {
        return widened ? ranges : DataOut<dim>::get_nonscalar_data_ranges();
      }

    private:
      bool                                      widened = false;
      std::vector<typename DataOut<dim>::Patch> patches;
      std::vector<std::string>                  names;
      std::vector<Range>                        ranges;
    };
  } // namespace

  // --------------------------------------------------------- OutputSeries
  OutputSeries::OutputSeries(const std::string &directory,
                             const std::string &base_name)
    : directory(directory)
    , base_name(base_name)
  {}

  template <int dim, class VectorType>
  std::string
  OutputSeries::write(
    const DoFHandler<dim>                             &dof_handler,
    const VectorType                                  &displacement,
    const std::vector<const DataPostprocessor<dim> *> &derived,
    const unsigned int                                 increment,
    const double                                       time,
    const unsigned int                                 subdivisions,
    const VectorType                                  *nodal_force)
  {
    namespace fs = std::filesystem;
    // one .vtu per rank and a .pvtu on more than one rank
    const bool distributed =
      Utilities::MPI::n_mpi_processes(dof_handler.get_communicator()) > 1;
    FullTensorDataOut<dim> data_out;
    data_out.attach_dof_handler(dof_handler);
    data_out.add_data_vector(
      displacement,
      std::vector<std::string>(dim, "displacement"),
      DataOut<dim>::type_dof_data,
      std::vector<DataComponentInterpretation::DataComponentInterpretation>(
        dim, DataComponentInterpretation::component_is_part_of_vector));
    for (const DataPostprocessor<dim> *p : derived)
      data_out.add_data_vector(displacement, *p);
    if (nodal_force != nullptr)
      data_out.add_data_vector(
        *nodal_force,
        std::vector<std::string>(dim, "reaction_force"),
        DataOut<dim>::type_dof_data,
        std::vector<DataComponentInterpretation::DataComponentInterpretation>(
          dim, DataComponentInterpretation::component_is_part_of_vector));
    // distributed: the rank that owns each cell
    Vector<float> rank;
    if (distributed)
      {
        rank.reinit(dof_handler.get_triangulation().n_active_cells());
        rank = dof_handler.get_triangulation().locally_owned_subdomain();
        data_out.add_data_vector(rank, "rank");
      }
    data_out.build_patches(subdivisions);
    data_out.widen("cauchy_stress", "cauchy_stress_zz");
    // a value a VTU cannot hold (non-finite, or beyond 32-bit floats) is a
    // failed state, not a result: nothing of this increment is written
    bool finite = true;
    for (const auto &patch : data_out.get_patches())
      for (unsigned int i = 0; i < patch.data.n_rows(); ++i)
        for (unsigned int j = 0; j < patch.data.n_cols(); ++j)
          finite = finite && std::isfinite(patch.data(i, j));
    if (Utilities::MPI::min(finite ? 1 : 0, dof_handler.get_communicator()) ==
        0)
      throw SolveFailure("increment " + std::to_string(increment) + " (load " +
                         std::to_string(time) +
                         "): its output fields hold values that are not "
                         "finite or beyond 32-bit floats (3.4e38); nothing "
                         "of it was written");

    DataOutBase::VtkFlags flags;
    flags.compression_level =
      DataOutBase::VtkFlags::ZlibCompressionLevel::best_speed;
    flags.time  = time;
    flags.cycle = increment;
    data_out.set_flags(flags);

    // one .vtu per rank and the .pvtu that names them on more than one
    // rank (the names of deal.II's write_vtu_with_pvtu_record), each
    // listed in the run folder's manifest before any is written
    const MPI_Comm     comm  = dof_handler.get_communicator();
    const unsigned int ranks = Utilities::MPI::n_mpi_processes(comm);
    const std::string  stem  = base_name + (distributed ? "_" : "-") +
                             Utilities::int_to_string(increment, 4);
    const auto piece = [&](const unsigned int r) {
      return distributed ?
               stem + "." +
                 Utilities::int_to_string(r,
                                          Utilities::needed_digits(ranks - 1)) +
                 ".vtu" :
               stem + ".vtu";
    };
    const std::string name = distributed ? stem + ".pvtu" : piece(0);
    // (with the temporary names every rank writes them to first)
    if (writing_rank())
      {
        for (unsigned int r = 0; r < ranks; ++r)
          {
            record_run_file((fs::path(directory) / piece(r)).string());
            record_run_file((fs::path(directory) / piece(r)).string() + ".tmp");
          }
        record_run_file((fs::path(directory) / name).string());
      }
    if (distributed)
      MPI_Barrier(comm);
    {
      std::ostringstream vtu;
      data_out.write_vtu(vtu);
      std::string failed;
      try
        {
          write_run_file((fs::path(directory) /
                          piece(Utilities::MPI::this_mpi_process(comm)))
                           .string(),
                         vtu.str());
        }
      catch (const WriteFailure &e)
        {
          failed = e.what();
        }
      // every rank's piece is complete before the record names it; a rank
      // that could not write stops them all
      const std::vector<std::string> all =
        Utilities::MPI::all_gather(comm, failed);
      for (const std::string &why : all)
        if (!why.empty())
          throw WriteFailure(why);
    }
    if (distributed)
      {
        if (Utilities::MPI::this_mpi_process(comm) != 0)
          return name;
        std::vector<std::string> pieces;
        for (unsigned int r = 0; r < ranks; ++r)
          pieces.push_back(piece(r));
        std::ostringstream pvtu;
        data_out.write_pvtu_record(pvtu, pieces);
        write_run_file((fs::path(directory) / name).string(), pvtu.str());
      }

    // replace an earlier record of this increment (a restart) or append
    bool replaced = false;
    for (auto &r : times_and_names)
      if (r.second == name)
        {
          r.first  = time;
          replaced = true;
        }
    if (!replaced)
      times_and_names.emplace_back(time, name);

    write_pvd();
    return name;
  }

  const std::vector<std::pair<double, std::string>> &
  OutputSeries::records() const
  {
    return times_and_names;
  }

  void
  OutputSeries::write_pvd() const
  {
    std::ostringstream record;
    DataOutBase::write_pvd_record(record, times_and_names);
    write_run_file(
      (std::filesystem::path(directory) / (base_name + ".pvd")).string(),
      record.str());
  }

  void
  OutputSeries::restore(
    const std::vector<std::pair<double, std::string>> &records)
  {
    namespace fs    = std::filesystem;
    times_and_names = records;
    write_pvd();
    // a file of increment NNNN: <base>-NNNN.vtu (serial), or
    // <base>_NNNN.pvtu and its pieces <base>_NNNN.R.vtu (distributed)
    const auto increment_of = [](const std::string &name) {
      return name.substr(0, name.find('.'));
    };
    for (const auto &entry : fs::directory_iterator(directory))
      {
        const std::string name = entry.path().filename().string();
        const std::string ext  = entry.path().extension().string();
        if (name.rfind(base_name, 0) != 0 || name.size() <= base_name.size() ||
            (name[base_name.size()] != '-' && name[base_name.size()] != '_') ||
            (ext != ".vtu" && ext != ".pvtu"))
          continue;
        if (std::none_of(records.begin(), records.end(), [&](const auto &r) {
              return increment_of(r.second) == increment_of(name);
            }))
          remove_run_file(entry.path().string());
      }
  }

  // ------------------------------------------------------------- RunTable
  RunTable::RunTable(const std::string &file_name)
    : file_name(file_name)
  {}

  void
  RunTable::add(const std::string &key,
                const double       value,
                const unsigned int precision,
                const std::string &unit)
  {
    units[key] = unit;
    table.add_value(key, value);
    table.set_precision(key, precision);
    table.set_scientific(key, true);
  }

  void
  RunTable::add(const std::string &key, const unsigned int value)
  {
    table.add_value(key, value);
  }

  void
  RunTable::add(const std::string &key, const std::string &value)
  {
    table.add_value(key, value);
  }

  std::string
  RunTable::text() const
  {
    std::ostringstream text;
    table.write_text(text,
                     TableHandler::table_with_separate_column_description);
    return text.str();
  }

  unsigned int
  RunTable::n_rows() const
  {
    std::istringstream lines(text());
    unsigned int       rows = 0;
    for (std::string line; std::getline(lines, line);)
      rows += !line.empty() && line[0] != '#';
    return rows;
  }

  void
  RunTable::write() const
  {
    const std::string formatted = text();
    write_run_file(file_name, formatted);

    // the CSV: the columns of the text table's "# k: name" lines, a units
    // row, then the rows
    std::istringstream       lines(formatted);
    std::vector<std::string> keys;
    std::ostringstream       csv;
    bool                     header = true;
    for (std::string line; std::getline(lines, line);)
      {
        if (!line.empty() && line[0] == '#')
          {
            keys.push_back(line.substr(line.find(':') + 2));
            continue;
          }
        if (header)
          {
            for (unsigned int k = 0; k < keys.size(); ++k)
              csv << (k ? "," : "") << keys[k];
            csv << '\n';
            for (unsigned int k = 0; k < keys.size(); ++k)
              {
                const auto u = units.find(keys[k]);
                csv << (k ? "," : "") << (u == units.end() ? "1" : u->second);
              }
            csv << '\n';
            header = false;
          }
        std::istringstream values(line);
        std::string        value, row;
        while (values >> value)
          row += (row.empty() ? "" : ",") + value;
        csv << row << '\n';
      }
    write_run_file(
      std::filesystem::path(file_name).replace_extension(".csv").string(),
      csv.str());
  }

  std::string
  format_duration(const double seconds)
  {
    std::ostringstream s;
    const long         t = std::lround(seconds);
    if (t >= 3600)
      s << t / 3600 << "h " << std::setw(2) << std::setfill('0')
        << (t % 3600) / 60 << "m";
    else if (t >= 60)
      s << t / 60 << "m " << std::setw(2) << std::setfill('0') << t % 60 << "s";
    else
      s << std::fixed << std::setprecision(1) << seconds << "s";
    return s.str();
  }

#define SUTURE_INSTANTIATE(dim, VectorType)              \
  template std::string OutputSeries::write(              \
    const DoFHandler<dim> &,                             \
    const VectorType &,                                  \
    const std::vector<const DataPostprocessor<dim> *> &, \
    const unsigned int,                                  \
    const double,                                        \
    const unsigned int,                                  \
    const VectorType *);
  SUTURE_INSTANTIATE(2, Vector<double>)
  SUTURE_INSTANTIATE(3, Vector<double>)
  SUTURE_INSTANTIATE(2, TrilinosWrappers::MPI::Vector)
  SUTURE_INSTANTIATE(3, TrilinosWrappers::MPI::Vector)
#undef SUTURE_INSTANTIATE
} // namespace Suture
