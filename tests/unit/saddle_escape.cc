// A Newton step that stagnates at a saddle of the energy steps off it.
//  A slender neo-Hookean column (10 mm x 100 mm, plane strain, E = 1 MPa,
//  nu = 0.4, Q2 on 2 x 20 cells), clamped at the bottom, its top pushed
//  down by 10% of its length in one load step (the top clamped too): three
//  times the clamped Euler strain pi^2 t^2 / (3 L^2) = 3.3%.  The mesh
//  carries an imperfection of 1e-8 of the thickness in the first clamped
//  mode, so that the straight compressed state is nearly an equilibrium
//  that has lost stability: Newton on the shifted tangent reaches it
//  (residual 3e-5 N/m) and then stagnates there, its updates growing along
//  the buckling mode, as on the refined notch apex of the study scene.
//  - The step steps off the saddle (the log says "saddle: negative
//    curvature") and converges on the buckled branch: the axis deflects at
//    mid-height by more than the thickness (17 mm; the inextensible
//    elastica's post-buckling amplitude (2 L / pi) sqrt(eps - eps_cr) is
//    16 mm), and the tangent of its last solve is positive definite.
//  - Held straight (u_x = 0 on the axis, a subspace without the buckling
//    mode) the same solver converges on the straight state, whose energy
//    is the higher one.

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>
#include <deal.II/numerics/vector_tools.h>

#include <suture/assembly/equilibrium.h>
#include <suture/material/material.h>
#include <suture/solver/linear_solver.h>
#include <suture/solver/newton.h>

#include <cmath>
#include <iostream>
#include <sstream>

#include "common.h"

using namespace dealii;
using namespace Suture;
using suture_tests::yes;

namespace
{
  const double thickness = 0.01, length = 0.1, push = 0.1 * length;

  struct Column
  {
    Triangulation<2>             tria;
    FESystem<2>                  fe{FE_Q<2>(2), 2};
    DoFHandler<2>                dof_handler;
    QGauss<2>                    quadrature{3};
    std::unique_ptr<Material<2>> material =
      suture_tests::plane_strain_law(false);

    Column()
    {
      GridGenerator::subdivided_hyper_rectangle(
        tria, {2, 20}, Point<2>(), Point<2>(thickness, length), true);
      // an imperfection of 1e-8 of the thickness in the first clamped
      // buckling mode, so that the straight state is nearly a saddle
      GridTools::transform(
        [](const Point<2> &X) {
          return Point<2>(X[0] + 1e-8 * thickness *
                                   (1 - std::cos(2 * M_PI * X[1] / length)),
                          X[1]);
        },
        tria);
      dof_handler.reinit(tria);
      dof_handler.distribute_dofs(fe);
    }

    /** bottom (id 2) clamped, top (id 3) moved by @p top; with
     * @p straight, u_x = 0 on the axis x = t/2 */
    AffineConstraints<double>
    supports(const double top, const bool straight) const
    {
      AffineConstraints<double> c;
      VectorTools::interpolate_boundary_values(
        MappingQ1<2>(), dof_handler, 2, Functions::ZeroFunction<2>(2), c);
      VectorTools::interpolate_boundary_values(MappingQ1<2>(),
                                               dof_handler,
                                               3,
                                               Functions::ConstantFunction<2>(
                                                 std::vector<double>{0.0, top}),
                                               c);
      if (straight)
        {
          std::vector<Point<2>> X(dof_handler.n_dofs());
          DoFTools::map_dofs_to_support_points(MappingQ1<2>(), dof_handler, X);
          const IndexSet x_dofs = DoFTools::extract_dofs(
            dof_handler, ComponentMask(std::vector<bool>{true, false}));
          for (const auto i : x_dofs)
            if (std::abs(X[i][0] - 0.5 * thickness) < 1e-6 * thickness &&
                !c.is_constrained(i))
              c.add_line(i);
        }
      c.close();
      return c;
    }
  };

  struct Result
  {
    StepReport  report;
    double      deflection = 0;
    std::string log;
    /** CHOLMOD found the tangent of the last solve not positive definite */
    bool last_indefinite = false;
  };

  Result
  compress(const Column &column, const bool straight)
  {
    const AffineConstraints<double> step = column.supports(-push, straight);
    const AffineConstraints<double> correction = column.supports(0.0, straight);
    EquilibriumSystem<2>            system(column.dof_handler,
                                column.quadrature,
                                *column.material);
    system.reinit(correction);
    Parameters::LinearSolver ls;
    ls.type   = Parameters::LinearSolverType::direct;
    ls.direct = Parameters::DirectSolver::cholmod;
    LinearSolver solver;
    solver.configure(ls, MappingQ1<2>(), column.dof_handler);
    Parameters::Solver p;
    p.mode                        = Parameters::SolutionMode::newton;
    p.residual_tolerance_relative = 1e-10;
    p.residual_tolerance_absolute = 1e-10;
    p.update_tolerance            = 1e-10;
    p.max_newton_iterations       = 60;
    p.shift_indefinite            = true;
    Vector<double>     u(column.dof_handler.n_dofs());
    std::ostringstream log;
    Result             r;
    r.report = solve_load_step(system, solver, step, correction, p, u, &log);
    r.log    = log.str();
    r.last_indefinite = solver.statistics().last_indefinite;
    // the axis' sideways deflection at mid-height
    Vector<double> value(2);
    VectorTools::point_value(column.dof_handler,
                             u,
                             Point<2>(0.5 * thickness, 0.5 * length),
                             value);
    r.deflection = std::abs(value[0]);
    return r;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const Column                     column;
  const Result                     free    = compress(column, false);
  const Result                     held    = compress(column, true);
  unsigned int                     escapes = 0;
  for (auto at = free.log.find("saddle: negative curvature");
       at != std::string::npos;
       at = free.log.find("saddle: negative curvature", at + 1))
    ++escapes;
  std::cout << "free column: converged " << yes(free.report.converged)
            << ", stepped off a saddle " << yes(escapes >= 1)
            << ", buckled (mid-height deflection > thickness) "
            << yes(free.deflection > thickness)
            << ", final tangent positive definite "
            << yes(!free.last_indefinite) << std::endl;
  std::cout << "axis held straight: converged " << yes(held.report.converged)
            << ", straight (deflection < 1e-6 thickness) "
            << yes(held.deflection < 1e-6 * thickness)
            << "; the buckled energy is the lower "
            << yes(free.report.state.energy < held.report.state.energy)
            << std::endl;
}
