#ifndef suture_solid_h
#define suture_solid_h

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/vector.h>

#include <suture/geometry.h>
#include <suture/material.h>
#include <suture/output.h>
#include <suture/parameters.h>
#include <suture/stitches.h>

#include <memory>
#include <vector>

namespace Suture
{
  /**
   * The load history of a run: the stitches are tied one after the other
   * (in the order of the Stitches section), each over a number of
   * increments.  Increment 0 is the unloaded reference state.
   */
  class LoadSequence
  {
  public:
    explicit LoadSequence(const Parameters::Stitches &stitches);

    /** Number of increments after the reference state. */
    unsigned int
    n_increments() const;

    /** Load parameter after increment i: stitches closed so far (0 .. m). */
    double
    time(const unsigned int increment) const;

    /** The site indices in tying order. */
    const std::vector<unsigned int> &
    sequence() const;

  private:
    std::vector<unsigned int> order;
    unsigned int              increments_per_stitch;
  };

  /**
   * The tissue section being sutured: mesh, finite element space,
   * constraints (Dirichlet supports, later the stitches), the load sequence
   * and the output of every increment.  Shaped after step-44: public run()
   * only.
   */
  template <int dim>
  class Solid
  {
  public:
    /**
     * @p prm holds the parsed file, written as the run's resolved
     * parameters.
     */
    Solid(const Parameters::AllParameters &parameters,
          const dealii::ParameterHandler  &prm);

    void
    run();

    /**
     * Build the mesh, locate the stitch sites and set up the system, as
     * run() does, then stop without writing anything.
     */
    void
    check();

  private:
    void
    make_grid();
    void
    setup_system();
    void
    make_constraints();
    void
    output_results(const unsigned int increment);
    void
    print_progress(const unsigned int increment) const;

    const Parameters::AllParameters &parameters;
    const dealii::ParameterHandler  &prm;
    const bool                       test_mode;

    dealii::ConditionalOStream pcout;
    dealii::ConditionalOStream vout;
    dealii::TimerOutput        timer;
    dealii::Timer              wall_clock;

    const VWound                   geometry;
    const LoadSequence             load;
    std::unique_ptr<Material<dim>> material;

    dealii::Triangulation<dim>        triangulation;
    const dealii::FESystem<dim>       fe;
    dealii::DoFHandler<dim>           dof_handler;
    const dealii::QGauss<dim>         quadrature;
    dealii::AffineConstraints<double> constraints;
    dealii::Vector<double>            solution;
    std::vector<StitchSite>           sites;

    std::string                   run_directory;
    std::unique_ptr<OutputSeries> series;
    std::unique_ptr<RunTable>     table;
  };
} // namespace Suture

#endif
