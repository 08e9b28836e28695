// The read-only view of a running Solid.

#include <suture/driver/run_view.h>
#include <suture/driver/solid.h>

namespace Suture
{
  using namespace dealii;

  template <int dim, class LA>
  RunView<dim, LA>::RunView(const Solid<dim, LA> &solid)
    : solid(solid)
  {}

  template <int dim, class LA>
  const Parameters::AllParameters &
  RunView<dim, LA>::parameters() const
  {
    return solid.parameters;
  }

  template <int dim, class LA>
  TimerOutput &
  RunView<dim, LA>::timer() const
  {
    return solid.timer;
  }

  template <int dim, class LA>
  double
  RunView<dim, LA>::wall_time() const
  {
    return solid.wall_clock.wall_time();
  }

  template <int dim, class LA>
  const Scene<dim> &
  RunView<dim, LA>::scene() const
  {
    return *solid.scene;
  }

  template <int dim, class LA>
  const BoundaryNames &
  RunView<dim, LA>::boundary_names() const
  {
    return solid.boundary_names;
  }

  template <int dim, class LA>
  const Mapping<dim> &
  RunView<dim, LA>::mapping() const
  {
    return solid.mapping;
  }

  template <int dim, class LA>
  const DoFHandler<dim> &
  RunView<dim, LA>::dof_handler() const
  {
    return solid.dof_handler;
  }

  template <int dim, class LA>
  const QGauss<dim> &
  RunView<dim, LA>::quadrature() const
  {
    return solid.quadrature;
  }

  template <int dim, class LA>
  const StitchSet<dim, typename LA::Vector> &
  RunView<dim, LA>::stitches() const
  {
    return solid.stitches;
  }

  template <int dim, class LA>
  const Material<dim> &
  RunView<dim, LA>::material() const
  {
    return *solid.material;
  }

  template <int dim, class LA>
  const std::vector<const Material<dim> *> *
  RunView<dim, LA>::region_laws() const
  {
    return solid.laws.empty() ? nullptr : &solid.laws;
  }

  template <int dim, class LA>
  const DilatationProjection<dim> *
  RunView<dim, LA>::mixed() const
  {
    return solid.mixed.get();
  }

  template <int dim, class LA>
  const ContactPair<dim> *
  RunView<dim, LA>::contact() const
  {
    return solid.contact.get();
  }

  template <int dim, class LA>
  bool
  RunView<dim, LA>::contact_active() const
  {
    return solid.contact_active;
  }

  template <int dim, class LA>
  const SceneLoads<dim> *
  RunView<dim, LA>::loads() const
  {
    return solid.loads.get();
  }

  template <int dim, class LA>
  const AffineConstraints<double> &
  RunView<dim, LA>::supports() const
  {
    return solid.supports;
  }

  template <int dim, class LA>
  const typename LA::Vector &
  RunView<dim, LA>::solution() const
  {
    return solid.solution;
  }

  template <int dim, class LA>
  const typename LA::Vector &
  RunView<dim, LA>::ghosted_solution() const
  {
    return solid.ghosted_solution();
  }

  template <int dim, class LA>
  const Vector<double> &
  RunView<dim, LA>::localized_solution() const
  {
    return solid.localized_solution();
  }

  template <int dim, class LA>
  typename LA::Vector
  RunView<dim, LA>::condensed_force() const
  {
    return solid.condensed_force();
  }

  template <int dim, class LA>
  const StepReport &
  RunView<dim, LA>::last_step() const
  {
    return solid.last_step;
  }

  template <int dim, class LA>
  const RunCounters &
  RunView<dim, LA>::counters() const
  {
    return solid.counters;
  }

  template <int dim, class LA>
  const NodalGeometry<dim> &
  RunView<dim, LA>::nodes() const
  {
    return *solid.nodes;
  }

  template <int dim, class LA>
  const LinearSolver &
  RunView<dim, LA>::linear_solver() const
  {
    return solid.linear_solver;
  }

  template <int dim, class LA>
  ForceErrors<dim, LA> *
  RunView<dim, LA>::errors() const
  {
    return solid.errors.get();
  }

  template class RunView<2, SerialAlgebra>;
  template class RunView<3, SerialAlgebra>;
  template class RunView<2, DistributedAlgebra>;
  template class RunView<3, DistributedAlgebra>;
} // namespace Suture
