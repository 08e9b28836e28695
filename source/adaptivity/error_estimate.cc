#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/physics/elasticity/standard_tensors.h>

#include <suture/adaptivity/admissible_state.h>
#include <suture/adaptivity/error_estimate.h>
#include <suture/assembly/equilibrium.h>

#include <algorithm>

namespace Suture
{
  using namespace dealii;

  template <int dim, class LA>
  ReactionErrorEstimator<dim, LA>::ReactionErrorEstimator(
    const DoFHandler<dim>                    &primal,
    const Material<dim>                      &material,
    const bool                                small_strain,
    const Parameters::LinearSolver           &solver,
    const TensorFunction<1, dim>             *body_force,
    const std::vector<const Material<dim> *> *laws,
    const unsigned int                        increase)
    : primal(primal)
    , material(material)
    , small_strain(small_strain)
    , solver_parameters(solver)
    , body_force(body_force)
    , laws(laws)
    , fe(FE_Q<dim>(primal.get_fe().degree + increase), dim)
    , dof_handler(primal.get_triangulation())
    , vertex_dofs(primal.get_triangulation())
  {}

  template <int dim, class LA>
  ReactionErrorEstimator<dim, LA>::~ReactionErrorEstimator()
  {
    dof_handler.clear();
    vertex_dofs.clear();
  }

  template <int dim, class LA>
  void
  ReactionErrorEstimator<dim, LA>::set_contact(ContactFactory make)
  {
    make_contact = std::move(make);
  }

  template <int dim, class LA>
  void
  ReactionErrorEstimator<dim, LA>::enable_contact(const bool on)
  {
    Assert(!on || make_contact, ExcInternalError());
    contact_on = on;
  }

  template <int dim, class LA>
  void
  ReactionErrorEstimator<dim, LA>::set_goal_weights(
    const std::vector<double> &weights)
  {
    goal_weights = weights;
  }

  template <int dim, class LA>
  IndexSet
  ReactionErrorEstimator<dim, LA>::contact_dofs() const
  {
    return contact ? contact->surface_dof_set() :
                     IndexSet(dof_handler.n_dofs());
  }

  template <int dim, class LA>
  void
  ReactionErrorEstimator<dim, LA>::reinit()
  {
    Timer timer;
    contact.reset();
    dof_handler.distribute_dofs(fe);
    vertex_dofs.distribute_dofs(FE_Q<dim>(1));
    hanging.clear();
    hanging.reinit(DoFTools::extract_locally_relevant_dofs(dof_handler));
    DoFTools::make_hanging_node_constraints(dof_handler, hanging);
    hanging.close();
    if (make_contact)
      contact = make_contact(dof_handler);
    last_cost            = EstimateCost();
    last_cost.dofs       = dof_handler.n_dofs();
    last_cost.setup_time = timer.wall_time();
  }

  template <int dim, class LA>
  const DoFHandler<dim> &
  ReactionErrorEstimator<dim, LA>::enriched() const
  {
    return dof_handler;
  }

  template <int dim, class LA>
  const GoalEstimate &
  ReactionErrorEstimator<dim, LA>::energy() const
  {
    return energy_estimate;
  }

  template <int dim, class LA>
  const std::vector<GoalEstimate> &
  ReactionErrorEstimator<dim, LA>::functionals() const
  {
    return functional_estimates;
  }

  template <int dim, class LA>
  const EstimateCost &
  ReactionErrorEstimator<dim, LA>::cost() const
  {
    return last_cost;
  }

  template <int dim, class LA>
  std::vector<GoalEstimate>
  ReactionErrorEstimator<dim, LA>::estimate(
    const VectorType                   &u_h,
    const AffineConstraints<double>    &constraints,
    const IndexSet                     &relevant,
    const std::vector<VectorType>      &lifts,
    const std::vector<double>          &values,
    const VectorType                   *boundary_data,
    const std::vector<StateFunctional> &functionals,
    const bool                          converge)
  {
    AssertDimension(lifts.size(), values.size());
    Timer           timer;
    const IndexSet &owned           = dof_handler.locally_owned_dofs();
    const auto      vector_of_space = [&](const bool with_ghosts) {
      VectorType v;
      if constexpr (LA::distributed)
        {
          if (with_ghosts)
            v.reinit(owned, relevant, dof_handler.get_communicator());
          else
            v.reinit(owned, dof_handler.get_communicator());
        }
      else
        v.reinit(dof_handler.n_dofs());
      return v;
    };

    // u_h in the enriched space, cell by cell: exact, Q_p lies in Q_{p+1}
    const FiniteElement<dim> &fe_primal = primal.get_fe();
    FullMatrix<double>        interpolation(fe.n_dofs_per_cell(),
                                     fe_primal.n_dofs_per_cell());
    FETools::get_interpolation_matrix(fe_primal, fe, interpolation);
    VectorType     u = vector_of_space(false);
    Vector<double> local_primal(fe_primal.n_dofs_per_cell()),
      local(fe.n_dofs_per_cell());
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    for (const auto &cell : primal.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_values(u_h, local_primal);
          interpolation.vmult(local, local_primal);
          const typename DoFHandler<dim>::active_cell_iterator enriched_cell(
            &dof_handler.get_triangulation(),
            cell->level(),
            cell->index(),
            &dof_handler);
          enriched_cell->get_dof_indices(dofs);
          for (unsigned int i = 0; i < dofs.size(); ++i)
            if (owned.is_element(dofs[i]))
              u(dofs[i]) = local(i);
        }
    u.compress(VectorOperation::insert);
    hanging.distribute(u);
    // u_h is admissible at its own quadrature points, not always at the
    // enriched space's between them (near a bite end, after refinement:
    // det F = -0.012 at Q3's points, -0.60 at Q4's, on the contact scene's
    // eighth goal-oriented cycle from the graded mesh, where every Newton
    // step stayed inverted and the estimate fell back to first order).
    // Such cells are made d-linear from their vertices, as a state carried
    // to a refined mesh is (admissible_state.h), and Newton starts there.
    const QGauss<dim> quadrature(fe.degree + 1);
    {
      VectorType ghost          = vector_of_space(true);
      last_cost.flattened_cells = flatten_inverted_cells<dim, VectorType>(
                                    mapping,
                                    dof_handler,
                                    quadrature,
                                    constraints,
                                    hanging,
                                    [&]() -> const VectorType & {
                                      ghost = u;
                                      return ghost;
                                    },
                                    u)
                                    .cells;
    }

    // the lifts (and the boundary data) with their hanging nodes resolved,
    // and ghosted
    std::vector<VectorType> resolved(lifts), ghosted(lifts.size());
    if (boundary_data != nullptr)
      resolved.push_back(*boundary_data);
    ghosted.resize(resolved.size());
    for (unsigned int k = 0; k < resolved.size(); ++k)
      {
        hanging.distribute(resolved[k]);
        ghosted[k] = vector_of_space(true);
        ghosted[k] = resolved[k];
      }
    last_cost.setup_time += timer.wall_time();

    // the tangent at u_h and the loads -K l_k of the dual problems
    timer.restart();
    EquilibriumSystem<dim, LA> system(dof_handler, quadrature, material);
    system.set_small_strain(small_strain);
    system.set_body_force(body_force);
    system.set_regions(laws);
    system.set_contact(contact.get());
    system.enable_contact(contact_on);
    system.reinit(constraints, nullptr, &relevant);
    std::vector<VectorType> loads;
    const StateSummary      at_u_h =
      system.assemble_with_lifts(u, constraints, ghosted, loads);
    last_cost.assembly_time = timer.wall_time();

    // one factorisation; back substitutions for the enriched Newton
    // correction of u_h and for every goal's dual problem
    timer.restart();
    // directly whenever the primal problem is solved directly: on the
    // enriched space AMG-CG is slow (1.83M Q3 DoFs in 2D: 127 s per solve,
    // against 36 s for 8 solves by CHOLMOD in 6.5 GB)
    Parameters::LinearSolver settings = solver_parameters;
    settings.direct_limit             = static_cast<unsigned int>(
      std::min(4e9,
               double(settings.direct_limit_in(dim)) * dof_handler.n_dofs() /
                 primal.n_dofs()));
    linear_solver.configure(settings, mapping, dof_handler, LA::distributed);
    // the Newton step's load: the residual, and the boundary data's lift
    loads.insert(loads.begin(), system.rhs);
    if (boundary_data != nullptr)
      {
        loads[0] += loads.back();
        loads.pop_back();
      }
    std::vector<VectorType> z(loads.size(), vector_of_space(false));
    linear_solver.solve_many(system.tangent, z, loads);
    last_cost.solve_time = timer.wall_time();

    // the enriched state u_{p+1}: Newton on the Q_{p+1} problem from u_h,
    // its first step du on the dual problems' factorisation.  One step is
    // second-order close, but where the step is large (near the bite ends,
    // with contact) its remainder is not small: on the contact scene's
    // graded mesh the state after one step gave 72% of
    // Q_{p+1}(u_{p+1}) - Q_h(u_h) (the problem solved in Q3: -1.625 N/m,
    // the one-step estimate -1.173 N/m), and the extrapolation in degree
    // amplifies such errors.  Each further step factorises the enriched
    // tangent, assembled with the forces of the state it starts from; a
    // step that inverts an element or does not lower the residual is
    // halved (a damped Newton).
    timer.restart();
    const VectorType force_at_u_h    = system.internal_force;
    VectorType       corrected_state = u;
    if (boundary_data != nullptr)
      corrected_state += resolved.back();
    constraints.distribute(z[0]);
    const double scale = std::max(force_at_u_h.l2_norm(), 1e-300);
    // the influence functions w_k = l_k + z_k
    for (unsigned int k = 0; k < lifts.size(); ++k)
      {
        constraints.distribute(z[k + 1]);
        z[k + 1] += resolved[k];
      }
    const auto goals = [&]() {
      std::vector<double> g(lifts.size());
      for (unsigned int k = 0; k < lifts.size(); ++k)
        g[k] = system.internal_force * z[k + 1];
      return g;
    };
    // Newton stops where the goals change by less than 1e-3 of the
    // largest estimate from one step to the next (quadratic convergence:
    // the last change bounds the error left), or the residual is 1e-8 of
    // the internal forces
    constexpr unsigned int max_enriched_steps = 8;
    constexpr double       tolerance = 1e-8, goal_tolerance = 1e-3;
    double                 residual = system.rhs.l2_norm();
    StateSummary           summary  = at_u_h;
    VectorType             step     = z[0], trial;
    bool                   moved    = false;
    std::vector<double>    last_goals;
    // u_h may be the enriched solution already (a field the primal space
    // holds exactly)
    const bool at_solution = residual <= tolerance * scale;
    bool       settled     = at_solution;
    for (unsigned int it = 0; it < max_enriched_steps && !settled; ++it)
      {
        // the next step's tangent with the trial's forces
        const bool with_tangent = converge && it + 1 < max_enriched_steps;
        double     alpha        = 1;
        bool       taken        = false;
        for (unsigned int halving = 0; halving < 10 && !taken;
             ++halving, alpha *= 0.5)
          {
            trial = corrected_state;
            trial.add(alpha, step);
            const StateSummary s =
              system.assemble(trial, constraints, with_tangent);
            const double r = system.rhs.l2_norm();
            if (!s.inverted() && r < residual)
              {
                taken    = true;
                summary  = s;
                residual = r;
              }
          }
        if (!taken)
          {
            // the forces of the last state taken again (a trial was
            // assembled last); with none taken, the first-order estimate
            // at u_h
            system.assemble(moved ? corrected_state : u, constraints, false);
            break;
          }
        corrected_state.swap(trial);
        moved = true;
        ++last_cost.newton_steps;
        const std::vector<double> g      = goals();
        double                    change = 0, size = 1e-12 * scale;
        for (unsigned int k = 0; k < g.size(); ++k)
          {
            size = std::max(size, std::abs(g[k] - values[k]));
            if (!last_goals.empty())
              change = std::max(change, std::abs(g[k] - last_goals[k]));
          }
        settled = residual <= tolerance * scale ||
                  (!last_goals.empty() && change <= goal_tolerance * size);
        last_goals = g;
        if (settled || !with_tangent)
          break;
        step = vector_of_space(false);
        linear_solver.solve(system.tangent, step, system.rhs, 0, true);
        constraints.distribute(step);
      }
    last_cost.first_order = !moved && !at_solution;
    last_cost.converged   = settled;
    last_cost.assembly_time += timer.wall_time();

    // corrected value R(u_{p+1})(l + z): the raw internal force (reactions
    // at the constrained DoFs) against the enriched influence function,
    // the enriched solution's reaction (R(u_{p+1})(z) = 0 for admissible z)
    std::vector<GoalEstimate> estimates(lifts.size());
    VectorType                sum = vector_of_space(false);
    for (unsigned int k = 0; k < lifts.size(); ++k)
      {
        const VectorType &w = z[k + 1];
        estimates[k].value  = values[k];
        estimates[k].error  = (system.internal_force * w) - values[k];
        estimates[k].first_order_error = (force_at_u_h * w) - values[k];
        Assert(goal_weights.empty() || goal_weights.size() == lifts.size(),
               ExcDimensionMismatch(goal_weights.size(), lifts.size()));
        sum.add(goal_weights.empty() ? 1.0 : goal_weights[k], w);
      }
    influence = vector_of_space(true);
    influence = sum;

    // the energy and the functionals along the change u_{p+1} - u_h.
    // The potential energy: its derivative, the residual, vanishes on the
    // enriched problem's admissible fields at its solution, so that the
    // state's error enters at fourth order (the strain energy alone has
    // the dead loads' derivative).  Its first-order value: the
    // trapezoidal rule of the forces at both ends.
    VectorType change = corrected_state;
    change -= u;
    energy_estimate.value             = at_u_h.energy + at_u_h.load_potential;
    energy_estimate.first_order_error = 0.5 * (force_at_u_h * change);
    if (!last_cost.first_order)
      energy_estimate.first_order_error +=
        0.5 * (system.internal_force * change);
    energy_estimate.error =
      last_cost.first_order ?
        energy_estimate.first_order_error :
        summary.energy + summary.load_potential - energy_estimate.value;
    functional_estimates.assign(functionals.size(), GoalEstimate());
    if (!functionals.empty())
      {
        VectorType at_u = vector_of_space(true), at_step = at_u;
        at_u    = u;
        at_step = corrected_state;
        for (unsigned int k = 0; k < functionals.size(); ++k)
          {
            GoalEstimate &e = functional_estimates[k];
            e.value         = functionals[k](dof_handler, at_u);
            e.error         = functionals[k](dof_handler, at_step) - e.value;
            e.first_order_error = e.error;
          }
      }

    // the contact forces at u_h alone, for the indicators
    contact_force = VectorType();
    if (contact_on)
      {
        VectorType u_read = vector_of_space(true),
                   force  = vector_of_space(false),
                   unused = vector_of_space(false);
        u_read            = u;
        contact->assemble(
          u_read, constraints, false, false, system.tangent, unused, force);
        force.compress(VectorOperation::add);
        contact_force = vector_of_space(true);
        contact_force = force;
      }
    return estimates;
  }

  template <int dim, class LA>
  Vector<float>
  ReactionErrorEstimator<dim, LA>::cell_indicators(
    const VectorType &u_h_primal) const
  {
    using Std = Physics::Elasticity::StandardTensors<dim>;
    const FiniteElement<dim> &fe_primal = primal.get_fe();
    const Triangulation<dim> &tria      = dof_handler.get_triangulation();
    // I_h: enriched -> primal -> enriched, cell by cell (the Q_p nodes are
    // shared, so I_h w is continuous)
    FullMatrix<double> up(fe.n_dofs_per_cell(), fe_primal.n_dofs_per_cell()),
      down(fe_primal.n_dofs_per_cell(), fe.n_dofs_per_cell());
    FETools::get_interpolation_matrix(fe_primal, fe, up);
    FETools::get_interpolation_matrix(fe, fe_primal, down);

    const QGauss<dim>                quadrature(fe.degree + 2);
    FEValues<dim>                    values(mapping,
                         fe,
                         quadrature,
                         update_values | update_gradients | update_JxW_values |
                           update_quadrature_points);
    FEValues<dim>                    vertex_values(mapping,
                                vertex_dofs.get_fe(),
                                quadrature,
                                update_values | update_gradients);
    FEValues<dim>                    primal_values(mapping,
                                fe_primal,
                                quadrature,
                                update_gradients);
    const FEValuesExtractors::Vector displacement(0);
    const unsigned int               n_q = quadrature.size();
    std::vector<Tensor<2, dim>>      grad_u(n_q), grad_v(n_q);
    std::vector<Tensor<1, dim>>      v(n_q);
    Vector<double>                   w(fe.n_dofs_per_cell()),
      w_primal(fe_primal.n_dofs_per_cell()), difference(fe.n_dofs_per_cell());
    std::vector<types::global_dof_index> vertex_indices(
      vertex_dofs.get_fe().n_dofs_per_cell()),
      enriched_indices(fe.n_dofs_per_cell());
    // the contact forces' DoFs, each counted once (by its owner)
    const IndexSet   &owned_enriched = dof_handler.locally_owned_dofs();
    std::vector<bool> counted(contact_force.size() > 0 ? dof_handler.n_dofs() :
                                                         0);

    // eta_i and n_i at the vertices, summed over the cells (and ranks)
    const IndexSet &owned = vertex_dofs.locally_owned_dofs();
    const IndexSet  relevant =
      DoFTools::extract_locally_relevant_dofs(vertex_dofs);
    VectorType eta, count;
    if constexpr (LA::distributed)
      {
        eta.reinit(owned, relevant, vertex_dofs.get_communicator(), true);
        count.reinit(owned, relevant, vertex_dofs.get_communicator(), true);
      }
    else
      {
        eta.reinit(vertex_dofs.n_dofs());
        count.reinit(vertex_dofs.n_dofs());
      }
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const typename DoFHandler<dim>::active_cell_iterator primal_cell(
            &tria, cell->level(), cell->index(), &primal),
            vertex_cell(&tria, cell->level(), cell->index(), &vertex_dofs);
          values.reinit(cell);
          vertex_values.reinit(vertex_cell);
          primal_values.reinit(primal_cell);
          const Material<dim>          &law = law_of(material, laws, cell);
          const SymmetricTensor<4, dim> C0 =
            law.evaluate(Tensor<2, dim>(Std::I)).D;
          cell->get_dof_values(influence, w);
          down.vmult(w_primal, w);
          up.vmult(difference, w_primal);
          difference.sadd(-1, 1, w); // w - I_h w
          for (unsigned int q = 0; q < n_q; ++q)
            {
              v[q]      = Tensor<1, dim>();
              grad_v[q] = Tensor<2, dim>();
              for (unsigned int j = 0; j < difference.size(); ++j)
                {
                  v[q] += difference(j) * values[displacement].value(j, q);
                  grad_v[q] +=
                    difference(j) * values[displacement].gradient(j, q);
                }
            }
          primal_values[displacement].get_function_gradients(u_h_primal,
                                                             grad_u);
          vertex_cell->get_dof_indices(vertex_indices);
          std::vector<double> cell_eta(vertex_indices.size()),
            ones(vertex_indices.size(), 1.0);
          for (unsigned int i = 0; i < vertex_indices.size(); ++i)
            {
              double eta_i = 0;
              for (unsigned int q = 0; q < n_q; ++q)
                {
                  const Tensor<2, dim> F = Std::I + grad_u[q];
                  if (!(determinant(F) > 0))
                    continue;
                  const Tensor<2, dim> P =
                    small_strain ? Tensor<2, dim>(C0 * symmetrize(grad_u[q])) :
                                   F * Tensor<2, dim>(law.evaluate(F).S);
                  const double         phi = vertex_values.shape_value(i, q);
                  const Tensor<2, dim> grad_phi_v =
                    phi * grad_v[q] +
                    outer_product(v[q], vertex_values.shape_grad(i, q));
                  double r = scalar_product(P, grad_phi_v);
                  if (body_force != nullptr)
                    r -= body_force->value(values.quadrature_point(q)) * v[q] *
                         phi;
                  eta_i += r * values.JxW(q);
                }
              cell_eta[i] = eta_i;
            }
          // the contact forces against the nodal interpolant of
          // phi_i (w - I_h w)
          if (!counted.empty())
            {
              cell->get_dof_indices(enriched_indices);
              for (unsigned int j = 0; j < enriched_indices.size(); ++j)
                {
                  const types::global_dof_index g = enriched_indices[j];
                  if (counted[g] || !owned_enriched.is_element(g) ||
                      contact_force(g) == 0)
                    continue;
                  counted[g] = true;
                  for (unsigned int i = 0; i < vertex_indices.size(); ++i)
                    cell_eta[i] += contact_force(g) * difference(j) *
                                   vertex_dofs.get_fe().shape_value(
                                     i, fe.unit_support_point(j));
                }
            }
          eta.add(vertex_indices, cell_eta);
          count.add(vertex_indices, ones);
        }
    eta.compress(VectorOperation::add);
    count.compress(VectorOperation::add);
    VectorType eta_read, count_read;
    if constexpr (LA::distributed)
      {
        eta_read.reinit(owned, relevant, vertex_dofs.get_communicator());
        count_read.reinit(owned, relevant, vertex_dofs.get_communicator());
      }
    eta_read   = eta;
    count_read = count;

    Vector<float> indicators(tria.n_active_cells());
    for (const auto &cell : vertex_dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(vertex_indices);
          double sum = 0;
          for (const auto i : vertex_indices)
            sum += std::abs(eta_read(i)) / count_read(i);
          indicators[cell->active_cell_index()] = sum;
        }
    return indicators;
  }

  template class ReactionErrorEstimator<2, SerialAlgebra>;
  template class ReactionErrorEstimator<3, SerialAlgebra>;
  template class ReactionErrorEstimator<2, DistributedAlgebra>;
  template class ReactionErrorEstimator<3, DistributedAlgebra>;
} // namespace Suture
