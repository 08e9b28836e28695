// The two scenes a run can be: the built-in V-wound (whole, or its left
// half mirrored) and a scene of one's own read from a mesh file.

#include <deal.II/base/function.h>
#include <deal.II/fe/component_mask.h>
#include <deal.II/numerics/vector_tools.h>

#include <suture/assembly/loads.h>
#include <suture/input/parameters.h>
#include <suture/mesh/boundary_ids.h>
#include <suture/mesh/geometry.h>
#include <suture/mesh/scene.h>

#include <filesystem>
#include <sstream>

namespace Suture
{
  using namespace dealii;

  template <int dim>
  Point<dim>
  Scene<dim>::modelled_point(const Point<dim> &x, bool &flipped) const
  {
    const std::optional<double> plane = mirror_plane();
    flipped                           = mirrored() && plane && x[0] > *plane;
    Point<dim> at                     = x;
    if (flipped)
      at[0] = 2 * *plane - x[0];
    return at;
  }

  namespace
  {
    /** The built-in V-wound of the Geometry section. */
    template <int dim>
    class VScene : public Scene<dim>
    {
    public:
      explicit VScene(const Parameters::AllParameters &parameters)
        : parameters(parameters)
        , geometry(parameters.geometry, parameters.stitches.n_sites)
        , half(parameters.geometry.domain == Parameters::Domain::left_half)
      {}

      std::string
      description() const override
      {
        std::ostringstream s;
        s << dim << "D V-wound, L = " << geometry.length
          << " m, H = " << geometry.height << " m, d = " << geometry.depth
          << " m, opening " << geometry.left_half_width << " + "
          << geometry.right_half_width << " m"
          << (half ? "; left half x <= x_c modelled, mirrored" : "");
        return s.str();
      }

      void
      make_coarse_mesh(Triangulation<dim> &coarse,
                       BoundaryNames      &names) const override
      {
        Suture::make_coarse_mesh(parameters, coarse, &names);
      }

      std::string
      mesh_input_file() const override
      {
        return parameters.mesh.generator == Parameters::MeshGenerator::gmsh ?
                 parameters.resolve_path(parameters.mesh.gmsh_file) :
                 std::string();
      }

      bool
      has_wound() const override
      {
        return true;
      }

      void
      add_supports(const Mapping<dim>    &mapping,
                   const DoFHandler<dim> &dofs,
                   const BoundaryNames &,
                   const SceneLoads<dim> *,
                   AffineConstraints<double> &constraints,
                   const bool) const override
      {
        const auto support = [&](const types::boundary_id      id,
                                 const Parameters::SideSupport s,
                                 const unsigned int            normal) {
          if (s == Parameters::SideSupport::free)
            return;
          ComponentMask mask(dim, s == Parameters::SideSupport::clamped);
          mask.set(normal, true);
          VectorTools::interpolate_boundary_values(mapping,
                                                   dofs,
                                                   id,
                                                   Functions::ZeroFunction<dim>(
                                                     dim),
                                                   constraints,
                                                   mask);
        };
        const auto &bc = parameters.boundary_conditions;
        support(BoundaryIds::bottom, bc.bottom, 1);
        support(BoundaryIds::left_side, bc.sides, 0);
        support(BoundaryIds::right_side, bc.sides, 0);
        // the half domain's symmetry line
        if (half)
          support(BoundaryIds::centre_line, Parameters::SideSupport::roller, 0);
      }

      bool
      mirrored() const override
      {
        return half;
      }

      std::optional<double>
      mirror_plane() const override
      {
        return geometry.centre;
      }

      bool
      symmetric_opening() const override
      {
        return geometry.left_half_width == geometry.right_half_width;
      }

      std::string
      corner_name() const override
      {
        return "top corner of the left flank";
      }

      std::set<types::boundary_id>
      surface(const std::string &, const BoundaryNames &) const override
      {
        return {BoundaryIds::top_left, BoundaryIds::top_right};
      }

      std::vector<Point<dim>>
      top_points(const std::vector<double> &x) const override
      {
        std::vector<Point<dim>> points;
        for (const double xi : x)
          {
            Point<dim> p;
            p[0] = xi;
            p[1] = geometry.height;
            if (dim == 3)
              p[dim - 1] = 0.5 * parameters.geometry.wound_length;
            points.push_back(p);
          }
        return points;
      }

      std::string
      pushing_cause() const override
      {
        return "closing the stitches above rotates each half about the "
               "ligament under the apex and presses the lower flanks "
               "together";
      }

    private:
      const Parameters::AllParameters &parameters;
      const VWound                     geometry;
      const bool                       half;
    };

    /** A scene of one's own: a mesh file and the Scene section. */
    template <int dim>
    class FileScene : public Scene<dim>
    {
    public:
      explicit FileScene(const Parameters::AllParameters &parameters)
        : parameters(parameters)
      {}

      std::string
      description() const override
      {
        const Parameters::Scene &scene = parameters.scene;
        std::string              out =
          std::to_string(dim) + "D scene of " +
          std::filesystem::path(parameters.mesh.mesh_file).filename().string();
        if (scene.no_wound())
          return out + ", no wound";
        out += scene.n_wounds() == 1 ?
                 ", wound faces" :
                 ", " + std::to_string(scene.n_wounds()) + " wounds:";
        for (unsigned int w = 0; w < scene.n_wounds(); ++w)
          out += std::string(w > 0 ? ";" : "") + " '" + scene.left_faces[w] +
                 "' and '" + scene.right_faces[w] + "'";
        return out;
      }

      void
      make_coarse_mesh(Triangulation<dim> &coarse,
                       BoundaryNames      &names) const override
      {
        Suture::make_coarse_mesh(parameters, coarse, &names);
        parameters.mesh.check_size(parameters, coarse.n_active_cells());
      }

      std::string
      mesh_input_file() const override
      {
        return parameters.resolve_path(parameters.mesh.mesh_file);
      }

      bool
      has_wound() const override
      {
        return !parameters.scene.no_wound();
      }

      void
      add_supports(const Mapping<dim>        &mapping,
                   const DoFHandler<dim>     &dofs,
                   const BoundaryNames       &names,
                   const SceneLoads<dim>     *loads,
                   AffineConstraints<double> &constraints,
                   const bool                 with_prescribed) const override
      {
        // the named boundaries of the Scene section
        for (const auto &s : parameters.scene.supports)
          {
            ComponentMask mask(dim, false);
            for (unsigned int d = 0; d < dim; ++d)
              mask.set(d, s.component[d]);
            VectorTools::interpolate_boundary_values(
              mapping,
              dofs,
              names.at(s.group),
              Functions::ZeroFunction<dim>(dim),
              constraints,
              mask);
          }
        // prescribed displacements, held like supports (the steps give
        // them their increments); a support's DoF stays the support's
        if (with_prescribed && loads && loads->has_prescribed())
          {
            AffineConstraints<double> prescribed;
            loads->add_homogeneous(mapping, dofs, prescribed);
            for (const auto &line : prescribed.get_lines())
              if (constraints.can_store_line(line.index) &&
                  !constraints.is_constrained(line.index))
                constraints.add_line(line.index);
          }
      }

      std::string
      corner_name() const override
      {
        return "far end of the left face '" +
               parameters.scene.left_faces.front() + "'";
      }

      std::set<types::boundary_id>
      surface(const std::string   &surface,
              const BoundaryNames &names) const override
      {
        return {names.at(surface)};
      }

      std::string
      pushing_cause() const override
      {
        return "the other stitches press the wound faces together there";
      }

    private:
      const Parameters::AllParameters &parameters;
    };
  } // namespace

  template <int dim>
  std::unique_ptr<Scene<dim>>
  make_scene(const Parameters::AllParameters &parameters)
  {
    if (parameters.mesh.generator == Parameters::MeshGenerator::file)
      return std::make_unique<FileScene<dim>>(parameters);
    return std::make_unique<VScene<dim>>(parameters);
  }

  template class Scene<2>;
  template class Scene<3>;
  template std::unique_ptr<Scene<2>>
  make_scene<2>(const Parameters::AllParameters &);
  template std::unique_ptr<Scene<3>>
  make_scene<3>(const Parameters::AllParameters &);
} // namespace Suture
