#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/timer.h>
#include <deal.II/base/work_stream.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/filtered_iterator.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/physics/elasticity/standard_tensors.h>

#include <suture/assembly/equilibrium.h>

#include <algorithm>
#include <cmath>

namespace Suture
{
  using namespace dealii;

  namespace
  {
    /**
     * min(a, b), NaN once either is: a state that is not finite counts as
     * inverted (std::min drops a NaN in its second argument).
     */
    double
    min_keeping_nan(const double a, const double b)
    {
      return std::isnan(b) ? b : std::min(a, b);
    }

    /**
     * Largest and smallest eigenvalue of a symmetric tensor, closed form
     * (robust at repeated eigenvalues, e.g. C = I).
     */
    std::pair<double, double>
    extreme_eigenvalues(const SymmetricTensor<2, 2> &A)
    {
      const double m = 0.5 * (A[0][0] + A[1][1]);
      const double r = std::hypot(0.5 * (A[0][0] - A[1][1]), A[0][1]);
      return {m + r, m - r};
    }

    std::pair<double, double>
    extreme_eigenvalues(const SymmetricTensor<2, 3> &A)
    {
      const double p1 =
        A[0][1] * A[0][1] + A[0][2] * A[0][2] + A[1][2] * A[1][2];
      if (p1 == 0)
        return {std::max({A[0][0], A[1][1], A[2][2]}),
                std::min({A[0][0], A[1][1], A[2][2]})};
      const double q  = trace(A) / 3;
      const double p2 = (A[0][0] - q) * (A[0][0] - q) +
                        (A[1][1] - q) * (A[1][1] - q) +
                        (A[2][2] - q) * (A[2][2] - q) + 2 * p1;
      const double p   = std::sqrt(p2 / 6);
      const double r   = std::clamp(determinant(SymmetricTensor<2, 3>(
                                    (A - q * unit_symmetric_tensor<3>()) / p)) /
                                    2,
                                  -1.0,
                                  1.0);
      const double phi = std::acos(r) / 3;
      return {q + 2 * p * std::cos(phi),
              q + 2 * p * std::cos(phi + 2 * M_PI / 3)};
    }
  } // namespace

  template <int dim, class LA>
  EquilibriumSystem<dim, LA>::EquilibriumSystem(
    const DoFHandler<dim> &dof_handler,
    const Quadrature<dim> &quadrature,
    const Material<dim>   &material)
    : dof_handler(dof_handler)
    , quadrature(quadrature)
    , material(material)
  {}

  template <int dim, class LA>
  MPI_Comm
  EquilibriumSystem<dim, LA>::get_communicator() const
  {
    return dof_handler.get_communicator();
  }

  template <int dim, class LA>
  void
  EquilibriumSystem<dim, LA>::reinit(
    const AffineConstraints<double> &constraints,
    const AffineConstraints<double> *without_ties,
    const IndexSet                  *relevant)
  {
    Assert(!LA::distributed || relevant != nullptr, ExcInternalError());
    pattern_constraints.copy_from(constraints);
    pattern_without_ties.clear();
    if (without_ties != nullptr)
      pattern_without_ties.copy_from(*without_ties);
    if constexpr (LA::distributed)
      {
        const IndexSet &owned = dof_handler.locally_owned_dofs();
        const MPI_Comm  comm  = get_communicator();
        this->relevant        = *relevant;
        rhs.reinit(owned, comm);
        internal_force.reinit(owned, comm);
        ghosted.reinit(owned, *relevant, comm);
      }
    else
      {
        rhs.reinit(dof_handler.n_dofs());
        internal_force.reinit(dof_handler.n_dofs());
      }
    // the faces near each other in the reference state (zero displacement,
    // ghosted in the distributed case)
    contact_pairs.clear();
    if (contact != nullptr)
      contact->add_nearby_faces(LA::distributed ? ghosted : rhs, contact_pairs);
    build_tangent_pattern();
  }

  template <int dim, class LA>
  void
  EquilibriumSystem<dim, LA>::build_tangent_pattern()
  {
    tangent.clear();
    // Any subset of the lines of the constraints may be active in a step (a
    // stitch not yet tied leaves its DoF free), so a cell couples every
    // pair of its DoFs and of the DoFs they are constrained to: the union of
    // the patterns of all subsets.  Distributed: the rows of the relevant
    // DoFs, those of other ranks then sent to their owners.
    DynamicSparsityPattern               dsp = LA::distributed ?
                                                 DynamicSparsityPattern(relevant) :
                                                 DynamicSparsityPattern(dof_handler.n_dofs());
    std::vector<types::global_dof_index> dofs, coupled;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          dofs.resize(cell->get_fe().n_dofs_per_cell());
          cell->get_dof_indices(dofs);
          coupled = dofs;
          for (const auto *c : {&pattern_constraints, &pattern_without_ties})
            for (const auto d : dofs)
              if (const auto *entries = c->get_constraint_entries(d))
                for (const auto &e : *entries)
                  coupled.push_back(e.first);
          std::sort(coupled.begin(), coupled.end());
          coupled.erase(std::unique(coupled.begin(), coupled.end()),
                        coupled.end());
          for (const auto i : coupled)
            dsp.add_entries(i, coupled.begin(), coupled.end(), true);
        }
    if (contact != nullptr)
      contact->add_couplings(dsp, pattern_constraints, contact_pairs);
    if constexpr (LA::distributed)
      {
        const IndexSet &owned = dof_handler.locally_owned_dofs();
        const MPI_Comm  comm  = get_communicator();
        SparsityTools::distribute_sparsity_pattern(dsp, owned, comm, relevant);
        tangent.reinit(owned, owned, dsp, comm);
      }
    else
      {
        sparsity.copy_from(dsp);
        tangent.reinit(sparsity);
      }
  }

  template <int dim, class LA>
  void
  EquilibriumSystem<dim, LA>::set_body_force(
    const TensorFunction<1, dim> *body_force)
  {
    this->body_force = body_force;
  }

  template <int dim, class LA>
  void
  EquilibriumSystem<dim, LA>::set_tractions(
    const std::map<types::boundary_id, const TensorFunction<1, dim> *>
      *tractions)
  {
    this->tractions = tractions;
  }

  template <int dim, class LA>
  void
  EquilibriumSystem<dim, LA>::set_pressures(
    const std::map<types::boundary_id, const Function<dim> *> *pressures)
  {
    this->pressures = pressures;
  }

  template <int dim, class LA>
  bool
  EquilibriumSystem<dim, LA>::has_follower_loads() const
  {
    return pressures != nullptr && !pressures->empty();
  }

  template <int dim, class LA>
  void
  EquilibriumSystem<dim, LA>::set_regions(
    const std::vector<const Material<dim> *> *laws)
  {
    this->laws = laws;
  }

  template <int dim, class LA>
  void
  EquilibriumSystem<dim, LA>::set_small_strain(const bool small_strain)
  {
    this->small_strain = small_strain;
  }

  template <int dim, class LA>
  void
  EquilibriumSystem<dim, LA>::set_mixed(
    const DilatationProjection<dim> *projection)
  {
    mixed = projection;
  }

  template <int dim, class LA>
  void
  EquilibriumSystem<dim, LA>::set_contact(const ContactPair<dim> *contact)
  {
    this->contact = contact;
    contact_on    = contact != nullptr;
  }

  template <int dim, class LA>
  void
  EquilibriumSystem<dim, LA>::enable_contact(const bool on)
  {
    Assert(!on || contact != nullptr, ExcInternalError());
    contact_on = on;
  }

  template <int dim, class LA>
  void
  EquilibriumSystem<dim, LA>::set_convex_contact(const bool convex)
  {
    convex_contact = convex;
  }

  template <int dim, class LA>
  bool
  EquilibriumSystem<dim, LA>::contact_enabled() const
  {
    return contact_on;
  }

  template <int dim, class LA>
  double
  EquilibriumSystem<dim, LA>::contact_time() const
  {
    return contact_seconds;
  }

  template <int dim, class LA>
  unsigned int
  EquilibriumSystem<dim, LA>::contact_pattern_growths() const
  {
    return pattern_growths;
  }

  namespace
  {
    /** Per-thread work space of the assembly (WorkStream's scratch). */
    template <int dim>
    struct AssemblyScratch
    {
      AssemblyScratch(const Mapping<dim>       &mapping,
                      const FiniteElement<dim> &fe,
                      const Quadrature<dim>    &quadrature,
                      const UpdateFlags         flags,
                      const FullMatrix<double> &psi)
        : flags(flags)
        , fe_values(mapping, fe, quadrature, flags)
        , face_values(mapping,
                      fe,
                      QGauss<dim - 1>(fe.degree + 1),
                      update_values | update_gradients |
                        update_quadrature_points | update_JxW_values |
                        update_normal_vectors)
        , grad_u(quadrature.size())
        , u_values(quadrature.size())
        , face_u(face_values.n_quadrature_points)
        , face_grad_u(face_values.n_quadrature_points)
        , grad_phi(fe.n_dofs_per_cell())
        , dE(fe.n_dofs_per_cell())
        , D_dE(fe.n_dofs_per_cell())
        , psi(psi)
        , B(psi.n(), fe.n_dofs_per_cell())
        , MinvB(psi.n(), fe.n_dofs_per_cell())
        , J_q(quadrature.size())
        , JxW_q(quadrature.size())
      {}

      // the flags asked for, not fe_values' extended set: FEValues with
      // more flags takes other arithmetic paths, and every thread's copy
      // must give the same bits as the original
      AssemblyScratch(const AssemblyScratch &o)
        : AssemblyScratch(o.fe_values.get_mapping(),
                          o.fe_values.get_fe(),
                          o.fe_values.get_quadrature(),
                          o.flags,
                          o.psi)
      {}

      const UpdateFlags           flags;
      FEValues<dim>               fe_values;
      FEFaceValues<dim>           face_values;
      std::vector<Tensor<2, dim>> grad_u;
      /** u at the quadrature points of the cell and of a face */
      std::vector<Tensor<1, dim>> u_values, face_u;
      /** Grad u at a face's quadrature points (follower pressures) */
      std::vector<Tensor<2, dim>> face_grad_u;
      // per shape function at one point: Grad phi_i, dE_i, D : dE_i
      std::vector<Tensor<2, dim>>          grad_phi;
      std::vector<SymmetricTensor<2, dim>> dE, D_dE;
      // mixed: the pressure modes at the quadrature points, the cell's
      // projected pressure p~, inverse mode mass matrix and
      // B_ki = int psi_k J C^-1 : dE_i
      const FullMatrix<double> psi;
      FullMatrix<double>       mass_inverse, B, MinvB;
      Vector<double>           pressure;
      std::vector<double>      J_q, JxW_q;
    };

    /** One cell's contribution (WorkStream's copy data). */
    struct AssemblyCopy
    {
      explicit AssemblyCopy(const unsigned int n_dofs)
        : cell_matrix(n_dofs, n_dofs)
        , cell_force(n_dofs)
        , dof_indices(n_dofs)
      {}
      FullMatrix<double>                   cell_matrix;
      Vector<double>                       cell_force;
      std::vector<types::global_dof_index> dof_indices;
      StateSummary                         summary;
    };

    /** What a cell's assembly reads besides its scratch: the law and the
     * model's options. */
    template <int dim>
    struct CellModel
    {
      const Material<dim>             &material;
      const DilatationProjection<dim> *mixed;
      const TensorFunction<1, dim>    *body_force;
      const std::map<types::boundary_id, const TensorFunction<1, dim> *>
        *tractions;
      /** follower pressures on the deformed faces by boundary id */
      const std::map<types::boundary_id, const Function<dim> *> *pressures;
      /** the law of each material id (nullptr: material everywhere) */
      const std::vector<const Material<dim> *> *laws;
      const bool                                small_strain;
      const bool                                with_tangent;
      /** small strain: the law's tangent at the reference state */
      const SymmetricTensor<4, dim> C0;
    };

    /**
     * The stress, tangent and energy at a point with displacement gradient
     * @p grad_u and F = I + grad_u (det F > 0), with the mixed pressure
     * @p p of the cell's bulk modulus @p kappa; the stretches and strain go
     * into @p summary.
     */
    template <int dim>
    MaterialState<dim>
    point_state(const CellModel<dim>          &m,
                const Material<dim>           &law,
                const SymmetricTensor<4, dim> &C0,
                const Tensor<2, dim>          &grad_u,
                const Tensor<2, dim>          &F,
                const double                   p,
                const double                   kappa,
                StateSummary                  &summary)
    {
      const SymmetricTensor<2, dim> C = symmetrize(transpose(F) * F);
      const auto [c_max, c_min]       = extreme_eigenvalues(C);
      summary.min_stretch = std::min(summary.min_stretch, std::sqrt(c_min));
      summary.max_stretch = std::max(summary.max_stretch, std::sqrt(c_max));
      summary.max_strain  = std::max({summary.max_strain,
                                      std::abs(0.5 * (c_max - 1)),
                                      std::abs(0.5 * (c_min - 1))});
      MaterialState<dim> state;
      if (m.small_strain)
        {
          const SymmetricTensor<2, dim> eps = symmetrize(grad_u);
          state.D                           = C0;
          state.S                           = C0 * eps;
          state.energy                      = 0.5 * (state.S * eps);
        }
      else
        state = law.evaluate(F);
      if (m.mixed != nullptr)
        {
          add_pressure(state, F, p);
          state.energy += p * p / (2 * kappa);
        }
      return state;
    }

    /**
     * Call @p action(load) on @p face reinitialised to every boundary face
     * of @p cell whose boundary id @p loads maps to a load.
     */
    template <int dim, class Loads, class Action>
    void
    for_loaded_faces(const Loads &loads,
                     const typename DoFHandler<dim>::active_cell_iterator &cell,
                     FEFaceValues<dim>                                    &face,
                     const Action &action)
    {
      if (!cell->at_boundary())
        return;
      for (const unsigned int f : cell->face_indices())
        if (cell->face(f)->at_boundary())
          if (const auto load = loads.find(cell->face(f)->boundary_id());
              load != loads.end())
            {
              face.reinit(cell, f);
              action(*load->second);
            }
    }

    /**
     * Dead tractions t on the cell's boundary faces: f_ext = int t . phi_i
     * dA over the reference faces, their potential and resultant.
     */
    template <int dim, class VectorType>
    void
    add_dead_tractions(
      const CellModel<dim>                                 &m,
      const typename DoFHandler<dim>::active_cell_iterator &cell,
      const VectorType                                     &u,
      AssemblyScratch<dim>                                 &s,
      AssemblyCopy                                         &c)
    {
      const FEValuesExtractors::Vector displacement(0);
      FEFaceValues<dim>               &face   = s.face_values;
      const unsigned int               n_dofs = face.get_fe().n_dofs_per_cell();
      for_loaded_faces(
        *m.tractions, cell, face, [&](const TensorFunction<1, dim> &t) {
          face[displacement].get_function_values(u, s.face_u);
          for (unsigned int q = 0; q < face.n_quadrature_points; ++q)
            {
              const Tensor<1, dim> traction = t.value(face.quadrature_point(q));
              const double         JxW      = face.JxW(q);
              for (unsigned int i = 0; i < n_dofs; ++i)
                c.cell_force(i) -=
                  traction * face[displacement].value(i, q) * JxW;
              c.summary.load_potential -= traction * s.face_u[q] * JxW;
              for (unsigned int d = 0; d < dim; ++d)
                c.summary.applied_force[d] += traction[d] * JxW;
            }
        });
    }

    /**
     * Follower pressures p on the cell's boundary faces: the nominal
     * traction t0 = -p J F^-T N on the reference face (N its outward
     * normal), whose force is part of f_ext, and its consistent tangent,
     * -d(f_ext)/du with d(J F^-T)[Grad du] = J tr(F^-1 Grad du) F^-T
     * - J F^-T (Grad du)^T F^-T: a non-symmetric load stiffness.
     */
    template <int dim, class VectorType>
    void
    add_follower_pressures(
      const CellModel<dim>                                 &m,
      const typename DoFHandler<dim>::active_cell_iterator &cell,
      const VectorType                                     &u,
      AssemblyScratch<dim>                                 &s,
      AssemblyCopy                                         &c)
    {
      using Std = Physics::Elasticity::StandardTensors<dim>;
      const FEValuesExtractors::Vector displacement(0);
      FEFaceValues<dim>               &face   = s.face_values;
      const unsigned int               n_dofs = face.get_fe().n_dofs_per_cell();
      for_loaded_faces(
        *m.pressures, cell, face, [&](const Function<dim> &pressure) {
          face[displacement].get_function_gradients(u, s.face_grad_u);
          for (unsigned int q = 0; q < face.n_quadrature_points; ++q)
            {
              const Tensor<2, dim> F     = Std::I + s.face_grad_u[q];
              const double         J     = determinant(F);
              const Tensor<2, dim> FinvT = transpose(invert(F));
              const Tensor<1, dim> n0    = FinvT * face.normal_vector(q);
              const double         p = pressure.value(face.quadrature_point(q));
              const double         JxW = face.JxW(q);
              const Tensor<1, dim> t0  = -p * J * n0;
              for (unsigned int d = 0; d < dim; ++d)
                c.summary.applied_force[d] += t0[d] * JxW;
              for (unsigned int i = 0; i < n_dofs; ++i)
                c.cell_force(i) -= t0 * face[displacement].value(i, q) * JxW;
              if (!m.with_tangent)
                continue;
              for (unsigned int j = 0; j < n_dofs; ++j)
                {
                  const Tensor<2, dim> G = face[displacement].gradient(j, q);
                  // d(t0)[phi_j] = -p (J tr(F^-1 G) n0 - J F^-T G^T n0)
                  const Tensor<1, dim> dt0 = -p * J *
                                             (trace(transpose(FinvT) * G) * n0 -
                                              FinvT * (transpose(G) * n0));
                  for (unsigned int i = 0; i < n_dofs; ++i)
                    c.cell_matrix(i, j) -=
                      dt0 * face[displacement].value(i, q) * JxW;
                }
            }
        });
    }

    /** One cell's internal force, tangent and state summary into @p c. */
    template <int dim, class VectorType>
    void
    assemble_cell(const CellModel<dim>                                 &m,
                  const typename DoFHandler<dim>::active_cell_iterator &cell,
                  const VectorType                                     &u,
                  AssemblyScratch<dim>                                 &s,
                  AssemblyCopy                                         &c)
    {
      using Std = Physics::Elasticity::StandardTensors<dim>;
      const FEValuesExtractors::Vector displacement(0);
      FEValues<dim>                   &fe_values = s.fe_values;
      const FiniteElement<dim>        &fe        = fe_values.get_fe();
      const unsigned int               n_dofs    = fe.n_dofs_per_cell();
      const unsigned int               n_q = fe_values.n_quadrature_points;
      const unsigned int n_modes = m.mixed != nullptr ? m.mixed->n_modes() : 0;
      const auto         component = [&](const unsigned int i) {
        return fe.system_to_component_index(i).first;
      };
      // the cell's region ('Scene/Regions'), or the one law of the run
      const Material<dim> &law = law_of(m.material, m.laws, cell);
      const double         kappa =
        m.mixed != nullptr ? m.mixed->bulk_modulus(cell->material_id()) : 0;
      const SymmetricTensor<4, dim> C0 =
        (m.laws != nullptr && m.small_strain) ?
          law.evaluate(Tensor<2, dim>(unit_symmetric_tensor<dim>())).D :
          m.C0;
      fe_values.reinit(cell);
      cell->get_dof_indices(c.dof_indices);
      fe_values[displacement].get_function_gradients(u, s.grad_u);
      if (m.body_force != nullptr)
        fe_values[displacement].get_function_values(u, s.u_values);
      c.cell_matrix         = 0;
      c.cell_force          = 0;
      c.summary             = StateSummary();
      StateSummary &summary = c.summary;
      if (m.mixed != nullptr)
        {
          for (unsigned int q = 0; q < n_q; ++q)
            {
              s.J_q[q]   = volume_change(s.grad_u[q]);
              s.JxW_q[q] = fe_values.JxW(q);
            }
          m.mixed->project(s.J_q,
                           s.JxW_q,
                           s.psi,
                           s.mass_inverse,
                           s.pressure,
                           cell->material_id());
          s.B = 0;
        }

      for (unsigned int q = 0; q < n_q; ++q)
        {
          const Tensor<2, dim> F = Std::I + s.grad_u[q];
          const double         J = determinant(F);
          summary.min_det_F      = min_keeping_nan(summary.min_det_F, J);
          if (!(J > 0))
            continue;
          double p = 0; // mixed: the projected pressure p~ here
          for (unsigned int k = 0; k < n_modes; ++k)
            p += s.pressure[k] * s.psi(q, k);
          const MaterialState<dim> state =
            point_state(m, law, C0, s.grad_u[q], F, p, kappa, summary);
          const double JxW = fe_values.JxW(q);
          summary.energy += state.energy * JxW;

          // small strain: the strain variation of the reference state
          const Tensor<2, dim> FT =
            m.small_strain ? Tensor<2, dim>(Std::I) : transpose(F);
          for (unsigned int i = 0; i < n_dofs; ++i)
            {
              s.grad_phi[i] = fe_values[displacement].gradient(i, q);
              s.dE[i]       = symmetrize(FT * s.grad_phi[i]);
              c.cell_force(i) += (state.S * s.dE[i]) * JxW;
            }
          if (m.mixed != nullptr && m.with_tangent)
            {
              const SymmetricTensor<2, dim> JCinv =
                J * invert(symmetrize(transpose(F) * F));
              for (unsigned int i = 0; i < n_dofs; ++i)
                {
                  const double dJ = JCinv * s.dE[i] * JxW;
                  for (unsigned int k = 0; k < n_modes; ++k)
                    s.B(k, i) += s.psi(q, k) * dJ;
                }
            }
          if (m.body_force != nullptr)
            {
              const Tensor<1, dim> b =
                m.body_force->value(fe_values.quadrature_point(q));
              for (unsigned int i = 0; i < n_dofs; ++i)
                c.cell_force(i) -=
                  b * fe_values[displacement].value(i, q) * JxW;
              summary.load_potential -= b * s.u_values[q] * JxW;
              for (unsigned int d = 0; d < dim; ++d)
                summary.applied_force[d] += b[d] * JxW;
            }
          if (!m.with_tangent)
            continue;

          for (unsigned int i = 0; i < n_dofs; ++i)
            s.D_dE[i] = state.D * s.dE[i];
          const Tensor<2, dim> S(state.S);
          for (unsigned int i = 0; i < n_dofs; ++i)
            {
              // Grad phi_i = e_c (x) grad N_i: the geometric term couples
              // equal components only
              const Tensor<1, dim> S_grad_N = S * s.grad_phi[i][component(i)];
              for (unsigned int j = 0; j <= i; ++j)
                {
                  double k = s.D_dE[i] * s.dE[j];
                  if (component(i) == component(j) && !m.small_strain)
                    k += S_grad_N * s.grad_phi[j][component(j)];
                  c.cell_matrix(i, j) += k * JxW;
                }
            }
        }

      if (m.tractions != nullptr)
        add_dead_tractions(m, cell, u, s, c);

      if (m.with_tangent)
        for (unsigned int i = 0; i < n_dofs; ++i)
          for (unsigned int j = i + 1; j < n_dofs; ++j)
            c.cell_matrix(i, j) = c.cell_matrix(j, i);
      if (m.with_tangent && m.mixed != nullptr)
        {
          // the variation of p~ through Pi_h (J - 1): kappa B^T M^-1 B
          s.mass_inverse.mmult(s.MinvB, s.B);
          s.B *= kappa;
          s.B.Tmmult(c.cell_matrix, s.MinvB, true);
        }
      if (m.pressures != nullptr)
        add_follower_pressures(m, cell, u, s, c);
    }
  } // namespace

  template <int dim, class LA>
  StateSummary
  EquilibriumSystem<dim, LA>::assemble(
    const VectorType                &u_owned,
    const AffineConstraints<double> &constraints,
    const bool                       with_tangent,
    const bool                       with_residual)
  {
    return assemble(
      u_owned, constraints, with_tangent, with_residual, nullptr, nullptr);
  }

  template <int dim, class LA>
  StateSummary
  EquilibriumSystem<dim, LA>::assemble_with_lifts(
    const VectorType                &u_owned,
    const AffineConstraints<double> &constraints,
    const std::vector<VectorType>   &lifts,
    std::vector<VectorType>         &loads)
  {
    loads.resize(lifts.size());
    for (VectorType &load : loads)
      load.reinit(rhs);
    return assemble(u_owned, constraints, true, true, &lifts, &loads);
  }

  template <int dim, class LA>
  StateSummary
  EquilibriumSystem<dim, LA>::assemble(
    const VectorType                &u_owned,
    const AffineConstraints<double> &constraints,
    const bool                       with_tangent,
    const bool                       with_residual,
    const std::vector<VectorType>   *lifts,
    std::vector<VectorType>         *loads)
  {
    Assert(lifts == nullptr || with_tangent, ExcInternalError());
    // distributed: the cells read their neighbours' (and stitch partners')
    // values as ghosts
    if constexpr (LA::distributed)
      ghosted = u_owned;
    const VectorType &u = LA::distributed ? ghosted : u_owned;
    using Std           = Physics::Elasticity::StandardTensors<dim>;
    if (with_tangent)
      tangent = 0;
    rhs            = 0;
    internal_force = 0;
    if (loads != nullptr)
      for (VectorType &load : *loads)
        load = 0;
    unsigned int outside_pattern = 0;

    const FiniteElement<dim> &fe     = dof_handler.get_fe();
    const unsigned int        n_dofs = fe.n_dofs_per_cell();
    const CellModel<dim>      model{material,
                               mixed,
                               body_force,
                               tractions,
                               pressures,
                               laws,
                               small_strain,
                               with_tangent,
                               // small strain: the law's tangent at the
                               // reference state
                               material.evaluate(Tensor<2, dim>(Std::I)).D};
    const FullMatrix<double>  psi = mixed != nullptr ?
                                      mixed->modes(quadrature) :
                                      FullMatrix<double>(quadrature.size(), 0);
    const auto                worker =
      [&](const typename DoFHandler<dim>::active_cell_iterator &cell,
          AssemblyScratch<dim>                                 &s,
          AssemblyCopy &c) { assemble_cell(model, cell, u, s, c); };

    // the copier runs in cell order, one at a time: the sums are the same
    // on every run, whatever the number of threads
    StateSummary   summary;
    Vector<double> cell_rhs(n_dofs), cell_lift(n_dofs);
    const auto     copier = [&](const AssemblyCopy &c) {
      summary.energy += c.summary.energy;
      summary.min_det_F =
        min_keeping_nan(summary.min_det_F, c.summary.min_det_F);
      summary.min_stretch =
        std::min(summary.min_stretch, c.summary.min_stretch);
      summary.max_stretch =
        std::max(summary.max_stretch, c.summary.max_stretch);
      summary.max_strain = std::max(summary.max_strain, c.summary.max_strain);
      summary.load_potential += c.summary.load_potential;
      for (unsigned int d = 0; d < dim; ++d)
        summary.applied_force[d] += c.summary.applied_force[d];
      internal_force.add(c.dof_indices, c.cell_force);
      for (unsigned int i = 0; i < n_dofs; ++i)
        cell_rhs(i) = with_residual ? -c.cell_force(i) : 0.0;
      if (with_tangent)
        constraints.distribute_local_to_global(
          c.cell_matrix, cell_rhs, c.dof_indices, tangent, rhs);
      else
        constraints.distribute_local_to_global(cell_rhs, c.dof_indices, rhs);
      for (unsigned int k = 0; lifts != nullptr && k < lifts->size(); ++k)
        {
          for (unsigned int i = 0; i < n_dofs; ++i)
            cell_lift(i) = (*lifts)[k](c.dof_indices[i]);
          c.cell_matrix.vmult(cell_rhs, cell_lift);
          cell_rhs *= -1;
          constraints.distribute_local_to_global(cell_rhs,
                                                 c.dof_indices,
                                                 (*loads)[k]);
        }
    };

    const UpdateFlags flags =
      update_gradients | update_JxW_values |
      (body_force != nullptr ? update_values | update_quadrature_points :
                               update_default);
    using CellFilter =
      FilteredIterator<typename DoFHandler<dim>::active_cell_iterator>;
    WorkStream::run(CellFilter(IteratorFilters::LocallyOwnedCell(),
                               dof_handler.begin_active()),
                    CellFilter(IteratorFilters::LocallyOwnedCell(),
                               dof_handler.end()),
                    worker,
                    copier,
                    AssemblyScratch<dim>(mapping, fe, quadrature, flags, psi),
                    AssemblyCopy(n_dofs));
    // contact: each rank its own cells' surface points, before the
    // compression that sends the entries of other ranks' rows
    if (contact_on)
      {
        Timer                     timer;
        const ContactSummary<dim> c = contact->assemble(u,
                                                        constraints,
                                                        with_tangent,
                                                        with_residual,
                                                        tangent,
                                                        rhs,
                                                        internal_force,
                                                        lifts,
                                                        loads,
                                                        convex_contact,
                                                        &contact_pairs);
        contact_seconds += timer.wall_time();
        // summed over the ranks below with the cells' energy
        if (Utilities::MPI::this_mpi_process(get_communicator()) == 0)
          summary.energy += c.energy;
        for (unsigned int d = 0; d < dim; ++d)
          {
            summary.contact_on_first[d]  = c.on_first[d];
            summary.contact_on_second[d] = c.on_second[d];
          }
        summary.max_penetration          = c.max_penetration;
        summary.max_relative_penetration = c.max_relative_penetration;
        summary.contact_points           = c.active_points;
        summary.fold_points              = c.fold_points;
        outside_pattern                  = c.outside_pattern;
      }
    if (with_tangent)
      tangent.compress(VectorOperation::add);
    rhs.compress(VectorOperation::add);
    internal_force.compress(VectorOperation::add);
    if (loads != nullptr)
      for (VectorType &load : *loads)
        load.compress(VectorOperation::add);
    // (summed over the ranks: all of them grow the pattern, or none)
    if (outside_pattern > 0)
      {
        // the faces near each other now, twice the reach of the reference
        // state's search: they are moving towards each other
        Timer timer;
        // every pair in contact is near (add_nearby_faces()): the search
        // cannot miss one
        const std::size_t added =
          contact->add_nearby_faces(u, contact_pairs, 2.);
        AssertThrow(added > 0,
                    ExcMessage("A point in contact meets a face that the "
                               "search for nearby faces does not find."));
        build_tangent_pattern();
        contact_seconds += timer.wall_time();
        ++pattern_growths;
        const StateSummary again = assemble(
          u_owned, constraints, with_tangent, with_residual, lifts, loads);
        Assert(again.contact_points == summary.contact_points,
               ExcInternalError());
        return again;
      }
    if constexpr (LA::distributed)
      {
        const MPI_Comm comm = get_communicator();
        summary.energy      = Utilities::MPI::sum(summary.energy, comm);
        summary.min_det_F   = Utilities::MPI::min(summary.min_det_F, comm);
        summary.min_stretch = Utilities::MPI::min(summary.min_stretch, comm);
        summary.max_stretch = Utilities::MPI::max(summary.max_stretch, comm);
        summary.max_strain  = Utilities::MPI::max(summary.max_strain, comm);
        summary.load_potential =
          Utilities::MPI::sum(summary.load_potential, comm);
        for (double &f : summary.applied_force)
          f = Utilities::MPI::sum(f, comm);
      }
    return summary;
  }

  template class EquilibriumSystem<2, SerialAlgebra>;
  template class EquilibriumSystem<3, SerialAlgebra>;
  template class EquilibriumSystem<2, DistributedAlgebra>;
  template class EquilibriumSystem<3, DistributedAlgebra>;
} // namespace Suture
