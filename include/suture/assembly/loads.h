#ifndef suture_assembly_loads_h
#define suture_assembly_loads_h

#include <deal.II/base/function_parser.h>
#include <deal.II/base/tensor_function.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/affine_constraints.h>

#include <suture/mesh/geometry.h>
#include <suture/mesh/scene_parameters.h>

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

/**
 * What a scene read from a file prescribes besides its supports and
 * stitches ('Scene/Prescribed displacements', 'Tractions', 'Body force'):
 * muparser expressions of the reference position and the load factor
 * lambda, which follows 'Scene/Load curve' over the run's load parameter.
 * The driver sets the load parameter of each load step; the equilibrium
 * system reads the forces, the step's constraints the displacements.
 */
namespace Suture
{
  /**
   * The load factor over the load parameter: piecewise linear through its
   * points (load, factor), the first factor before the first point and the
   * last beyond the last.
   */
  class LoadCurve
  {
  public:
    explicit LoadCurve(std::vector<std::pair<double, double>> points);

    double
    operator()(const double t) const;

  private:
    std::vector<std::pair<double, double>> points;
  };

  /** A vector of muparser expressions of x, y (z) and lambda, read as a
   * tensor-valued function (the time is lambda). */
  template <int dim>
  class ParsedVector : public dealii::TensorFunction<1, dim>
  {
  public:
    explicit ParsedVector(const std::vector<std::string> &expressions);

    dealii::Tensor<1, dim>
    value(const dealii::Point<dim> &p) const override;

    /** lambda of the expressions */
    void
    set_factor(const double lambda);

  private:
    dealii::FunctionParser<dim> f;
  };

  template <int dim>
  class SceneLoads
  {
  public:
    /** The loads of @p scene on the boundaries of @p names (every group
     * named must be one; the mesh reader has checked). */
    SceneLoads(const Parameters::Scene &scene, const BoundaryNames &names);

    /** Set the load parameter @p t: lambda = curve(t) in every
     * expression. */
    void
    set_load(const double t);

    /** lambda at the last set_load() */
    double
    factor() const;

    /** Tractions, pressures or a body force act (the forces of the
     * residual). */
    bool
    has_forces() const;

    /** Displacements are prescribed somewhere. */
    bool
    has_prescribed() const;

    /** The body force per reference volume (nullptr: none). */
    const dealii::TensorFunction<1, dim> *
    body_force() const;

    /** The dead tractions per reference area by boundary id. */
    const std::map<dealii::types::boundary_id,
                   const dealii::TensorFunction<1, dim> *> &
    tractions() const;

    /** The follower pressures [Pa] by boundary id. */
    const std::map<dealii::types::boundary_id, const dealii::Function<dim> *> &
    pressures() const;

    /** Every prescribed component of @p dofs, held at zero (a support's
     * line) in @p constraints. */
    void
    add_homogeneous(const dealii::Mapping<dim>        &mapping,
                    const dealii::DoFHandler<dim>     &dofs,
                    dealii::AffineConstraints<double> &constraints) const;

    /** The prescribed value of every prescribed DoF of @p dofs this rank
     * knows, at the current factor [m]. */
    std::map<dealii::types::global_dof_index, double>
    prescribed_values(const dealii::Mapping<dim>    &mapping,
                      const dealii::DoFHandler<dim> &dofs) const;

  private:
    LoadCurve curve;
    double    lambda = 0;
    /** per boundary with prescribed components: the dim expressions (0
     * where free) and the mask of the prescribed ones */
    struct Prescribed
    {
      dealii::types::boundary_id                   id;
      std::unique_ptr<dealii::FunctionParser<dim>> function;
      std::vector<bool>                            mask;
    };
    std::vector<Prescribed>                         prescribed;
    std::vector<std::unique_ptr<ParsedVector<dim>>> traction_functions;
    std::map<dealii::types::boundary_id, const dealii::TensorFunction<1, dim> *>
                                       traction_by_id;
    std::unique_ptr<ParsedVector<dim>> body;
    std::vector<std::unique_ptr<dealii::FunctionParser<dim>>>
      pressure_functions;
    std::map<dealii::types::boundary_id, const dealii::Function<dim> *>
      pressure_by_id;
  };

  /**
   * Refuse (InputError naming the entry, the expression, the point and the
   * factor) a load of @p scene that is not a finite number somewhere on
   * its boundary (the body force: in the body) for a factor of the load
   * curve: the expressions are evaluated at the vertices of the coarse
   * mesh @p coarse and at points between them and their faces' (cells')
   * centres, for every factor of the curve's points and 64 between its
   * smallest and largest.  Every rank holds the coarse mesh, so all refuse
   * alike.
   */
  template <int dim>
  void
  check_loads_finite(const Parameters::Scene          &scene,
                     const BoundaryNames              &names,
                     const dealii::Triangulation<dim> &coarse);
} // namespace Suture

#endif
