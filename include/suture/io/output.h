#ifndef suture_io_output_h
#define suture_io_output_h

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/table_handler.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/data_postprocessor.h>

#include <suture/io/run_folder.h>

#include <map>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

/**
 * What a run writes into its folder output/<run name>/: the resolved
 * parameters, one VTU per increment with a .pvd record kept valid after
 * every increment, and a plain-text table of per-increment scalars.
 */
namespace Suture
{
  /** Whether this MPI rank writes the files every rank could (rank 0). */
  bool
  writing_rank();

  /** Write the complete resolved parameter set to @p directory/parameters.prm
   * (rank 0). */
  void
  write_resolved_parameters(const dealii::ParameterHandler &prm,
                            const std::string              &directory);

  /**
   * A VTU series: one `<base>-NNNN.vtu` per increment and `<base>.pvd`
   * listing them with their load parameter.  The .pvd is rewritten (through
   * a temporary file and a rename) after each increment, so a killed run
   * leaves a valid series of all increments written so far.
   */
  class OutputSeries
  {
  public:
    OutputSeries(const std::string &directory, const std::string &base_name);

    /**
     * Write increment @p increment at load parameter @p time: the
     * displacement field (named "displacement", a vector, so ParaView's
     * Warp By Vector finds it) and the fields of @p derived.  Output cells
     * are subdivided @p subdivisions times (use the polynomial degree).
     * On a distributed mesh every rank writes its cells (with their "rank")
     * to `<base>_NNNN.R.vtu` and rank 0 the `<base>_NNNN.pvtu` naming them
     * and the .pvd; @p displacement then has the relevant DoFs as ghosts.
     * A 2D "cauchy_stress" tensor with a "cauchy_stress_zz" field is
     * written as the full 3x3 tensor (sigma_zz in it).
     * @p nodal_force (with the same ghosts), if given, is written as the
     * vector field "reaction_force": the internal force per node, i.e. the
     * support reactions and the stitch forces at their nodes, zero (to the
     * equilibrium tolerance) elsewhere [N/m per node in 2D, N in 3D].
     * Returns the VTU (PVTU) file name (without folder).
     */
    template <int dim, class VectorType>
    std::string
    write(const dealii::DoFHandler<dim> &dof_handler,
          const VectorType              &displacement,
          const std::vector<const dealii::DataPostprocessor<dim> *> &derived,
          const unsigned int                                         increment,
          const double                                               time,
          const unsigned int subdivisions,
          const VectorType  *nodal_force = nullptr);

    /** (time, file name) of every increment written so far. */
    const std::vector<std::pair<double, std::string>> &
    records() const;

    /**
     * Resume the series of a restarted run at the checkpoint's @p records:
     * the .pvd is rewritten with them alone, and the VTU files of later
     * increments (written after the checkpoint by the stopped run) are
     * removed.
     */
    void
    restore(const std::vector<std::pair<double, std::string>> &records);

  private:
    /** (Re)write the .pvd record through a temporary file and a rename. */
    void
    write_pvd() const;

    const std::string                           directory;
    const std::string                           base_name;
    std::vector<std::pair<double, std::string>> times_and_names;
  };

  /**
   * Per-increment scalars of a run (ASPECT's "statistics" file): one row per
   * increment, written out completely after every row.
   */
  class RunTable
  {
  public:
    explicit RunTable(const std::string &file_name);

    /** Add a value to the current row; @p precision significant digits,
     * @p unit for the CSV's units row ("1": dimensionless). */
    void
    add(const std::string &key,
        const double       value,
        const unsigned int precision = 8,
        const std::string &unit      = "1");
    void
    add(const std::string &key, const unsigned int value);
    void
    add(const std::string &key, const std::string &value);

    /** The number of rows so far. */
    unsigned int
    n_rows() const;

    /** Rewrite the file with all rows so far, and beside it the same table
     * as CSV (<name>.csv) with a units row under the column names. */
    void
    write() const;

    /** The rows, for checkpoints (boost serialization). */
    template <class Archive>
    void
    serialize(Archive &archive, const unsigned int /*version*/)
    {
      archive &table &units;
    }

  private:
    /** The rows as text, in the table file's format. */
    std::string
    text() const;

    const std::string                  file_name;
    dealii::TableHandler               table;
    std::map<std::string, std::string> units;
  };

  /**
   * "Memory: peak X MB over R ranks (B bytes per DoF)": the peak resident
   * memory (VmHWM) summed over the ranks of @p comm (collective).
   */
  std::string
  memory_summary(const MPI_Comm comm, const std::size_t n_dofs);

  /** "1m 05s" style duration for progress lines. */
  std::string
  format_duration(const double seconds);
} // namespace Suture

#endif
