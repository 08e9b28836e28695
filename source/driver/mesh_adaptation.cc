// Adaptive refinement of a run: estimate, mark, refine, carry the state
// over and re-equilibrate it (or solve afresh); and the check of an
// adaptive run against a fresh solve on its final mesh.

#include <deal.II/distributed/solution_transfer.h>

#include <suture/adaptivity/admissible_state.h>
#include <suture/adaptivity/refinement.h>
#include <suture/driver/run_quantities.h>
#include <suture/driver/solid.h>
#include <suture/input/parameters.h>
#include <suture/mesh/cad_manifold.h>

#include <iomanip>
#include <sstream>

namespace Suture
{
  using namespace dealii;


  template <int dim, class LA>
  MeshAdaptation<dim, LA>::MeshAdaptation(Solid<dim, LA> &solid)
    : solid(solid)
  {}

  template <int dim, class LA>
  void
  MeshAdaptation<dim, LA>::refine(const unsigned int increment)
  {
    const double t = solid.stitches.load().time(increment);
    // goal-oriented: the indicators of the stitch-force sum's estimate at
    // this state
    Vector<float> goal;
    if (solid.parameters.adaptivity.indicator ==
        Parameters::RefinementIndicator::goal_oriented)
      {
        solid.errors->stitch_errors(tied_stitch_forces(solid.view), false);
        goal = solid.errors->cell_indicators(solid.ghosted_solution());
      }
    refine_and_transfer(goal, t);
    const Flattening flattening =
      flatten_inverted_cells<dim, typename LA::Vector>(
        solid.mapping,
        solid.dof_handler,
        solid.quadrature,
        solid.closed_base,
        solid.hanging,
        [this]() -> const typename LA::Vector & {
          return solid.ghosted_solution();
        },
        solid.solution);
    if (flattening.cells > 0)
      solid.wout << "Note: the state carried to the refined mesh had det F "
                    "<= 0 on "
                 << flattening.cells
                 << (flattening.cells == 1 ? " cell" : " cells")
                 << " (between the old quadrature points); its displacement "
                    "there was made d-linear from the vertices' (flattening "
                    "rounds: "
                 << flattening.rounds << ")"
                 << (flattening.admissible ? "" : ", and is still inverted")
                 << "." << std::endl;

    std::string failure;
    try
      {
        reequilibrate(t);
        return;
      }
    catch (const SolveFailure &e)
      {
        failure = e.what();
      }
    // cheap at adaptive sizes, and it needs no transferred state
    solid.wout << "Warning: " << failure << " Solving increments 1.."
               << increment << " afresh on the refined mesh ("
               << solid.dof_handler.n_dofs() << " DoFs)." << std::endl;
    try
      {
        solid.solve_afresh(increment);
      }
    catch (const SolveFailure &e)
      {
        throw SolveFailure(failure +
                           " The fresh solve on the refined mesh failed "
                           "too: " +
                           e.what());
      }
  }

  template <int dim, class LA>
  void
  MeshAdaptation<dim, LA>::refine_and_transfer(const Vector<float> &goal,
                                               const double         t)
  {
    using VectorType = typename LA::Vector;
    TimerOutput::Scope timer_scope(solid.timer, "refinement");
    mark_cells_for_refinement(solid.mapping,
                              solid.dof_handler,
                              solid.ghosted_solution(),
                              solid.parameters.adaptivity,
                              solid.stitches.sites(),
                              solid.stitches.site_spacing(),
                              solid.stitches.load(),
                              t,
                              solid.triangulation,
                              &goal);

    // the displacement and every stitch's insertion state move along
    std::vector<unsigned int>       carried_sites;
    const std::vector<VectorType>   in = solid.carried_fields(carried_sites);
    std::vector<const VectorType *> in_pointers;
    for (const VectorType &v : in)
      in_pointers.push_back(&v);
    parallel::distributed::SolutionTransfer<dim, VectorType> transfer(
      solid.dof_handler);
    solid.triangulation.prepare_coarsening_and_refinement();
    transfer.prepare_for_coarsening_and_refinement(in_pointers);
    solid.triangulation.execute_coarsening_and_refinement();
    if (const std::string w = failed_projections_warning(solid.comm);
        !w.empty())
      solid.wout << w << std::endl;
    solid.setup_system();
    std::vector<VectorType>   out(in.size(), solid.solution);
    std::vector<VectorType *> out_pointers;
    for (VectorType &v : out)
      out_pointers.push_back(&v);
    transfer.interpolate(out_pointers);
    // the new hanging nodes take their parents' values (a checkpoint's
    // fields are read as they were: they satisfy the constraints of their
    // own mesh, and re-distributing would change them in the last bits)
    for (VectorType &v : out)
      solid.hanging.distribute(v);
    solid.take_carried_fields(out, carried_sites);
  }

  template <int dim, class LA>
  void
  MeshAdaptation<dim, LA>::reequilibrate(const double t)
  {
    using VectorType = typename LA::Vector;
    // Ties the transferred field does not meet (nodes that refinement
    // brought into a bite) are pulled to their target through the tangent,
    // never by moving single nodes.  The out-of-balance force of the
    // transferred state is released along the same pseudo load: at b the
    // share 1 - b of it is held, so that the step a .. b solves a problem
    // whose size is b - a (a cut halves it).
    std::vector<double> start, target;
    solid.stitches.reequilibration_offsets(t,
                                           solid.ghosted_solution(),
                                           start,
                                           target);
    AffineConstraints<double> unused, correction;
    solid.make_step_constraints(t, t, unused, correction);
    if (!solid.prescribed_dofs.empty())
      {
        // the prescribed displacements exactly, where the transfer has
        // interpolated them (the correction steps keep them)
        const auto values =
          solid.loads->prescribed_values(solid.mapping, solid.dof_handler);
        for (const auto dof : solid.prescribed_dofs)
          if (solid.owned.is_element(dof))
            solid.solution(dof) = values.at(dof);
        solid.solution.compress(VectorOperation::insert);
        solid.hanging.distribute(solid.solution);
      }
    solid.system->assemble(solid.solution, correction, false, true);
    const VectorType transferred_residual = solid.system->rhs;
    VectorType       held                 = transferred_residual;
    solid.march(
      0,
      1,
      "re-equilibration after refinement",
      [&](const double a, const double b) {
        AffineConstraints<double> step;
        solid.stitches.reequilibration_constraints(
          t, start, target, a, b, solid.base, step);
        held = transferred_residual;
        held *= 1 - b;
        return solid.solve_step(step, correction, b < 1 ? &held : nullptr);
      },
      [&](const StepReport  &report,
          const double       a,
          const double       b,
          const std::string &why) {
        StepReport located = report;
        locate_unstable_mode(*solid.system,
                             solid.linear_solver,
                             correction,
                             located);
        std::ostringstream m;
        m << "re-equilibration after mesh refinement at load " << t
          << " failed on the pseudo-load step " << a << " .. " << b << " ("
          << why << "): " << report.failure << "."
          << material_diagnosis(solid.view, located);
        throw SolveFailure(m.str());
      });
  }

  template <int dim, class LA>
  void
  MeshAdaptation<dim, LA>::compare_with_fresh_solve()
  {
    using VectorType             = typename LA::Vector;
    const VectorType transferred = solid.solution;
    const auto       tensions_of = [&]() {
      std::vector<double> t;
      for (const auto &f : tied_stitch_forces(solid.view))
        t.push_back(f.tension);
      return t;
    };
    const auto   transferred_tensions = tensions_of();
    const double reactions            = solid.last_step.reaction_norm;

    // the same sequence from the undeformed state, on this mesh
    const auto &load = solid.stitches.load();
    solid.solve_afresh(load.n_increments());
    const auto fresh_tensions = tensions_of();
    // the residual of the transferred state in the fresh solve's system
    const VectorType fresh = solid.solution;
    solid.solution         = transferred;
    AffineConstraints<double> unused, correction;
    solid.make_step_constraints(load.time(load.n_increments()),
                                load.time(load.n_increments()),
                                unused,
                                correction);
    solid.system->assemble(solid.solution, correction, false, true);
    const double residual = solid.system->rhs.l2_norm();

    VectorType difference = fresh;
    difference -= transferred;
    const double du = difference.l2_norm() / transferred.l2_norm();
    double       dt = 0, scale = 0;
    for (unsigned int j = 0; j < fresh_tensions.size(); ++j)
      {
        dt =
          std::max(dt, std::abs(fresh_tensions[j] - transferred_tensions[j]));
        scale = std::max(scale, std::abs(fresh_tensions[j]));
      }
    const auto shown = [&](const double x, const double bound) {
      std::ostringstream s;
      if (solid.test_mode)
        s << (x < bound ? "below " : "ABOVE ") << bound;
      else
        s << std::setprecision(2) << std::scientific << x;
      return s.str();
    };
    solid.pcout << "Fresh solve on the final mesh ("
                << solid.dof_handler.n_dofs()
                << " DoFs) against the transferred, re-equilibrated state: "
                << "displacement differs by " << shown(du, 1e-8)
                << " (relative), tensions by " << shown(dt / scale, 1e-8)
                << " of the largest; residual of the transferred state "
                << shown(residual / reactions, 1e-7) << " of the reactions "
                << "(fresh solve "
                << shown(solid.last_step.residual() / reactions, 1e-7) << ")"
                << std::endl;
  }

  template class MeshAdaptation<2, SerialAlgebra>;
  template class MeshAdaptation<3, SerialAlgebra>;
  template class MeshAdaptation<2, DistributedAlgebra>;
  template class MeshAdaptation<3, DistributedAlgebra>;
} // namespace Suture
