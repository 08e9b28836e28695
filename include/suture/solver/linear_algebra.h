#ifndef suture_solver_linear_algebra_h
#define suture_solver_linear_algebra_h

#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

/**
 * The two linear-algebra back ends of the equilibrium system (as step-40
 * and ASPECT's LinearAlgebra namespace): deal.II's own vectors and sparse
 * matrices on one process, Trilinos' distributed ones over MPI ranks on a
 * parallel::distributed::Triangulation.
 */
namespace Suture
{
  /** One process: every DoF is owned; assembly reads the vector itself. */
  struct SerialAlgebra
  {
    using Vector                      = dealii::Vector<double>;
    using Matrix                      = dealii::SparseMatrix<double>;
    static constexpr bool distributed = false;
  };

  /**
   * MPI ranks: vectors hold the locally owned DoFs (ghosted copies are made
   * where neighbours' values are read), the matrix its owned rows.
   */
  struct DistributedAlgebra
  {
    using Vector                      = dealii::TrilinosWrappers::MPI::Vector;
    using Matrix                      = dealii::TrilinosWrappers::SparseMatrix;
    static constexpr bool distributed = true;
  };
} // namespace Suture

#endif
