#ifndef suture_solver_sparse_cholesky_h
#define suture_solver_sparse_cholesky_h

#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <cstddef>
#include <memory>

/**
 * Sparse Cholesky factorisation of the symmetric tangent: CHOLMOD's
 * supernodal LL^T (SuiteSparse, the BLAS doing the dense work) with a
 * fill-reducing ordering chosen once per sparsity pattern.  The symbolic
 * analysis (ordering, elimination tree, supernodes) is kept while the
 * pattern stays, so the Newton iterations of a mesh only refactorise.
 */
namespace Suture
{
  /** How the Cholesky factor is ordered. */
  enum class CholeskyOrdering
  {
    /** METIS nested dissection */
    nested_dissection,
    /** approximate minimum degree */
    minimum_degree
  };

  class SparseCholesky
  {
  public:
    explicit SparseCholesky(
      const CholeskyOrdering ordering = CholeskyOrdering::nested_dissection);
    ~SparseCholesky();
    SparseCholesky(const SparseCholesky &) = delete;
    SparseCholesky &
    operator=(const SparseCholesky &) = delete;

    /**
     * Factorise @p K, which must be symmetric (its upper triangle is read),
     * with its diagonal raised to K_ii + @p shift |K_ii|.  Reuses the
     * symbolic analysis if K has the pattern of the last call.  Returns
     * false if the matrix is not positive definite (pivot() says where;
     * solve() must not be called then).  Throws if CHOLMOD fails otherwise
     * (memory).
     */
    bool
    factorize(const dealii::SparseMatrix<double> &K, const double shift = 0);

    /** x = K^-1 b with the last factor. */
    void
    solve(dealii::Vector<double> &x, const dealii::Vector<double> &b);

    /** the row (DoF) at which the last failed factorisation met a
     * non-positive pivot */
    std::size_t
    pivot() const;

    /** symbolic analyses so far */
    unsigned int analyses = 0;

  private:
    struct Data;
    std::unique_ptr<Data> data;
  };
} // namespace Suture

#endif
