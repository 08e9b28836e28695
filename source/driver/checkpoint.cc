// Checkpoint and restart of a run (Checkpoint::write and Checkpoint::read): the
// converged state after an increment, with everything the rest of the run and
// its table and VTU series depend on: p4est's mesh files with the fields (any
// number of ranks reads them) and one boost binary archive from rank 0, written
// through a temporary file and a rename, so that a run killed at any moment
// leaves a complete checkpoint.
//
// A checkpoint is untrusted input: the archive carries a CRC-32 of its
// contents and of every mesh file, and a fingerprint of the coarse mesh
// (and of the gmsh file) it was taken on; a restart refuses (InputError)
// a checkpoint that does not verify, a mesh input that changed, and a
// state that is not finite.

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>
#include <deal.II/distributed/solution_transfer.h>

#include <suture/driver/solid.h>
#include <suture/input/parameters.h>
#include <suture/io/run_folder.h>

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/crc.hpp>
#include <boost/serialization/map.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/utility.hpp>
#include <boost/serialization/vector.hpp>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

namespace Suture
{
  using namespace dealii;

  namespace
  {
    const std::string magic = "suture checkpoint 6";

    /** CRC-32 of @p n bytes at @p data. */
    std::uint32_t
    crc_of(const void *data, const std::size_t n)
    {
      boost::crc_32_type crc;
      crc.process_bytes(data, n);
      return crc.checksum();
    }

    /** CRC-32 of a file's contents; 0 when it cannot be read. */
    std::uint32_t
    file_crc(const std::filesystem::path &file)
    {
      std::ifstream      in(file, std::ios::binary);
      std::ostringstream bytes;
      bytes << in.rdbuf();
      const std::string s = bytes.str();
      return in ? crc_of(s.data(), s.size()) : 0;
    }

    /** (name, CRC-32) of the mesh files p4est wrote for @p mesh. */
    std::vector<std::pair<std::string, std::uint32_t>>
    mesh_file_checksums(const std::string &directory, const std::string &mesh)
    {
      std::vector<std::pair<std::string, std::uint32_t>> sums;
      for (const auto &entry : std::filesystem::directory_iterator(directory))
        {
          const std::string name = entry.path().filename().string();
          if (name.rfind(mesh, 0) == 0)
            sums.emplace_back(name, file_crc(entry.path()));
        }
      std::sort(sums.begin(), sums.end());
      return sums;
    }

    /** Whether every entry of @p v (this rank's) is finite. */
    template <class VectorType>
    bool
    finite(const VectorType &v)
    {
      for (const auto i : v.locally_owned_elements())
        if (!std::isfinite(v[i]))
          return false;
      return true;
    }

    /**
     * The first entry where two parameter listings (ParameterHandler::Text)
     * differ, with its section, or empty when they agree.
     */
    std::string
    first_difference(const std::string &a, const std::string &b)
    {
      // the entry without indentation, padding and "# default:" comment
      const auto trim = [](const std::string &line) {
        std::istringstream words(line.substr(0, line.find('#')));
        std::string        word, result;
        while (words >> word)
          result += (result.empty() ? "" : " ") + word;
        return result;
      };
      std::istringstream       sa(a), sb(b);
      std::string              la, lb;
      std::vector<std::string> sections;
      while (true)
        {
          const bool ga = static_cast<bool>(std::getline(sa, la));
          const bool gb = static_cast<bool>(std::getline(sb, lb));
          if (!ga && !gb)
            return "";
          const std::string ta = trim(la), tb = trim(lb);
          if (!ga || !gb || ta != tb)
            {
              std::string where;
              for (const std::string &name : sections)
                where += (where.empty() ? "" : "/") + name;
              return "in section '" + where + "' the checkpoint has '" +
                     (ga ? ta : "") + "', this file '" + (gb ? tb : "") + "'";
            }
          if (tb.rfind("subsection ", 0) == 0)
            sections.push_back(tb.substr(11));
          else if (tb == "end" && !sections.empty())
            sections.pop_back();
        }
    }

    /** Archive a StepReport's accepted-state fields. */
    template <class Archive>
    void
    serialize_step(Archive &ar, StepReport &r)
    {
      ar &r.iterations &r.residuals &r.updates &r.rate &r.reaction_norm;
      ar &r.state.energy &r.state.min_det_F &r.state.min_stretch;
      ar &r.state.max_stretch &r.state.max_strain;
    }

    /** Throw InputError naming the difference when the checkpointed
     * parameter listing @p listing is not this run's @p resolved. */
    void
    check_same_parameters(const std::string &listing,
                          const std::string &resolved)
    {
      if (const std::string diff = first_difference(listing, resolved);
          !diff.empty())
        throw InputError("--restart: the parameter file differs from the "
                         "checkpointed run's (" +
                         diff +
                         "); restart with the same parameters, or run it "
                         "anew without --restart");
    }

    /** "--restart: there is no checkpoint ...", thrown. */
    [[noreturn]] void
    throw_no_checkpoint(const std::string &file)
    {
      throw InputError("--restart: there is no checkpoint '" + file +
                       "' of this run ('Output/Checkpoint every' = 0 when it "
                       "ran, or it stopped before its first checkpoint); run "
                       "it without --restart");
    }

    /** The files deal.II and p4est write for a mesh saved as @p mesh. */
    std::vector<std::string>
    mesh_files(const std::string &mesh)
    {
      return {mesh,
              mesh + "_fixed.data",
              mesh + "_variable.data",
              mesh + ".info"};
    }

    /** Remove the mesh files of the distributed checkpoints in
     * @p directory other than those of @p keep (only files a run wrote). */
    void
    remove_checkpoint_meshes(const std::string &directory,
                             const std::string &keep)
    {
      namespace fs = std::filesystem;
      for (const auto &entry : fs::directory_iterator(directory))
        {
          const std::string name = entry.path().filename().string();
          if (name.rfind("checkpoint-", 0) == 0 && name.rfind(keep, 0) != 0)
            remove_run_file(entry.path().string());
        }
    }

    /** Remove the files of the mesh @p mesh in @p directory (rank 0). */
    void
    remove_mesh_files(const std::string &directory, const std::string &mesh)
    {
      if (writing_rank())
        for (const std::string &name : mesh_files(mesh))
          remove_run_file((std::filesystem::path(directory) / name).string());
    }

    template <class Archive>
    void
    serialize_history(Archive &ar, RunHistory &h)
    {
      ar &h.sites &h.load &h.tension &h.inserted &h.gap;
    }
  } // namespace

  template <int dim, class LA>
  Checkpoint<dim, LA>::Checkpoint(Solid<dim, LA> &solid)
    : solid(solid)
  {}

  template <int dim, class LA>
  std::string
  Checkpoint<dim, LA>::file() const
  {
    return (std::filesystem::path(solid.run_directory) / "checkpoint").string();
  }

  template <int dim, class LA>
  void
  Checkpoint<dim, LA>::fingerprint(const Triangulation<dim> &coarse)
  {
    std::vector<double> numbers;
    for (const Point<dim> &v : coarse.get_vertices())
      for (unsigned int d = 0; d < dim; ++d)
        numbers.push_back(v[d]);
    for (const auto &cell : coarse.active_cell_iterators())
      for (const unsigned int v : cell->vertex_indices())
        numbers.push_back(cell->vertex_index(v));
    const std::string input = solid.scene->mesh_input_file();
    mesh_source = {crc_of(numbers.data(), numbers.size() * sizeof(double)),
                   input.empty() ? 0 : file_crc(input)};
  }

  namespace
  {
    const std::string kept = "the last complete checkpoint, if there is one, "
                             "is kept";
  } // namespace

  template <int dim, class LA>
  void
  Checkpoint<dim, LA>::check_room(const unsigned int increment,
                                  const std::size_t  n_fields) const
  {
    // p4est ends the process on a full disk: the room is checked first
    // (the field data: each cell's DoFs of every field; the mesh: about
    // 128 bytes a cell; and the archive)
    const double cells = solid.triangulation.n_global_active_cells();
    const double data =
      cells * solid.dof_handler.get_fe().n_dofs_per_cell() * 8.0 * n_fields;
    const double mesh_bytes = 128.0 * cells + 16384.0;
    const double archive =
      65536.0 + 64.0 * solid.output->table().n_rows() * 32.0;
    std::string why = writing_rank() ?
                        no_room_for(solid.run_directory,
                                    1.25 * (data + mesh_bytes + archive),
                                    1.25 * std::max(data, mesh_bytes)) :
                        std::string();
    why             = Utilities::MPI::broadcast(solid.comm, why, 0);
    if (!why.empty())
      throw WriteFailure("the checkpoint of increment " +
                         std::to_string(increment) + " cannot be written: " +
                         why + "; nothing of it was written, and " + kept);
  }

  template <int dim, class LA>
  void
  Checkpoint<dim, LA>::write(const unsigned int increment)
  {
    using VectorType = typename LA::Vector;
    TimerOutput::Scope t(solid.timer, "checkpoint");
    const std::string  mesh =
      "checkpoint-" + Utilities::int_to_string(increment, 4) + ".mesh";
    // the fields with ghosts, in the order the archive lists them
    std::vector<unsigned int>       inserted;
    const std::vector<VectorType>   fields = solid.carried_fields(inserted);
    std::vector<const VectorType *> pointers;
    for (const VectorType &v : fields)
      pointers.push_back(&v);
    parallel::distributed::SolutionTransfer<dim, VectorType> transfer(
      solid.dof_handler);
    transfer.prepare_for_serialization(pointers);
    const std::filesystem::path folder(solid.run_directory);
    check_room(increment, fields.size());
    // listed in the manifest before any rank writes them
    if (writing_rank())
      for (const std::string &name : mesh_files(mesh))
        record_run_file((folder / name).string());
    MPI_Barrier(solid.comm);
    // a mesh that cannot be written (a full disk): its partial files go,
    // and the last complete checkpoint stays the one the archive names
    int saved = 1;
    try
      {
        solid.triangulation.save((folder / mesh).string());
      }
    catch (...)
      {
        saved = 0;
      }
    // every rank's part of the mesh files is written
    if (Utilities::MPI::min(saved, solid.comm) == 0)
      {
        remove_mesh_files(solid.run_directory, mesh);
        throw WriteFailure("the checkpoint's mesh '" +
                           (folder / mesh).string() +
                           "*' cannot be written (the disk is full, a file "
                           "size limit is reached, or an I/O error); its "
                           "partial files were removed, and " +
                           kept);
      }
    write_archive(increment, mesh, inserted);
  }

  template <int dim, class LA>
  void
  Checkpoint<dim, LA>::write_archive(const unsigned int               increment,
                                     const std::string               &mesh,
                                     const std::vector<unsigned int> &inserted)
  {
    std::string failed;
    if (writing_rank())
      {
        const RunCounters &c = solid.counters;
        std::ostringstream payload;
        {
          boost::archive::binary_oarchive ar(payload);
          std::ostringstream              listing;
          solid.prm.print_parameters(listing, ParameterHandler::Text);
          const std::string  l = listing.str();
          const unsigned int d = dim, i = increment,
                             n = solid.dof_handler.n_dofs();
          const auto sums      = mesh_file_checksums(solid.run_directory, mesh);
          ar << l << d << i << n << mesh << sums << mesh_source << inserted;
          serialize_history(ar, solid.output->history());
          serialize_step(ar, solid.last_step);
          ar << c.total_iterations << c.work.converged << c.work.failed
             << c.work.converged_time << c.work.failed_time
             << solid.output->max_overlap() << c.assembly_time << c.solve_time
             << c.assemblies << solid.linear_solver.statistics()
             << solid.contact_active << solid.output->table()
             << solid.output->series().records();
        }
        // the archive behind a header with its size and CRC-32
        const std::string  bytes = payload.str();
        std::ostringstream archive;
        archive << magic << '\n'
                << bytes.size() << ' ' << crc_of(bytes.data(), bytes.size())
                << '\n'
                << bytes;
        try
          {
            write_run_file(file(), archive.str());
            // the archive names the new mesh: the older ones can go
            remove_checkpoint_meshes(solid.run_directory, mesh);
          }
        catch (const WriteFailure &e)
          {
            remove_mesh_files(solid.run_directory, mesh);
            failed = e.what();
          }
      }
    // every rank learns whether the archive was written
    failed = Utilities::MPI::broadcast(solid.comm, failed, 0);
    if (!failed.empty())
      throw WriteFailure(failed + " (" + kept + ")");
  }

  namespace
  {
    /** The archive bytes of checkpoint @p file, verified against the size
     * and CRC-32 of its header. */
    std::string
    verified_archive(const std::string &file)
    {
      std::ifstream in(file, std::ios::binary);
      if (!in)
        throw_no_checkpoint(file);
      std::string m, sizes;
      std::getline(in, m);
      if (m != magic)
        throw InputError("--restart: '" + file +
                         "' is not a checkpoint of this program version (it "
                         "does not begin with '" +
                         magic + "')");
      std::size_t   size = 0;
      std::uint32_t crc  = 0;
      in >> size >> crc;
      in.get();
      std::ostringstream rest;
      rest << in.rdbuf();
      const std::string bytes = rest.str();
      if (bytes.size() != size || crc_of(bytes.data(), bytes.size()) != crc)
        throw InputError("--restart: the checkpoint '" + file +
                         "' is corrupt: its contents (" +
                         std::to_string(bytes.size()) +
                         " bytes) do not match the size and checksum it was "
                         "written with; run without --restart");
      return bytes;
    }
  } // namespace

  template <int dim, class LA>
  void
  Checkpoint<dim, LA>::load_mesh(
    const std::string                              &mesh,
    const std::pair<std::uint32_t, std::uint32_t>  &source,
    const std::function<void(const std::string &)> &refuse)
  {
    // the coarse mesh, then p4est's refinement and partition from the
    // checkpoint (on any number of ranks)
    Triangulation<dim> coarse;
    solid.scene->make_coarse_mesh(coarse, solid.boundary_names);
    if (solid.parameters.scene.has_loads())
      solid.loads = std::make_unique<SceneLoads<dim>>(solid.parameters.scene,
                                                      solid.boundary_names);
    solid.stitches.locate(coarse);
    fingerprint(coarse);
    if (source.second != mesh_source.second)
      refuse("was taken on another version of the gmsh file '" +
             solid.scene->mesh_input_file() + "' (its contents changed since)");
    if (source.first != mesh_source.first)
      refuse("was taken on another coarse mesh than the parameters "
             "build now (the mesh input changed)");
    solid.triangulation.copy_triangulation(coarse);
    solid.triangulation.load(
      (std::filesystem::path(solid.run_directory) / mesh).string());
    solid.pcout << "Mesh: " << solid.triangulation.n_global_active_cells()
                << " cells (p4est, from " << mesh << ")" << std::endl;
  }

  template <int dim, class LA>
  unsigned int
  Checkpoint<dim, LA>::read(
    std::vector<std::pair<double, std::string>> &records)
  {
    const std::string file   = this->file();
    const auto        refuse = [&](const std::string &what) {
      throw InputError("--restart: the checkpoint '" + file + "' " + what +
                       "; run without --restart");
    };
    const std::string &folder = solid.run_directory;
    const auto        &load   = solid.stitches.load();
    // the folder's lock first: a live run may be writing the checkpoint
    if (!is_run_directory(folder))
      throw_no_checkpoint(file);
    prepare_run_directory(folder, false);
    // every rank reads and verifies the archive (a shared file system)
    std::istringstream        in(verified_archive(file));
    unsigned int              increment = 0, n = 0;
    std::vector<unsigned int> inserted;
    try
      {
        boost::archive::binary_iarchive                    ar(in);
        std::string                                        listing, mesh;
        unsigned int                                       d = 0;
        std::vector<std::pair<std::string, std::uint32_t>> sums;
        std::pair<std::uint32_t, std::uint32_t>            source;
        ar >> listing >> d >> increment >> n >> mesh >> sums >> source >>
          inserted;
        std::ostringstream resolved;
        solid.prm.print_parameters(resolved, ParameterHandler::Text);
        check_same_parameters(listing, resolved.str());
        if (d != dim || increment > load.n_increments())
          refuse("does not fit this run (dimension " + std::to_string(d) +
                 ", increment " + std::to_string(increment) + " of " +
                 std::to_string(load.n_increments()) + ")");
        if (sums != mesh_file_checksums(folder, mesh))
          refuse("does not match its mesh files (" + mesh +
                 "*: missing, changed or corrupt)");

        load_mesh(mesh, source, refuse);
        solid.setup_system();
        if (n != solid.dof_handler.n_dofs())
          refuse("does not fit this run's mesh (" + std::to_string(n) +
                 " DoFs, the mesh has " +
                 std::to_string(solid.dof_handler.n_dofs()) + ")");

        RunCounters &c = solid.counters;
        serialize_history(ar, solid.output->history());
        serialize_step(ar, solid.last_step);
        ar >> c.total_iterations >> c.work.converged >> c.work.failed >>
          c.work.converged_time >> c.work.failed_time >>
          solid.output->max_overlap() >> c.assembly_time >> c.solve_time >>
          c.assemblies >> solid.linear_solver.statistics() >>
          solid.contact_active >> solid.output->table() >> records;
        if (solid.output->table().n_rows() != increment + 1 ||
            (solid.parameters.output.write_vtu &&
             records.size() != increment + 1))
          refuse("is inconsistent: increment " + std::to_string(increment) +
                 " with " + std::to_string(solid.output->table().n_rows()) +
                 " table rows");
        if (solid.contact != nullptr)
          solid.system->enable_contact(solid.contact_active);
      }
    catch (const boost::archive::archive_exception &e)
      {
        refuse(std::string("cannot be read (") + e.what() + ")");
      }
    restore_fields(inserted, increment);
    return increment;
  }

  template <int dim, class LA>
  void
  Checkpoint<dim, LA>::restore_fields(const std::vector<unsigned int> &inserted,
                                      const unsigned int increment)
  {
    using VectorType = typename LA::Vector;
    std::vector<VectorType>   fields(1 + inserted.size(), solid.solution);
    std::vector<VectorType *> pointers;
    for (VectorType &v : fields)
      pointers.push_back(&v);
    parallel::distributed::SolutionTransfer<dim, VectorType> transfer(
      solid.dof_handler);
    transfer.deserialize(pointers);
    bool ok = true;
    for (const VectorType &v : fields)
      ok = ok && finite(v);
    if (Utilities::MPI::min(ok ? 1 : 0, solid.comm) == 0)
      throw InputError("--restart: the checkpoint '" + file() +
                       "' holds a state that is not finite (NaN or inf); "
                       "run without --restart");
    solid.take_carried_fields(fields, inserted);
    // the internal force of the state, for the reactions of the next output
    const double              t = solid.stitches.load().time(increment);
    AffineConstraints<double> unused, correction;
    solid.make_step_constraints(t, t, unused, correction);
    solid.system->assemble(solid.solution, correction, false, true);
  }

  template class Checkpoint<2, SerialAlgebra>;
  template class Checkpoint<3, SerialAlgebra>;
  template class Checkpoint<2, DistributedAlgebra>;
  template class Checkpoint<3, DistributedAlgebra>;
} // namespace Suture
