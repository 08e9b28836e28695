#include <deal.II/base/mpi.h>
// The contact patch test for ContactPair (source/assembly/contact.cc): two
// blocks, [0, 1] x [0, 1] and [0, 1] x [1, 2] (the upper one 1e-9 above, so
// that they are separate bodies), pressed together frictionlessly, neo-Hookean,
// plane strain, E = 1 MPa, nu = 0.4; and in 3D the same with unit squares
// across, [0, 1]^2 x [0, 1] and [0, 1]^2 x [1, 2].  The lower block stands
// on a roller (u_y = 0, u_z in 3D), both have u_x = 0 on x = 0 (and u_y = 0
// on y = 0 in 3D), and the top face is moved down by 1% of the height.  The
// exact solution is a homogeneous uniaxial compression of both blocks, with
// a uniform contact pressure equal to the nominal stress -P_yy (-P_zz in
// 3D).  Required, in 2D and 3D, for Q1 and Q2, with matching meshes (3
// and 3 cells across, in each direction in 3D) and non-matching ones (3
// and 5: no quadrature point
// of either block projects onto a node where two faces of the other meet,
// where the gap has a kink and differences would not match the tangent),
// and a penalty factor alpha = 1000:
//  - Newton converges (in at most 8 solves: the first one pushes the upper
//    block 2% deep into the lower one), and the contact tangent equals
//    central differences of the contact forces (1e-6);
//  - the first Piola-Kirchhoff stress is uniform: P_yy at every quadrature
//    point of both blocks equals its mean, the other components are 0 (to
//    1e-8 of
//    |P_yy| on matching meshes; on non-matching ones the half pass that
//    samples a face at the other face's points is not exact, and the
//    deviation is bounded by 2%: measured 0.08% for Q1, 0.7% for Q2);
//  - the contact force on each block is the reaction of its support, and
//    the two are equal and opposite (to 1e-10);
//  - the penetration is the one of the penalty law, -g = |P_yy| h /
//    (alpha E') with E' = E / (1 - nu^2) and h the face length (in 3D the
//    root of the face area) (matching meshes, to 1e-6).
// The 2D Q2 matching case runs once more with the blocks scaled to 120 um
// (40 um faces) and moved to 5 cm from the origin, as the faces of a
// refined wound are: there the closest-point projection cannot converge
// to a step of 1e-14 in the face coordinate (the coordinates' round-off
// alone is 1e-13 of it), and with that tolerance points in contact dropped
// out of it, so that the stress is not uniform and Newton does not
// converge.
// Last, a face folded onto itself, as refinement to a micrometre at a bite
// end resolves a crease pressed onto the other flank: the upper block's
// first lower face is bent back so that it runs from x = 0 to 1/3 and back
// to 0, with no tangent, and so no normal, at its tip, and the second one
// is stretched evenly over x = 0 .. 2/3.  The lower block's points below
// the fold must find that second face: every one of them is in
// contact, as without the fold, and the forces and the tangent are finite
// (a NaN normal at the tip once made the whole residual NaN, or dropped the
// points whose nearest candidate it was).
// A wedge pressed into a valley: a point inside a concave corner of the
// other surface (no foot on either face) meets the corner node, so that
// its gap is its distance to the other boundary (concave_corner()).
// Self contact (a face that folds meets itself): the 2D cases and the 3D
// Q2 non-matching one again with both faces in one surface, met through
// self contact, must give the two-surface solution to 1e-10; and one
// block whose whole boundary is one surface, compressed and sheared (its
// convex corners, its opposite sides), has no point in contact.

#include <deal.II/base/function.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/numerics/vector_tools.h>

#include <suture/assembly/contact.h>
#include <suture/assembly/equilibrium.h>
#include <suture/solver/linear_solver.h>
#include <suture/solver/newton.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <random>

#include "common.h"

using namespace dealii;
using namespace Suture;
using suture_tests::yes;

namespace
{
  constexpr types::boundary_id support = 1, loaded = 2, roller = 3,
                               free_side = 4, roller_y = 5, lower_face = 6,
                               upper_face = 7;
  const double E = 1e6, nu = 0.4, alpha = 1e3, strain = 0.01;

  /**
   * |K d - (f(u + h d) - f(u - h d)) / 2h| / |K d| for the contact forces f
   * alone and a pseudo-random direction d.
   */
  template <int dim>
  double
  tangent_error(const ContactPair<dim> &contact,
                const DoFHandler<dim>  &dof_handler,
                const Vector<double>   &u)
  {
    const AffineConstraints<double>      none;
    typename ContactPair<dim>::FacePairs pairs;
    contact.add_nearby_faces(u, pairs);
    DynamicSparsityPattern dsp(dof_handler.n_dofs());
    contact.add_couplings(dsp, none, pairs);
    SparsityPattern sparsity;
    sparsity.copy_from(dsp);
    SparseMatrix<double> K(sparsity);
    Vector<double>       rhs(u.size()), f(u.size()), fp(u.size()), fm(u.size()),
      d(u.size()), Kd(u.size());
    const auto summary =
      contact.template assemble<SparseMatrix<double>, Vector<double>>(
        u, none, true, true, K, rhs, f, nullptr, nullptr, false, &pairs);
    AssertThrow(summary.outside_pattern == 0, ExcInternalError());
    std::mt19937                           random(42);
    std::uniform_real_distribution<double> uniform(-1, 1);
    for (auto &x : d)
      x = uniform(random);
    const double   h  = 1e-6 * u.linfty_norm();
    Vector<double> up = u, um = u;
    up.add(h, d);
    um.add(-h, d);
    SparseMatrix<double> unused(sparsity);
    contact.assemble(up, none, false, false, unused, rhs, fp);
    contact.assemble(um, none, false, false, unused, rhs, fm);
    K.vmult(Kd, d);
    Vector<double> difference = fp;
    difference -= fm;
    difference /= 2 * h;
    difference -= Kd;
    return difference.l2_norm() / Kd.l2_norm();
  }

  /** The neo-Hookean law, E = 1 MPa, nu = 0.4 (plane strain in 2D). */
  template <int dim>
  std::unique_ptr<Material<dim>>
  block_law()
  {
    if constexpr (dim == 2)
      return suture_tests::plane_strain_law(false, E, nu);
    else
      {
        Parameters::Material p;
        p.law            = Parameters::ConstitutiveLaw::neo_hookean;
        p.youngs_modulus = E;
        p.poissons_ratio = nu;
        return create_material<3>(p);
      }
  }

  template <int dim>
  Vector<double>
  patch_test(const unsigned int degree,
             const unsigned int upper_cells,
             const double       scale       = 1,
             const double       offset      = 0,
             const bool         one_surface = false)
  {
    constexpr unsigned int    up = dim - 1;
    Triangulation<dim>        lower, upper, tria;
    std::vector<unsigned int> n_lower(dim, 3), n_upper(dim, upper_cells);
    n_lower[up] = n_upper[up] = dim == 2 ? 2 : 1;
    Point<dim> top_lower, bottom_upper, top_upper;
    for (unsigned int d = 0; d < up; ++d)
      top_lower[d] = top_upper[d] = 1;
    top_lower[up]    = 1;
    bottom_upper[up] = 1 + 1e-9;
    top_upper[up]    = 2 + 1e-9;
    GridGenerator::subdivided_hyper_rectangle(lower,
                                              n_lower,
                                              Point<dim>(),
                                              top_lower);
    GridGenerator::subdivided_hyper_rectangle(upper,
                                              n_upper,
                                              bottom_upper,
                                              top_upper);
    GridGenerator::merge_triangulations(lower, upper, tria, 1e-12);
    // the blocks of size scale, their corner at (offset, offset)
    Point<dim> corner;
    for (unsigned int d = 0; d < dim; ++d)
      corner[d] = offset;
    GridTools::scale(scale, tria);
    GridTools::shift(corner, tria);
    const auto unit = [&](const Point<dim> &x) {
      return Point<dim>((x - corner) / scale);
    };
    for (const auto &cell : tria.active_cell_iterators())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary())
          {
            const Point<dim> c = unit(face->center());
            face->set_boundary_id(
              c[up] < 1e-12              ? support :
              c[up] > 2 - 1e-6           ? loaded :
              c[0] < 1e-12               ? roller :
              dim == 3 && c[1] < 1e-12   ? roller_y :
              std::abs(c[up] - 1) < 1e-6 ? (unit(cell->center())[up] < 1 ?
                                              lower_face :
                                              upper_face) :
                                           free_side);
          }

    const FESystem<dim> fe(FE_Q<dim>(degree), dim);
    DoFHandler<dim>     dof_handler(tria);
    dof_handler.distribute_dofs(fe);
    const MappingQ1<dim> mapping;
    const QGauss<dim>    quadrature(degree + 1);
    const auto           material = block_law<dim>();

    const auto constraints = [&](const double top) {
      AffineConstraints<double> c;
      const auto                fixed = [&](const types::boundary_id id,
                             const unsigned int       component,
                             const double             value) {
        std::vector<double> v(dim, 0.);
        v[component] = value;
        VectorTools::interpolate_boundary_values(
          mapping,
          dof_handler,
          id,
          Functions::ConstantFunction<dim>(v),
          c,
          fe.component_mask(FEValuesExtractors::Scalar(component)));
      };
      fixed(support, up, 0);
      fixed(roller, 0, 0);
      if (dim == 3)
        fixed(roller_y, 1, 0);
      fixed(loaded, up, top);
      c.close();
      return c;
    };
    const AffineConstraints<double> step = constraints(-strain * 2 * scale),
                                    correction = constraints(0);

    const double E1 = E / (1 - nu * nu);
    // one surface: both faces in the first, met through self contact
    using Ids = std::vector<types::boundary_id>;
    const ContactPair<dim> contact(mapping,
                                   dof_handler,
                                   one_surface ? Ids{lower_face, upper_face} :
                                                 Ids{lower_face},
                                   one_surface ? Ids{} : Ids{upper_face},
                                   alpha,
                                   E1,
                                   degree + 1,
                                   one_surface);
    EquilibriumSystem<dim> system(dof_handler, quadrature, *material);
    system.set_contact(&contact);
    system.reinit(step);
    LinearSolver       linear_solver;
    Parameters::Solver p;
    p.mode = Parameters::SolutionMode::newton;
    // far from the origin the gaps' round-off (eps 5 cm against 40 um
    // faces) bounds the forces' accuracy to about 1e-8 of them
    const bool far                = offset != 0;
    p.residual_tolerance_relative = far ? 1e-7 : 1e-10;
    p.residual_tolerance_absolute = 1e-9 * scale;
    p.update_tolerance            = 1e-10;
    p.max_newton_iterations       = 20;
    p.max_increment_cuts          = 0;
    Vector<double>   u(dof_handler.n_dofs());
    const StepReport report =
      solve_load_step(system, linear_solver, step, correction, p, u, nullptr);
    if (one_surface)
      return u;

    // the stress at every quadrature point
    FEValues<dim> fe_values(mapping, fe, quadrature, update_gradients);
    std::vector<Tensor<2, dim>> grad_u(quadrature.size());
    double                      sum = 0, n = 0;
    std::vector<Tensor<2, dim>> P;
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        fe_values.reinit(cell);
        fe_values[FEValuesExtractors::Vector(0)].get_function_gradients(u,
                                                                        grad_u);
        for (const auto &g : grad_u)
          {
            const Tensor<2, dim> F = unit_symmetric_tensor<dim>() + g;
            P.push_back(F * Tensor<2, dim>(material->evaluate(F).S));
            sum += P.back()[up][up];
            ++n;
          }
      }
    const double Pyy       = sum / n;
    double       deviation = 0;
    for (const auto &Pq : P)
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          deviation =
            std::max(deviation,
                     std::abs(Pq[i][j] - (i == up && j == up ? Pyy : 0.)));
    deviation /= std::abs(Pyy);

    // supports: the summed vertical reaction of the bottom; the contact
    // forces
    const StateSummary      s = system.assemble(u, correction, false, true);
    double                  R_bottom = 0;
    std::vector<Point<dim>> X(dof_handler.n_dofs());
    DoFTools::map_dofs_to_support_points(mapping, dof_handler, X);
    for (const auto i : DoFTools::extract_dofs(
           dof_handler, fe.component_mask(FEValuesExtractors::Scalar(up))))
      if (std::abs(unit(X[i])[up]) < 1e-12)
        R_bottom += system.internal_force[i];
    // the pressure on the unit width (area) of the interface
    const double on_lower = s.contact_on_first[up],
                 on_upper = s.contact_on_second[up];
    const double balance =
      std::max(std::abs(on_lower + on_upper), std::abs(on_lower + R_bottom)) /
      std::abs(on_lower);

    const bool   matching = upper_cells == 3;
    const double h        = scale / 3;
    const double law =
      std::abs(s.max_penetration - std::abs(Pyy) * h / (alpha * E1)) /
      s.max_penetration;

    if (far)
      {
        std::cout << "Q" << degree
                  << " matching meshes, 40 um faces at 5 cm from the origin:"
                  << std::endl
                  << "  Newton converged to 1e-7 in at most 8 solves: "
                  << yes(report.converged && report.iterations <= 8)
                  << std::endl
                  << "  uniform stress in both blocks to 1e-6: "
                  << yes(on_lower < 0 && Pyy < 0 && deviation < 1e-6)
                  << std::endl
                  << "  contact force = support reaction (1e-6): "
                  << yes(balance < 1e-6) << std::endl
                  << "  penetration = |P_yy| h / (alpha E') (1e-6): "
                  << yes(law < 1e-6) << std::endl;
        return u;
      }
    std::cout << (dim == 3 ? "3D " : "") << "Q" << degree
              << (matching ? " matching" : " non-matching") << " meshes (3 and "
              << upper_cells << " cells across):" << std::endl
              << "  Newton converged in at most 8 solves: "
              << yes(report.converged && report.iterations <= 8) << std::endl
              << "  contact tangent = central differences of the contact "
                 "forces (1e-6): "
              << yes(tangent_error(contact, dof_handler, u) < 1e-6) << std::endl
              << "  pressure transmitted: " << yes(on_lower < 0 && Pyy < 0)
              << ", uniform stress in both blocks to "
              << (matching ? "1e-8: " : "2%: ")
              << yes(deviation < (matching ? 1e-8 : 0.02)) << std::endl
              << "  contact force = support reaction, equal and opposite "
                 "on the blocks (1e-10): "
              << yes(balance < 1e-10) << std::endl;
    if (matching)
      std::cout << "  penetration = |P_yy| h / (alpha E') (1e-6): "
                << yes(law < 1e-6) << std::endl;
    return u;
  }

  /** The contact's forces and tangent alone at @p u, no constraints. */
  template <int dim>
  ContactSummary<dim>
  contact_alone(const ContactPair<dim> &contact,
                const DoFHandler<dim>  &dof_handler,
                const Vector<double>   &u,
                Vector<double>         &f,
                SparseMatrix<double>   &K,
                SparsityPattern        &sparsity)
  {
    // the pattern of the faces near each other at u: it holds every pair
    // in contact there
    const AffineConstraints<double>      none;
    typename ContactPair<dim>::FacePairs pairs;
    contact.add_nearby_faces(u, pairs);
    DynamicSparsityPattern dsp(dof_handler.n_dofs());
    contact.add_couplings(dsp, none, pairs);
    sparsity.copy_from(dsp);
    K.reinit(sparsity);
    Vector<double> rhs(u.size());
    f.reinit(u.size());
    const auto summary =
      contact.template assemble<SparseMatrix<double>, Vector<double>>(
        u, none, true, true, K, rhs, f, nullptr, nullptr, false, &pairs);
    AssertThrow(summary.outside_pattern == 0, ExcInternalError());
    return summary;
  }

  /**
   * Self contact: the patch test with both faces in one surface, so that
   * the blocks meet only as a face folded onto itself would, must give the
   * two-surface solution (the same faces are candidates: those of the other
   * block face the point, those of its own block touch its face or face
   * the same way).  Without self contact the blocks pass through each
   * other, with a wrong exclusion (the point's own face or its
   * neighbours) they push themselves apart.
   */
  template <int dim>
  void
  one_surface_patch(const unsigned int degree, const unsigned int upper_cells)
  {
    const Vector<double> pair = patch_test<dim>(degree, upper_cells),
                         one = patch_test<dim>(degree, upper_cells, 1, 0, true);
    Vector<double> difference = one;
    difference -= pair;
    std::cout << "  one surface with self contact = the pair (1e-10): "
              << yes(difference.linfty_norm() < 1e-10 * pair.linfty_norm())
              << std::endl;
  }

  /**
   * A surface that does not fold does not meet itself: the whole boundary
   * of one block as one surface, self contact on, compressed by 10% and
   * sheared by 10% (points near each convex corner lie on the line of the
   * other side there, at right angles; the opposite sides face each other
   * a block's height apart, beyond any face's reach).  No point may be in
   * contact, and the contact adds no force.
   */
  void
  convex_block()
  {
    constexpr int      dim = 2;
    Triangulation<dim> tria;
    GridGenerator::subdivided_hyper_rectangle(tria,
                                              {3, 3},
                                              Point<dim>(),
                                              Point<dim>(1, 1));
    for (const auto &cell : tria.active_cell_iterators())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary())
          face->set_boundary_id(lower_face);
    const FESystem<dim> fe(FE_Q<dim>(2), dim);
    DoFHandler<dim>     dof_handler(tria);
    dof_handler.distribute_dofs(fe);
    const MappingQ1<dim>                          mapping;
    std::map<types::global_dof_index, Point<dim>> X;
    DoFTools::map_dofs_to_support_points(mapping, dof_handler, X);
    const ContactPair<dim> contact(mapping,
                                   dof_handler,
                                   std::vector<types::boundary_id>{lower_face},
                                   std::vector<types::boundary_id>{},
                                   alpha,
                                   E,
                                   3,
                                   true);
    // u = (0.1 y, -0.1 y): the component of each DoF from its cell
    Vector<double>                       u(dof_handler.n_dofs());
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        cell->get_dof_indices(dofs);
        for (unsigned int i = 0; i < dofs.size(); ++i)
          u(dofs[i]) = 0.1 *
                       (fe.system_to_component_index(i).first == 0 ? 1 : -1) *
                       X.at(dofs[i])[1];
      }
    SparsityPattern      sparsity;
    SparseMatrix<double> K;
    Vector<double>       f;
    const auto summary = contact_alone(contact, dof_handler, u, f, K, sparsity);
    std::cout << "2D Q2, one block's whole boundary as one surface with self "
                 "contact, compressed and sheared:"
              << std::endl
              << "  points in contact " << summary.active_points << ", force "
              << f.l2_norm() << ": "
              << yes(summary.active_points == 0 && f.l2_norm() == 0)
              << std::endl;
  }

  /**
   * The blocks [0, 1] x [0, 1] and [0, 1] x [1, 2] (the upper one @p gap
   * higher, 1e-9 by default: separate bodies), @p nx x @p ny cells each, the
   * lower one's top lower_face and the upper one's bottom upper_face; Q @p
   * degree, the DoFs' support points, and the contact pair of the two faces.
   */
  struct TwoBlocks
  {
    TwoBlocks(const unsigned int degree,
              const unsigned int nx,
              const unsigned int ny,
              const double       gap = 1e-9)
      : fe(FE_Q<2>(degree), 2)
    {
      Triangulation<2> lower, upper;
      GridGenerator::subdivided_hyper_rectangle(lower,
                                                {nx, ny},
                                                Point<2>(),
                                                Point<2>(1, 1));
      GridGenerator::subdivided_hyper_rectangle(upper,
                                                {nx, ny},
                                                Point<2>(0, 1 + gap),
                                                Point<2>(1, 2 + gap));
      GridGenerator::merge_triangulations(lower, upper, tria, 1e-12);
      for (const auto &cell : tria.active_cell_iterators())
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary() &&
              (std::abs(face->center()[1] - 1) < 1e-6 ||
               std::abs(face->center()[1] - 1 - gap) < 1e-6))
            face->set_boundary_id(cell->center()[1] < 1 ? lower_face :
                                                          upper_face);
      dof_handler.reinit(tria);
      dof_handler.distribute_dofs(fe);
      DoFTools::map_dofs_to_support_points(mapping, dof_handler, X);
      contact.emplace(
        mapping, dof_handler, lower_face, upper_face, alpha, E, 3);
    }

    Triangulation<2>                            tria;
    const FESystem<2>                           fe;
    DoFHandler<2>                               dof_handler;
    const MappingQ1<2>                          mapping;
    std::map<types::global_dof_index, Point<2>> X;
    std::optional<ContactPair<2>>               contact;
  };

  void
  folded_face()
  {
    constexpr int   dim = 2;
    const TwoBlocks blocks(2, 3, 2);
    const auto     &fe          = blocks.fe;
    const auto     &dof_handler = blocks.dof_handler;
    const auto     &X           = blocks.X;
    const auto     &contact     = *blocks.contact;

    // the lower block's top 1e-3 into the upper one; with the fold, the
    // upper face's nodes at x = 1/6, 1/3 and 1/2 moved to 1/3, 0 and 1/3:
    // its first face runs from 0 to 1/3 and back, the second one evenly
    // from 0 to 2/3
    const auto state = [&](const bool fold) {
      Vector<double>                       u(dof_handler.n_dofs());
      std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          cell->get_dof_indices(dofs);
          for (unsigned int i = 0; i < dofs.size(); ++i)
            {
              const unsigned int c = fe.system_to_component_index(i).first;
              const Point<dim>  &x = X.at(dofs[i]);
              if (c == 1 && std::abs(x[1] - 1) < 1e-12)
                u(dofs[i]) = 1e-3;
              if (fold && c == 0 && std::abs(x[1] - 1 - 1e-9) < 1e-12)
                {
                  if (std::abs(x[0] - 1. / 6) < 1e-12)
                    u(dofs[i]) = 1. / 6;
                  else if (std::abs(x[0] - 1. / 3) < 1e-12)
                    u(dofs[i]) = -x[0];
                  else if (std::abs(x[0] - 0.5) < 1e-12)
                    u(dofs[i]) = -1. / 6;
                }
            }
        }
      return u;
    };
    unsigned int points[2];
    bool         finite = true;
    for (const bool fold : {false, true})
      {
        SparsityPattern      sparsity;
        SparseMatrix<double> K;
        Vector<double>       f;
        const auto           summary =
          contact_alone(contact, dof_handler, state(fold), f, K, sparsity);
        points[fold] = summary.active_points;
        finite       = finite && std::isfinite(f.l2_norm()) &&
                 std::isfinite(K.frobenius_norm());
      }
    std::cout << "2D Q2, a face folded onto itself:" << std::endl
              << "  points in contact " << points[1] << ", without the fold "
              << points[0] << ": " << yes(points[1] == points[0]) << std::endl
              << "  forces and tangent finite: " << yes(finite) << std::endl;
  }

  /**
   * A point inside a concave corner of the other surface has no foot on
   * either face there; its nearest point is the corner node.  The lower
   * block's top is bent into a valley, (0, 1) - (0.5, 0.8) - (1, 1), and
   * the upper block's bottom into a sharper wedge, (0, 1) - (0.5, 0.5) -
   * (1, 1), pressed into it (straight faces: both fields are bilinear on
   * each cell, exact for Q1 and Q2).  Every sampled point of either
   * surface is inside the other block, and the upper face's last Gauss
   * points (x = 0.444 and 0.556) lie inside the valley's corner, behind
   * both of its faces' lines and beyond the node along both.  Required: every
   * point is in contact (12), the contact energy is the closed form sum of 1/2
   * eps w d^2 with d each point's exact distance to the other block's boundary
   * (its nearest point on the polyline: a face's foot, or the valley node) to
   * 1e-7 (the closed form leaves out the blocks' 1e-9 offset), and the tangent
   * matches central differences (1e-6).  Without the corner the two points
   * carried no force, and the energy, the force and the tangent jumped as a
   * point passed the corner.
   */
  void
  concave_corner(const unsigned int degree)
  {
    constexpr int dim = 2;
    // offset: TwoBlocks' gap between the blocks
    const double    offset = 1e-9, valley = 0.2, wedge = 0.5;
    const TwoBlocks blocks(degree, 2, 1);
    const auto     &fe          = blocks.fe;
    const auto     &dof_handler = blocks.dof_handler;
    const auto     &X           = blocks.X;
    const auto     &contact     = *blocks.contact;
    // the hat 1 - 2 |x - 1/2|: the valley's depth below y = 1 times it and
    // y, the wedge's times it and 2 - y (the upper block's top held)
    const auto hat = [](const double x) { return 1 - 2 * std::abs(x - 0.5); };
    Vector<double>                       u(dof_handler.n_dofs());
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        cell->get_dof_indices(dofs);
        const bool is_upper = cell->center()[1] > 1;
        for (unsigned int i = 0; i < dofs.size(); ++i)
          if (fe.system_to_component_index(i).first == 1)
            {
              const Point<dim> &x = X.at(dofs[i]);
              u(dofs[i]) = is_upper ? -wedge * hat(x[0]) * (2 + offset - x[1]) :
                                      -valley * hat(x[0]) * x[1];
            }
      }
    SparsityPattern      sparsity;
    SparseMatrix<double> K;
    Vector<double>       f;
    const auto summary = contact_alone(contact, dof_handler, u, f, K, sparsity);

    // the closed form: each block's boundary the polyline (0, 1) - (1/2,
    // 1 - depth) - (1, 1); every Gauss point of the other's faces, at x
    // on the other polyline, inside it by its distance to the polyline
    const auto distance = [](const Point<dim> &p, const double depth) {
      const Point<dim> a(0, 1), b(0.5, 1 - depth), c(1, 1);
      const auto to_segment = [&](const Point<dim> &s, const Point<dim> &e) {
        const Tensor<1, dim> t = e - s;
        const double         l = std::clamp((p - s) * t / (t * t), 0., 1.);
        return p.distance(s + l * t);
      };
      return std::min(to_segment(a, b), to_segment(b, c));
    };
    const QGauss<1> gauss(3);
    const double    h = 0.5, eps = 0.5 * alpha * E / h;
    double          energy = 0, corner_points = 0;
    for (const double depth : {valley, wedge})
      for (const double start : {0., 0.5})
        for (unsigned int q = 0; q < gauss.size(); ++q)
          {
            const double     x = start + h * gauss.point(q)[0];
            const Point<dim> p(x, 1 - depth * hat(x));
            const double     other = depth == valley ? wedge : valley;
            const double     d     = distance(p, other);
            energy += 0.5 * eps * h * gauss.weight(q) * d * d;
            // inside the valley's corner: nearest to its node
            corner_points +=
              std::abs(d - p.distance(Point<dim>(0.5, 1 - other))) < 1e-12;
          }
    std::cout << "2D Q" << degree
              << ", a wedge pressed into a valley (points inside the "
                 "valley's concave corner: "
              << corner_points << "):" << std::endl
              << "  points in contact " << summary.active_points
              << " of 12: " << yes(summary.active_points == 12) << std::endl
              << "  energy = the closed form with each point's distance to "
                 "the other boundary (1e-7, the blocks' 1e-9 offset): "
              << yes(std::abs(summary.energy - energy) < 1e-7 * energy)
              << std::endl
              << "  contact tangent = central differences (1e-6): "
              << yes(tangent_error(contact, dof_handler, u) < 1e-6)
              << std::endl;
  }

  /**
   * The tangent's pattern couples only the faces near each other; a point
   * that meets a face outside it grows it.  The blocks start a whole block
   * apart (no pair of faces near: the reference pattern couples none) and
   * the upper one is moved down by that and 1% more: every face of the
   * two surfaces meets.  The assembly must grow the pattern once, give
   * the full tangent there (central differences of the whole system's
   * forces), and not grow it again at the same state.
   */
  void
  pattern_growth()
  {
    const double                    gap = 1, overlap = 1e-2;
    const TwoBlocks                 blocks(2, 3, 2, gap);
    const auto                     &fe          = blocks.fe;
    const auto                     &dof_handler = blocks.dof_handler;
    const auto                      material    = block_law<2>();
    const QGauss<2>                 quadrature(3);
    EquilibriumSystem<2>            system(dof_handler, quadrature, *material);
    const AffineConstraints<double> none;
    system.set_contact(&*blocks.contact);
    system.reinit(none);
    const std::size_t cells_only = system.tangent.n_nonzero_elements();

    Vector<double>                       u(dof_handler.n_dofs());
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->center()[1] > 1 + gap)
        {
          cell->get_dof_indices(dofs);
          for (unsigned int i = 0; i < dofs.size(); ++i)
            if (fe.system_to_component_index(i).first == 1)
              u(dofs[i]) = -gap - overlap;
        }
    const StateSummary at_u  = system.assemble(u, none, true);
    const unsigned int grown = system.contact_pattern_growths();
    const std::size_t  nnz   = system.tangent.n_nonzero_elements();
    const StateSummary again = system.assemble(u, none, true);
    // (assemblies without the tangent leave it as it is)

    std::mt19937                           random(7);
    std::uniform_real_distribution<double> uniform(-1, 1);
    Vector<double> d(u.size()), Kd(u.size()), difference(u.size());
    for (auto &x : d)
      x = uniform(random);
    const double   h  = 1e-7;
    Vector<double> up = u, um = u;
    up.add(h, d);
    um.add(-h, d);
    system.assemble(up, none, false);
    difference = system.internal_force;
    system.assemble(um, none, false);
    difference -= system.internal_force;
    difference /= 2 * h;
    system.tangent.vmult(Kd, d);
    difference -= Kd;
    std::cout << "2D Q2, blocks a block apart moved into contact:" << std::endl
              << "  points in contact " << at_u.contact_points
              << " of 18: " << yes(at_u.contact_points == 18) << std::endl
              << "  the pattern grew once, and not again at the same state: "
              << yes(grown == 1 && system.contact_pattern_growths() == 1 &&
                     again.contact_points == at_u.contact_points)
              << std::endl
              << "  the reference pattern couples no contact pair, the grown "
                 "one does: "
              << yes(nnz > cells_only) << std::endl
              << "  tangent = central differences of the forces (1e-6): "
              << yes(difference.l2_norm() < 1e-6 * Kd.l2_norm()) << std::endl;
  }
} // namespace

int
main(int argc, char **argv)
{
  // the contact pair gathers its faces over the mesh's ranks
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  for (const unsigned int degree : {1u, 2u})
    for (const unsigned int upper_cells : {3u, 5u})
      one_surface_patch<2>(degree, upper_cells);
  // small faces far from the origin: the closest-point projection must
  // converge to the round-off of its coordinates there (1e-13 in xi, not
  // 1e-14), else points in contact drop out of it
  patch_test<2>(2, 3, 1.2e-4, 0.05);
  for (const unsigned int degree : {1u, 2u})
    for (const unsigned int upper_cells : {3u, 5u})
      if (degree == 2 && upper_cells == 5)
        one_surface_patch<3>(degree, upper_cells);
      else
        patch_test<3>(degree, upper_cells);
  folded_face();
  convex_block();
  for (const unsigned int degree : {1u, 2u})
    concave_corner(degree);
  pattern_growth();
}
