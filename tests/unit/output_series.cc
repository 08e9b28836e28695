// The VTU/PVD writer on a known field.  Increments i = 0, 1, 2 of the
// homogeneous deformation u = i (a x, b y) on the canonical V-wound mesh
// (Q2, so the field is represented exactly) are written with the stress
// postprocessor of a St. Venant-Kirchhoff material.  This program checks
// the series record; tests/output/check_series.py then reads the files back
// with an independent reader (meshio) and compares every point value with
// the closed forms: u, J = (1 + i a)(1 + i b), and the Cauchy stress of
// F = diag(1 + i a, 1 + i b).

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/vector_tools.h>

#include <suture/input/parameters.h>
#include <suture/io/output.h>
#include <suture/io/postprocess.h>
#include <suture/material/material.h>
#include <suture/mesh/geometry.h>
#include <suture/solver/newton.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <regex>

using namespace dealii;
using namespace Suture;

namespace
{
  class Stretch : public Function<2>
  {
  public:
    Stretch(const double a, const double b)
      : Function<2>(2)
      , a(a)
      , b(b)
    {}

    double
    value(const Point<2> &p, const unsigned int c) const override
    {
      return c == 0 ? a * p[0] : b * p[1];
    }

  private:
    const double a, b;
  };
} // namespace

int
main(int argc, char **argv)
{
  // the series asks the mesh's communicator how many ranks write
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  ParameterHandler                         prm;
  Parameters::AllParameters::declare_parameters(prm);
  Parameters::AllParameters p;
  p.parse_parameters(prm); // the canonical scene's defaults
  p.mesh.global_refinements = 0;
  p.material.law            = Parameters::ConstitutiveLaw::st_venant_kirchhoff;

  Triangulation<2> tria;
  make_mesh(p, tria);
  const FESystem<2> fe(FE_Q<2>(2), 2);
  DoFHandler<2>     dof_handler(tria);
  dof_handler.distribute_dofs(fe);

  const auto                   material = create_material<2>(p.material);
  const StressPostprocessor<2> stress(*material);
  const std::string            dir = "series";
  std::filesystem::create_directories(dir);
  OutputSeries series(dir, "solution");

  const double a = 0.1, b = -0.05;
  for (unsigned int i = 0; i < 3; ++i)
    {
      Vector<double> u(dof_handler.n_dofs());
      VectorTools::interpolate(dof_handler, Stretch(i * a, i * b), u);
      series.write<2>(dof_handler, u, {&stress}, i, 0.5 * i, 2);
    }

  // the .pvd lists every increment with its time, in order
  std::ifstream     in(dir + "/solution.pvd");
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::regex  dataset(
    "<DataSet timestep=\"([^\"]+)\"[^>]*file=\"([^\"]+)\"");
  unsigned int n = 0;
  for (std::sregex_iterator it(text.begin(), text.end(), dataset), end;
       it != end;
       ++it, ++n)
    std::cout << "pvd entry " << n << ": time " << (*it)[1] << ", file "
              << (*it)[2] << ", exists "
              << (std::filesystem::exists(dir + "/" + (*it)[2].str()) ? "yes" :
                                                                        "NO")
              << std::endl;
  std::cout << "pvd entries: " << n << " of 3" << std::endl;
  std::cout << "lambda " << p.material.lambda() << " mu " << p.material.mu()
            << std::endl;

  // a state the VTU cannot hold is a failure, not a result: a NaN
  // displacement, and a stretch of 1e11 (stress ~1e39 Pa, beyond 32-bit
  // floats); neither writes increment 3 nor touches the record
  const auto refused = [&](const Vector<double> &u, const char *what) {
    bool failed = false;
    try
      {
        series.write<2>(dof_handler, u, {&stress}, 3, 1.5, 2);
      }
    catch (const SolveFailure &e)
      {
        failed = std::string(e.what()).find("increment 3") == 0;
      }
    std::cout << what
              << ": refused, naming the increment: " << (failed ? "yes" : "NO")
              << "; nothing written: "
              << (!std::filesystem::exists(dir + "/solution-0003.vtu") &&
                      series.records().size() == 3 ?
                    "yes" :
                    "NO")
              << std::endl;
  };
  Vector<double> u(dof_handler.n_dofs());
  u[7] = std::numeric_limits<double>::quiet_NaN();
  refused(u, "NaN displacement");
  VectorTools::interpolate(dof_handler, Stretch(1e11, 0), u);
  refused(u, "stress beyond 32-bit floats");
}
