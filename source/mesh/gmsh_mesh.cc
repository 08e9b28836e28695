// The gmsh routes of the coarse mesh: the V meshed from its .geo
// (make_gmsh_mesh) and a scene of one's own from a .msh or .geo
// (make_file_mesh).  Every file gmsh would parse is screened first
// (gmsh_input.h), and the mesh is checked before a run (mesh_checks.h).

#include <deal.II/base/geometry_info.h>
#include <deal.II/grid/grid_in.h>

#include <suture/input/parameters.h>
#include <suture/mesh/cad_manifold.h>
#include <suture/mesh/geometry.h>
#include <suture/mesh/gmsh_input.h>
#include <suture/mesh/gmsh_session.h>
#include <suture/mesh/mesh_checks.h>

#include <gmsh.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace Suture
{
  using namespace dealii;

  namespace
  {
    bool gmsh_started = false;
  }

  void
  start_gmsh()
  {
    stop_gmsh();
    gmsh::initialize();
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.Verbosity", 1);
    gmsh_started = true;
  }

  void
  stop_gmsh()
  {
    if (gmsh_started)
      gmsh::finalize();
    gmsh_started = false;
  }

  std::string
  finalize_gmsh_after_error()
  {
    std::string why;
    try
      {
        gmsh::logger::getLastError(why);
      }
    catch (...)
      {}
    gmsh::finalize();
    gmsh_started = false;
    return why;
  }

  namespace
  {
    /** The words for a gmsh entity of dimension @p d. */
    std::string
    group_kind(const int d)
    {
      return d == 1 ? "curve" : d == 2 ? "surface" : "volume";
    }

    /** The names of the physical groups of dimension @p d by tag (an
     * unnamed one: "<kind> <tag>"). */
    std::map<int, std::string>
    physical_names(const int d)
    {
      std::map<int, std::string> out;
      gmsh::vectorpair           groups;
      gmsh::model::getPhysicalGroups(groups, d);
      for (const auto &[gd, tag] : groups)
        {
          std::string name;
          gmsh::model::getPhysicalName(gd, tag, name);
          out[tag] =
            name.empty() ? group_kind(d) + " " + std::to_string(tag) : name;
        }
      return out;
    }

    /** Why gmsh's elements of types @p types are not this program's cells
     * in @p dim dimensions (quadrilaterals, hexahedra); empty if they are. */
    std::string
    element_defect(const int dim, const std::vector<int> &types)
    {
      const int   wanted = dim == 2 ? 3 : 5; // gmsh's quadrangle, hexahedron
      const char *cells  = dim == 2 ? "quadrilaterals" : "hexahedra";
      for (const int type : types)
        if (type != wanted)
          {
            const std::map<int, std::string> kinds = {{2, "triangles"},
                                                      {4, "tetrahedra"},
                                                      {6, "prisms"},
                                                      {7, "pyramids"}};
            const auto                       it    = kinds.find(type);
            return "gmsh meshes it with " +
                   (it == kinds.end() ? std::string("other elements") :
                                        it->second) +
                   ", and this program needs " + cells + ": " +
                   (dim == 2 ?
                      "recombine them ('Recombine Surface{...};' or "
                      "'Mesh.RecombineAll = 1;' in the file)" :
                      "extrude recombined quadrilaterals ('Extrude {...} "
                      "{ Surface{...}; Layers{n}; Recombine; }') or mesh "
                      "the volumes as transfinite and recombined ones");
          }
      return "";
    }

    /**
     * The cells gmsh will make of the open model in @p dim dimensions,
     * estimated from its curves' mesh (quick to make, whatever the sizes):
     * the model's bounding box over the mean edge length of that mesh to
     * the power @p dim.
     */
    double
    estimated_cells(const int dim)
    {
      // nothing to mesh: the caller says so once gmsh has tried
      gmsh::vectorpair entities;
      gmsh::model::getEntities(entities, dim);
      if (entities.empty())
        return 0;
      gmsh::model::mesh::generate(1);
      std::vector<std::size_t> tags;
      std::vector<double>      coords, parametric;
      gmsh::model::mesh::getNodes(
        tags, coords, parametric, -1, -1, true, false);
      std::map<std::size_t, Point<3>> node;
      for (std::size_t k = 0; k < tags.size(); ++k)
        node[tags[k]] =
          Point<3>(coords[3 * k], coords[3 * k + 1], coords[3 * k + 2]);
      std::vector<int>                      types;
      std::vector<std::vector<std::size_t>> elements, nodes;
      gmsh::model::mesh::getElements(types, elements, nodes, 1, -1);
      double       length = 0;
      unsigned int edges  = 0;
      for (const std::vector<std::size_t> &n : nodes)
        for (std::size_t k = 0; k + 1 < n.size(); k += 2)
          if (node.count(n[k]) > 0 && node.count(n[k + 1]) > 0)
            {
              length += node[n[k]].distance(node[n[k + 1]]);
              ++edges;
            }
      double x0, y0, z0, x1, y1, z1;
      gmsh::model::getBoundingBox(-1, -1, x0, y0, z0, x1, y1, z1);
      const double measure =
        dim == 2 ? (x1 - x0) * (y1 - y0) : (x1 - x0) * (y1 - y0) * (z1 - z0);
      if (edges == 0 || !(length > 0) || !(measure > 0))
        return 0;
      return measure / std::pow(length / edges, dim);
    }

    /**
     * Open @p file in gmsh (after @p prepare, e.g. the onelab values of a
     * script), mesh it in @p dim dimensions unless it is a .msh, and read
     * the mesh into @p tria (boundary ids = physical curve (2D) or surface
     * (3D) tags, material ids = physical surface (2D) or volume (3D)
     * tags).  Returns the boundary groups' names by tag, and in
     * @p regions (if given) the cell groups' names.  Throws InputError
     * naming @p entry if gmsh cannot open or mesh it, or if its cells are
     * not all quadrilaterals (hexahedra).
     */
    template <int dim>
    std::map<int, std::string>
    read_with_gmsh(
      const std::string                 &file,
      const std::string                 &entry,
      const std::function<void()>       &prepare,
      const std::string                 &expected,
      Triangulation<dim>                &tria,
      std::map<int, std::string>        *regions        = nullptr,
      const std::function<void(double)> &check_estimate = [](double) {})
    {
      const bool is_mesh    = std::filesystem::path(file).extension() == ".msh";
      const std::string who = "parameter '" + entry + "' = " + file;
      if (is_mesh)
        check_gmsh_input(file, who);
      else
        check_gmsh_script(file, who);
      const std::filesystem::path msh =
        std::filesystem::temp_directory_path() /
        ("suture-" + std::to_string(::getpid()) + ".msh");

      std::string                shape;
      std::map<int, std::string> boundaries;
      start_gmsh();
      // the file's model, which stays loaded for the curved faces'
      // manifolds until gmsh is next started
      std::string model;
      try
        {
          prepare();
          gmsh::open(file);
          gmsh::model::getCurrent(model);
          if (!is_mesh)
            {
              // the size checked before the mesh is made; a large one
              // says so and shows gmsh's progress
              const double cells = estimated_cells(dim);
              check_estimate(cells);
              if (cells > 2e5)
                {
                  std::cout << "Meshing " << file << " with gmsh: about "
                            << std::setprecision(3) << cells
                            << " cells estimated from its curves' mesh; "
                               "gmsh's progress follows"
                            << std::endl;
                  gmsh::option::setNumber("General.Terminal", 1);
                  gmsh::option::setNumber("General.Verbosity", 4);
                }
              // gmsh throws its errors inside its OpenMP regions, where
              // no exception can leave (std::terminate: a recombination
              // that fails, 'Perfect Match failed in quadrangulation'):
              // logged instead, and the last one refused after
              gmsh::option::setNumber("General.AbortOnError", 0);
              gmsh::model::mesh::generate(dim);
              gmsh::option::setNumber("General.AbortOnError", 2);
              gmsh::option::setNumber("General.Terminal", 0);
              gmsh::option::setNumber("General.Verbosity", 1);
              std::string error;
              gmsh::logger::getLastError(error);
              if (!error.empty())
                throw std::runtime_error(error);
            }
          std::vector<int> types;
          gmsh::model::mesh::getElementTypes(types, dim);
          if (types.empty())
            shape =
              (is_mesh ? "it holds no " + group_kind(dim) + " elements" :
                         "it defines no " + group_kind(dim) + " to mesh") +
              (dim == 3 ? " (a 3D scene needs a volume mesh)" : "");
          else
            shape = element_defect(dim, types);
          boundaries = physical_names(dim - 1);
          if (regions != nullptr)
            *regions = physical_names(dim);
          gmsh::option::setNumber("Mesh.MshFileVersion", 2.2);
          gmsh::option::setNumber("Mesh.SaveAll", 0);
          gmsh::write(msh.string());
        }
      catch (const InputError &)
        {
          finalize_gmsh_after_error();
          throw;
        }
      catch (...)
        {
          const std::string why = finalize_gmsh_after_error();
          std::filesystem::remove(msh);
          throw InputError("parameter '" + entry + "' = " + file +
                           " is not allowed: gmsh cannot " +
                           (is_mesh ? "read" : "mesh") + " it" +
                           (why.empty() ? std::string() : " (" + why + ")") +
                           "; it must be " + expected);
        }
      if (!shape.empty())
        {
          stop_gmsh();
          std::filesystem::remove(msh);
          throw InputError("parameter '" + entry + "' = " + file +
                           " is not allowed: " + shape);
        }

      tria.clear();
      GridIn<dim> grid_in;
      grid_in.attach_triangulation(tria);
      try
        {
          std::ifstream in(msh);
          grid_in.read_msh(in);
        }
      catch (const std::exception &e)
        {
          std::filesystem::remove(msh);
          throw InputError("parameter '" + entry + "' = " + file +
                           " is not allowed: its mesh cannot be read (" +
                           std::string(e.what()).substr(0, 200) + ")");
        }
      std::filesystem::remove(msh);
      // refinement follows the file's curved faces (none: gmsh stops)
      if (attach_cad_manifolds(model, tria) == 0)
        stop_gmsh();
      return boundaries;
    }
  } // namespace

  // ------------------------------------------------------------ gmsh mesh
  void
  make_gmsh_mesh(const VWound           &g,
                 const Parameters::Mesh &mesh,
                 const std::string      &geo_file,
                 Triangulation<2>       &tria)
  {
    const std::string entry = "Mesh/Gmsh geometry file";
    read_with_gmsh<2>(
      geo_file,
      entry,
      [&]() {
        const std::vector<std::pair<std::string, double>> values = {
          {"L", g.length},
          {"H", g.height},
          {"d", g.depth},
          {"xc", g.centre},
          {"wl", g.left_half_width},
          {"wr", g.right_half_width},
          {"n", g.n_sites},
          {"lc_wound", mesh.gmsh_size_at_wound},
          {"lc_far", mesh.gmsh_size_far}};
        for (const auto &[name, value] : values)
          gmsh::onelab::setNumber("Suture/" + name, {value});
      },
      "a gmsh .geo script with the physical curves of "
      "parameters/v_wound.geo",
      tria);

    // Every boundary face must carry one of the file's physical curve ids,
    // and that id must be the one its position says.
    for (const auto &cell : tria.active_cell_iterators())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary() &&
            face->boundary_id() != g.classify(face->center()))
          throw InputError(
            "parameter '" + entry + "' = " + geo_file +
            " is not allowed: its boundary face at (" +
            Utilities::to_string(face->center()[0]) + ", " +
            Utilities::to_string(face->center()[1]) + ") " +
            (face->boundary_id() == 0 ?
               std::string("belongs to no physical curve") :
               "is in physical curve " + std::to_string(face->boundary_id())) +
            ", where its position says '" +
            BoundaryIds::name(g.classify(face->center())) + "' (" +
            std::to_string(g.classify(face->center())) +
            "); the file must name its curves as parameters/v_wound.geo "
            "does");
    check_cells(tria, "parameter '" + entry + "' = " + geo_file);
  }

  // ------------------------------------------------------------ file mesh
  template <int dim>
  void
  make_file_mesh(const Parameters::AllParameters &p,
                 Triangulation<dim>              &tria,
                 BoundaryNames                   &names)
  {
    const std::string entry = "Mesh/Mesh file";
    const std::string file  = p.resolve_path(p.mesh.mesh_file);
    // the names of the boundary (curve, surface) and region (surface,
    // volume) groups
    const std::string          face_group = "physical " + group_kind(dim - 1);
    const std::string          cell_group = "physical " + group_kind(dim);
    std::map<int, std::string> surfaces;
    const std::map<int, std::string> curves = read_with_gmsh<dim>(
      file,
      entry,
      []() {},
      std::string("a gmsh .msh or .geo file of ") +
        (dim == 2 ? "quadrilaterals" : "hexahedra"),
      tria,
      &surfaces,
      [&](const double cells) { p.mesh.check_size(p, cells, true); });

    // the file's tags to this program's ids
    names.clear();
    std::map<types::boundary_id, types::boundary_id> id_of;
    types::boundary_id                               next = BoundaryIds::n_ids;
    for (const auto &[tag, name] : curves)
      {
        types::boundary_id id = next;
        for (unsigned int w = 0; w < p.scene.n_wounds(); ++w)
          for (const bool right : {false, true})
            if (name == (right ? p.scene.right_faces : p.scene.left_faces)[w])
              id = BoundaryIds::wound_face(w, right);
        if (id == next)
          ++next;
        if (next >= BoundaryIds::first_extra_wound)
          throw InputError("parameter '" + entry + "' = " + p.mesh.mesh_file +
                           " is not allowed: it has more than " +
                           std::to_string(BoundaryIds::first_extra_wound -
                                          BoundaryIds::n_ids) +
                           " " + face_group + "s");
        if (names.count(name) > 0)
          throw InputError("parameter '" + entry + "' = " + p.mesh.mesh_file +
                           " is not allowed: two " + face_group +
                           "s are named '" + name + "'");
        names[name] = id;
        id_of[tag]  = id;
      }
    std::string known;
    for (const auto &[tag, name] : curves)
      known += (known.empty() ? "'" : ", '") + name + "'";
    const auto need = [&](const std::string &name, const std::string &where) {
      if (names.count(name) == 0)
        throw InputError("parameter '" + where + "' = '" + name +
                         "' is not allowed: the mesh file " + p.mesh.mesh_file +
                         " has no " + face_group + " of that name (it has " +
                         (known.empty() ? std::string("none") : known) + ")");
    };
    if (!p.scene.no_wound())
      {
        for (const std::string &name : p.scene.left_faces)
          need(name, "Scene/Left wound face");
        for (const std::string &name : p.scene.right_faces)
          need(name, "Scene/Right wound face");
      }
    for (const auto &s : p.scene.supports)
      need(s.group, "Scene/Supports");
    for (const auto &s : p.scene.prescribed)
      need(s.group, "Scene/Prescribed displacements");
    for (const auto &s : p.scene.tractions)
      need(s.group, "Scene/Tractions");
    for (const auto &s : p.scene.pressures)
      need(s.group, "Scene/Pressures");
    if (!p.orientation_study.skin_surface.empty())
      need(p.orientation_study.skin_surface, "Orientation study/Skin surface");
    for (const auto &cell : tria.active_cell_iterators())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary())
          {
            const auto it = id_of.find(face->boundary_id());
            face->set_boundary_id(it == id_of.end() ? 0 : it->second);
          }

    // the regions: material id k for the k-th of 'Scene/Regions' (from 1),
    // 0 for the cells of every other surface or volume (the Material
    // section's law)
    std::string known_surfaces;
    for (const auto &[tag, name] : surfaces)
      known_surfaces += (known_surfaces.empty() ? "'" : ", '") + name + "'";
    std::map<types::material_id, types::material_id> region_of;
    for (unsigned int k = 0; k < p.scene.regions.size(); ++k)
      {
        bool found = false;
        for (const auto &[tag, name] : surfaces)
          if (name == p.scene.regions[k].group)
            {
              region_of[tag] = k + 1;
              found          = true;
            }
        if (!found)
          throw InputError(
            "parameter 'Scene/Regions' = '" + p.scene.regions[k].group +
            "' is not allowed: the mesh file " + p.mesh.mesh_file + " has no " +
            cell_group + " of that name (it has " +
            (known_surfaces.empty() ? std::string("none") : known_surfaces) +
            ")");
      }
    for (const auto &cell : tria.active_cell_iterators())
      {
        const auto it = region_of.find(cell->material_id());
        cell->set_material_id(it == region_of.end() ? 0 : it->second);
      }

    // proper cells, joined where they meet, every piece held
    const std::string who = "parameter '" + entry + "' = " + p.mesh.mesh_file;
    check_cells(tria, who);
    // a 3D wound's sites lie on the skin surface z = 0, the tissue below
    // it: a mesh with tissue above would have them on another surface
    if (dim == 3 && !p.scene.no_wound())
      {
        double size = 0, top = -std::numeric_limits<double>::max();
        for (const Point<dim> &v : tria.get_vertices())
          {
            size = std::max(size, v.distance(tria.get_vertices()[0]));
            top  = std::max(top, v[dim - 1]);
          }
        std::ostringstream z;
        z << top;
        if (top > 1e-9 * size)
          throw InputError(
            who + " is not allowed: its tissue reaches z = " + z.str() +
            " m, above z = 0. A 3D scene with a wound has its skin surface at "
            "z = 0 and the tissue below it (z <= 0), and the stitch sites lie "
            "where the wound faces meet z = 0; move the mesh so that its "
            "skin surface is z = 0 (in gmsh: Translate {0, 0, -" +
            z.str() + "} { Volume{:}; })");
      }
    std::set<types::boundary_id> held;
    for (const auto &s : p.scene.supports)
      held.insert(names.at(s.group));
    for (const auto &s : p.scene.prescribed)
      held.insert(names.at(s.group));
    std::vector<std::pair<types::boundary_id, types::boundary_id>> tied;
    if (!p.scene.no_wound() && p.stitches.n_inserted > 0)
      for (unsigned int w = 0; w < p.scene.n_wounds(); ++w)
        tied.emplace_back(BoundaryIds::wound_face(w, false),
                          BoundaryIds::wound_face(w, true));
    check_held(tria, held, tied, who);
  }

  template void
  make_file_mesh(const Parameters::AllParameters &,
                 Triangulation<2> &,
                 BoundaryNames &);
  template void
  make_file_mesh(const Parameters::AllParameters &,
                 Triangulation<3> &,
                 BoundaryNames &);
} // namespace Suture
