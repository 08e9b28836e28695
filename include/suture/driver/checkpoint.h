#ifndef suture_driver_checkpoint_h
#define suture_driver_checkpoint_h

#include <deal.II/grid/tria.h>

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace Suture
{
  template <int dim, class LA>
  class Solid;

  /**
   * Checkpoint and restart of a run (checkpoint.cc): the converged state
   * after an increment, with everything the rest of the run and its table
   * and VTU series depend on.  A checkpoint is untrusted input: it is
   * verified before anything of it is used.
   */
  template <int dim, class LA>
  class Checkpoint
  {
  public:
    explicit Checkpoint(Solid<dim, LA> &solid);

    /** Remember what the mesh was built from (@p coarse, and the gmsh file
     * if any): a checkpoint records it, a restart compares. */
    void
    fingerprint(const dealii::Triangulation<dim> &coarse);

    /**
     * The converged state after @p increment: the mesh with the
     * displacement and the insertion states (triangulation.save(), p4est's
     * SolutionTransfer; any number of ranks can read it) and, from rank 0,
     * an archive with the parameters, the table and the series.  The
     * archive is renamed into place last and names its mesh files: a run
     * killed at any moment leaves a complete checkpoint.
     */
    void
    write(const unsigned int increment);

    /**
     * Build the mesh and the state of the checkpoint (InputError when there
     * is none, it is not this run's, or the parameters differ); the
     * checkpointed @p records of the series.  Returns its increment.
     */
    unsigned int
    read(std::vector<std::pair<double, std::string>> &records);

  private:
    /** <run folder>/checkpoint */
    std::string
    file() const;
    /** Throws WriteFailure when the run folder has no room for the
     * checkpoint of @p increment with @p n_fields fields. */
    void
    check_room(const unsigned int increment, const std::size_t n_fields) const;
    /** The archive of @p increment naming its @p mesh and the carried
     * fields of the @p inserted stitches, written from rank 0 (collective:
     * every rank learns whether it was written). */
    void
    write_archive(const unsigned int               increment,
                  const std::string               &mesh,
                  const std::vector<unsigned int> &inserted);
    /** The coarse mesh and the checkpoint's refinement and partition of
     * it from the files of @p mesh (on any number of ranks), its scene
     * loads and stitch sites; @p refuse is called when the mesh input
     * differs from the checkpoint's @p source. */
    void
    load_mesh(const std::string                              &mesh,
              const std::pair<std::uint32_t, std::uint32_t>  &source,
              const std::function<void(const std::string &)> &refuse);
    /** The fields of the read mesh, verified finite, as the state. */
    void
    restore_fields(const std::vector<unsigned int> &inserted,
                   const unsigned int               increment);

    Solid<dim, LA> &solid;
    /** CRC-32 of the coarse mesh and of the gmsh file (0 for builtin) */
    std::pair<std::uint32_t, std::uint32_t> mesh_source{0, 0};
  };
} // namespace Suture

#endif
