#ifndef suture_adaptivity_admissible_state_h
#define suture_adaptivity_admissible_state_h

#include <deal.II/base/quadrature.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/affine_constraints.h>

#include <functional>

/**
 * A state carried to a refined mesh made admissible where it is not.  A Q2
 * field whose det F is positive at its old quadrature points can be
 * negative between them (near a bite end, where a tie pulls hard), and the
 * children's quadrature points sample those places: the state then has no
 * energy there, and Newton cannot start from it (the re-equilibration
 * used to fall back to a fresh solve of the whole sequence).
 */
namespace Suture
{
  /** What flatten_inverted_cells() did. */
  struct Flattening
  {
    /** the cells flattened, over all ranks, and the rounds it took */
    unsigned int cells = 0, rounds = 0;
    /** false: cells were still inverted after the last round */
    bool admissible = true;
  };

  /**
   * On every cell with det F = det(I + Grad u) <= 0 at a point of
   * @p quadrature, replace the displacement @p u by the d-linear
   * interpolant of its vertex values.  With the cell's straight sides the
   * deformed cell is then d-linear too, and in 2D its det F is positive
   * throughout if it is at the vertices (the Jacobian determinant of a
   * bilinear map is affine in each coordinate).  The cells this makes
   * inverted are flattened in the next round, up to @p max_rounds rounds.
   * The DoFs @p held constrains (supports, hanging nodes) keep their
   * values; @p hanging is distributed after each round.  An edge or face
   * DoF gets the same value from either of its cells, and every rank
   * evaluates its ghost cells too, so that it sets its own DoFs as the
   * other cells' owners would.  @p read returns @p u with the locally
   * relevant DoFs as ghosts (it may return @p u itself on one rank).  The
   * finite element is FE_Q^dim.
   */
  template <int dim, class VectorType>
  Flattening
  flatten_inverted_cells(const dealii::Mapping<dim>                &mapping,
                         const dealii::DoFHandler<dim>             &dofs,
                         const dealii::Quadrature<dim>             &quadrature,
                         const dealii::AffineConstraints<double>   &held,
                         const dealii::AffineConstraints<double>   &hanging,
                         const std::function<const VectorType &()> &read,
                         VectorType                                &u,
                         const unsigned int max_rounds = 4);
} // namespace Suture

#endif
