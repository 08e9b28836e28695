// Assembly speed and its threading: the finite-strain system (internal
// force and consistent tangent, neo-Hookean) on a square mesh of about
// 1M DoFs, Q1 and Q2, assembled on 1 thread and on all threads of the
// machine.  Prints per case: DoFs, seconds per assembly, DoFs per second,
// core-microseconds per DoF (time x threads / DoFs), the thread speed-up,
// and how far 1 and all threads differ: on this uniform mesh deal.II's
// FEValues reuses the mapping data of translated cells on one thread only,
// a round-off difference (on distorted meshes the bits agree, which
// unit/incompressible checks).  Not a test: timings vary with the machine.
//
//   cmake --build build/release --target benchmark_assembly
//   build/release/benchmark_assembly [cells per side for Q1, default 700]

#include <deal.II/base/multithread_info.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>

#include <suture/assembly/equilibrium.h>
#include <suture/material/material.h>

#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <random>

using namespace dealii;
using namespace Suture;

int
main(int argc, char *argv[])
{
  const unsigned int  q1_cells = argc > 1 ? std::atoi(argv[1]) : 700;
  const unsigned int  n_all    = MultithreadInfo::n_threads();
  const double        E = 1e6, nu = 0.4;
  const NeoHookean<2> material(E * nu / ((1 + nu) * (1 - 2 * nu)),
                               E / (2 * (1 + nu)));
  std::cout << "Assembly of the finite-strain system (neo-Hookean, 2D), "
            << n_all << " threads available\n"
            << std::setw(4) << "FE" << std::setw(10) << "DoFs" << std::setw(10)
            << "threads" << std::setw(12) << "s/assembly" << std::setw(12)
            << "MDoFs/s" << std::setw(14) << "core-us/DoF" << '\n';
  for (const unsigned int degree : {1u, 2u})
    {
      Triangulation<2> tria;
      GridGenerator::subdivided_hyper_cube(tria, q1_cells / degree, 0, 0.1);
      const FESystem<2> fe(FE_Q<2>(degree), 2);
      DoFHandler<2>     dof_handler(tria);
      dof_handler.distribute_dofs(fe);
      const QGauss<2>           quadrature(degree + 1);
      EquilibriumSystem<2>      system(dof_handler, quadrature, material);
      AffineConstraints<double> none;
      none.close();
      system.reinit(none);
      Vector<double>                         u(dof_handler.n_dofs());
      std::mt19937                           rng(1);
      std::uniform_real_distribution<double> d(-1e-6, 1e-6);
      for (auto &x : u)
        x = d(rng);

      double         seconds[2];
      Vector<double> force[2];
      for (unsigned int pass = 0; pass < 2; ++pass)
        {
          const unsigned int threads = pass == 0 ? 1 : n_all;
          MultithreadInfo::set_thread_limit(threads);
          system.assemble(u, none, true); // warm-up
          const unsigned int n = 3;
          Timer              timer;
          for (unsigned int i = 0; i < n; ++i)
            system.assemble(u, none, true);
          seconds[pass]     = timer.wall_time() / n;
          force[pass]       = system.internal_force;
          const double dofs = dof_handler.n_dofs();
          std::cout << std::setw(3) << "Q" << degree << std::setw(10)
                    << dof_handler.n_dofs() << std::setw(10) << threads
                    << std::setw(12) << std::setprecision(3) << seconds[pass]
                    << std::setw(12) << dofs / seconds[pass] / 1e6
                    << std::setw(14) << seconds[pass] * threads / dofs * 1e6
                    << '\n';
        }
      MultithreadInfo::set_thread_limit();
      const double scale = force[1].linfty_norm();
      force[0] -= force[1];
      std::cout << "    Q" << degree << ": speed-up on " << n_all << " threads "
                << std::setprecision(3) << seconds[0] / seconds[1] << "; 1 and "
                << n_all << " threads differ by "
                << force[0].linfty_norm() / scale << " of max |f|\n";
    }
}
