#include <deal.II/base/exceptions.h>

#include <suture/solver/sparse_cholesky.h>

#include <cholmod.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace Suture
{
  using namespace dealii;

  struct SparseCholesky::Data
  {
    cholmod_common  common;
    cholmod_sparse *A = nullptr;
    cholmod_factor *L = nullptr;
    /** the pattern A was analysed for: size, entries, hash of the
     * column indices */
    std::size_t   rows = 0, entries = 0;
    std::uint64_t hash         = 0;
    std::size_t   failed_pivot = 0;

    void
    free_matrix()
    {
      if (A != nullptr)
        cholmod_free_sparse(&A, &common);
      if (L != nullptr)
        cholmod_free_factor(&L, &common);
    }
  };

  namespace
  {
    void
    check(const cholmod_common &c, const char *what)
    {
      if (c.status < CHOLMOD_OK)
        throw std::runtime_error(
          std::string("CHOLMOD ") + what + " failed with status " +
          std::to_string(c.status) +
          (c.status == CHOLMOD_OUT_OF_MEMORY ? " (out of memory)" : ""));
    }
  } // namespace

  SparseCholesky::SparseCholesky(const CholeskyOrdering ordering)
    : data(std::make_unique<Data>())
  {
    cholmod_common &c = data->common;
    cholmod_start(&c);
    c.print         = 0;
    c.error_handler = nullptr;
    c.supernodal    = CHOLMOD_SUPERNODAL;
    // a failed factorisation stops at the first bad pivot
    c.quick_return_if_not_posdef = 1;
    c.nmethods                   = 1;
    c.method[0].ordering = ordering == CholeskyOrdering::nested_dissection ?
                             CHOLMOD_METIS :
                             CHOLMOD_AMD;
    c.postorder          = 1;
  }

  SparseCholesky::~SparseCholesky()
  {
    data->free_matrix();
    cholmod_finish(&data->common);
  }

  std::size_t
  SparseCholesky::pivot() const
  {
    return data->failed_pivot;
  }

  bool
  SparseCholesky::factorize(const SparseMatrix<double> &K, const double shift)
  {
    Assert(K.m() == K.n(), ExcNotQuadratic());
    const SparsityPattern &pattern = K.get_sparsity_pattern();
    const std::size_t      n       = K.m();
    cholmod_common        &c       = data->common;

    // the upper triangle in compressed columns: by symmetry, column i
    // holds row i's entries left of (and at) the diagonal, which deal.II
    // stores first; sorted, the diagonal last
    std::size_t   entries = 0;
    std::uint64_t hash    = 1469598103934665603ull;
    for (std::size_t i = 0; i < n; ++i)
      for (auto e = pattern.begin(i); e != pattern.end(i); ++e)
        if (e->column() <= i)
          {
            ++entries;
            hash = (hash ^ e->column()) * 1099511628211ull;
          }
    const bool same_pattern = data->L != nullptr && n == data->rows &&
                              entries == data->entries && hash == data->hash;
    if (!same_pattern)
      {
        data->free_matrix();
        data->A = cholmod_allocate_sparse(n,
                                          n,
                                          entries,
                                          /*sorted*/ 1,
                                          /*packed*/ 1,
                                          /*stype*/ 1,
                                          CHOLMOD_REAL,
                                          &c);
        check(c, "allocation");
      }
    auto       *column_start = static_cast<int *>(data->A->p);
    auto       *row          = static_cast<int *>(data->A->i);
    auto       *value        = static_cast<double *>(data->A->x);
    std::size_t k            = 0;
    for (std::size_t i = 0; i < n; ++i)
      {
        column_start[i] = int(k);
        double diagonal = 0;
        for (auto e = K.begin(i); e != K.end(i); ++e)
          if (e->column() < i)
            {
              row[k]   = int(e->column());
              value[k] = e->value();
              ++k;
            }
          else if (e->column() == i)
            diagonal = e->value();
        row[k]   = int(i);
        value[k] = diagonal + shift * std::abs(diagonal);
        ++k;
      }
    column_start[n] = int(k);
    // deal.II's rows are sorted after the diagonal, so the columns are
    // sorted (the diagonal is the largest row index of its column)

    if (!same_pattern)
      {
        data->L = cholmod_analyze(data->A, &c);
        check(c, "analysis");
        data->rows    = n;
        data->entries = entries;
        data->hash    = hash;
        ++analyses;
      }
    cholmod_factorize(data->A, data->L, &c);
    check(c, "factorisation");
    if (c.status == CHOLMOD_NOT_POSDEF)
      {
        // L->minor counts in the permuted order
        data->failed_pivot =
          static_cast<const int *>(data->L->Perm)[data->L->minor];
        return false;
      }
    return true;
  }

  void
  SparseCholesky::solve(Vector<double> &x, const Vector<double> &b)
  {
    Assert(data->L != nullptr, ExcMessage("factorize() first"));
    cholmod_common &c = data->common;
    cholmod_dense   rhs;
    rhs.nrow                = b.size();
    rhs.ncol                = 1;
    rhs.nzmax               = b.size();
    rhs.d                   = b.size();
    rhs.x                   = const_cast<double *>(b.begin());
    rhs.z                   = nullptr;
    rhs.xtype               = CHOLMOD_REAL;
    rhs.dtype               = CHOLMOD_DOUBLE;
    cholmod_dense *solution = cholmod_solve(CHOLMOD_A, data->L, &rhs, &c);
    check(c, "solve");
    const auto *s = static_cast<const double *>(solution->x);
    x.reinit(b.size(), true);
    std::copy(s, s + b.size(), x.begin());
    cholmod_free_dense(&solution, &c);
  }
} // namespace Suture
