#include <deal.II/base/function.h>
#include <deal.II/base/utilities.h>
#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values_extractors.h>
#include <deal.II/numerics/vector_tools.h>

#include <suture/postprocess.h>
#include <suture/solid.h>

#include <filesystem>
#include <iomanip>

namespace Suture
{
  using namespace dealii;

  // --------------------------------------------------------- LoadSequence
  LoadSequence::LoadSequence(const Parameters::Stitches &stitches)
    : order(stitches.sequence())
    , increments_per_stitch(stitches.increments_per_stitch)
  {}

  unsigned int
  LoadSequence::n_increments() const
  {
    return order.size() * increments_per_stitch;
  }

  double
  LoadSequence::time(const unsigned int increment) const
  {
    return double(increment) / increments_per_stitch;
  }

  const std::vector<unsigned int> &
  LoadSequence::sequence() const
  {
    return order;
  }

  // ---------------------------------------------------------------- Solid
  template <int dim>
  Solid<dim>::Solid(const Parameters::AllParameters &parameters,
                    const ParameterHandler          &prm)
    : parameters(parameters)
    , prm(prm)
    , test_mode(parameters.output.test_mode)
    , pcout(std::cout,
            parameters.output.verbosity != Parameters::Verbosity::quiet)
    , vout(std::cout,
           parameters.output.verbosity == Parameters::Verbosity::verbose)
    , timer(pcout,
            test_mode ||
                parameters.output.verbosity == Parameters::Verbosity::quiet ?
              TimerOutput::never :
              TimerOutput::summary,
            TimerOutput::wall_times)
    , geometry(parameters.geometry, parameters.stitches.n_sites)
    , load(parameters.stitches)
    , material(create_material<dim>(parameters.material))
    , fe(FE_Q<dim>(parameters.finite_element.polynomial_degree), dim)
    , dof_handler(triangulation)
    , quadrature(parameters.finite_element.n_quadrature_points_1d())
  {}

  template <int dim>
  void
  Solid<dim>::make_grid()
  {
    TimerOutput::Scope t(timer, "mesh");
    make_mesh(parameters, triangulation);
    sites = locate_stitch_sites(triangulation, geometry);

    if (pcout.is_active())
      compute_mesh_statistics(triangulation).print(pcout.get_stream());
    if (vout.is_active())
      {
        std::map<types::boundary_id, double> measure;
        for (const auto &cell : triangulation.active_cell_iterators())
          for (const auto &face : cell->face_iterators())
            if (face->at_boundary())
              measure[face->boundary_id()] += face->measure();
        for (const auto &[id, m] : measure)
          vout << "  boundary " << int(id) << " (" << BoundaryIds::name(id)
               << "): " << m << (dim == 2 ? " m" : " m^2") << std::endl;
      }
  }

  template <int dim>
  void
  Solid<dim>::setup_system()
  {
    TimerOutput::Scope t(timer, "setup");
    dof_handler.distribute_dofs(fe);
    DoFRenumbering::Cuthill_McKee(dof_handler);
    solution.reinit(dof_handler.n_dofs());
    make_constraints();
    pcout << "Finite element: " << fe.get_name() << ", " << dof_handler.n_dofs()
          << " DoFs, " << quadrature.size()
          << " quadrature points per cell, law " << material->name()
          << std::endl;
  }

  template <int dim>
  void
  Solid<dim>::make_constraints()
  {
    constraints.clear();
    DoFTools::make_hanging_node_constraints(dof_handler, constraints);

    const FEValuesExtractors::Scalar ux(0), uy(1);
    const auto                       support = [&](const types::boundary_id         id,
                             const Parameters::SideSupport    s,
                             const FEValuesExtractors::Scalar normal) {
      if (s == Parameters::SideSupport::free)
        return;
      const ComponentMask mask = s == Parameters::SideSupport::clamped ?
                                                         ComponentMask(dim, true) :
                                                         fe.component_mask(normal);
      VectorTools::interpolate_boundary_values(
        dof_handler, id, Functions::ZeroFunction<dim>(dim), constraints, mask);
    };
    const auto &bc = parameters.boundary_conditions;
    support(BoundaryIds::bottom, bc.bottom, uy);
    support(BoundaryIds::left_side, bc.sides, ux);
    support(BoundaryIds::right_side, bc.sides, ux);
    constraints.close();
  }

  template <int dim>
  void
  Solid<dim>::output_results(const unsigned int increment)
  {
    TimerOutput::Scope t(timer, "output");
    if (parameters.output.write_vtu)
      {
        const StressPostprocessor<dim> stress(*material);
        series->write<dim>(dof_handler,
                           solution,
                           {&stress},
                           increment,
                           load.time(increment),
                           parameters.finite_element.polynomial_degree);
      }
    table->add("increment", increment);
    table->add("load", load.time(increment), 6);
    table->add("max_displacement", solution.linfty_norm(), 8);
    table->write();
  }

  template <int dim>
  void
  Solid<dim>::print_progress(const unsigned int increment) const
  {
    const double elapsed = wall_clock.wall_time();
    const double eta =
      increment == 0 ? 0.0 :
                       elapsed / increment * (load.n_increments() - increment);
    pcout << "Increment " << std::setw(3) << increment << " of "
          << load.n_increments() << "  load " << std::fixed
          << std::setprecision(3) << load.time(increment) << std::defaultfloat
          << "  newton 0  residual 0";
    if (!test_mode)
      pcout << "  elapsed " << format_duration(elapsed) << "  left "
            << format_duration(eta);
    pcout << std::endl;
  }

  template <int dim>
  void
  Solid<dim>::check()
  {
    make_grid();
    setup_system();
  }

  template <int dim>
  void
  Solid<dim>::run()
  {
    wall_clock.start();
    pcout << "Suture: " << dim << "D V-wound, L = " << geometry.length
          << " m, H = " << geometry.height << " m, d = " << geometry.depth
          << " m, opening " << geometry.left_half_width << " + "
          << geometry.right_half_width << " m" << std::endl;

    make_grid();
    setup_system();

    // Everything the run could reject is checked: now it may write.
    run_directory = parameters.output.run_directory();
    prepare_run_directory(run_directory);
    write_resolved_parameters(prm, run_directory);
    series = std::make_unique<OutputSeries>(run_directory, "solution");
    table  = std::make_unique<RunTable>(
      (std::filesystem::path(run_directory) / "increments.txt").string());
    if (!test_mode)
      pcout << "Writing to " << run_directory << "/" << std::endl;

    pcout << "Stitch sequence:";
    for (const unsigned int k : load.sequence())
      pcout << ' ' << k;
    pcout << " (" << parameters.stitches.increments_per_stitch
          << " increments each, " << load.n_increments() << " in all)"
          << std::endl;

    output_results(0);
    print_progress(0);
    pcout << "The equilibrium solver is not part of this version: the "
             "series holds the reference configuration (increment 0)."
          << std::endl;
  }

  template class Solid<2>;
  template class Solid<3>;
} // namespace Suture
