
#include <suture/input/parameter_checks.h>
#include <suture/mesh/mesh_parameters.h>

#include <filesystem>
#include <fstream>

namespace Suture
{
  using namespace dealii;

  namespace Parameters
  {
    void
    Mesh::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Mesh");
      {
        prm.declare_entry("Generator",
                          "builtin",
                          Patterns::Selection("builtin|graded|gmsh|file"),
                          "'builtin': structured mapped quadrilateral blocks "
                          "(no external tool); its rows through the bite "
                          "ends cross the whole section. 'graded': "
                          "unstructured quadrilaterals (gmsh's API) graded "
                          "toward the flanks, the apex and the bite ends by "
                          "the 'Graded ...' sizes, with a vertex at every "
                          "stitch site and bite end and near-square cells "
                          "away from the wound; mirror-symmetric for a "
                          "symmetric V. 'gmsh': mesh the .geo file given by "
                          "'Gmsh geometry file' with gmsh's API. 'file': a "
                          "scene of one's own, read from 'Mesh file' (a gmsh "
                          ".msh, or a .geo meshed by gmsh's API), whose "
                          "named groups the Scene section refers to; the "
                          "Geometry section's V entries then do not apply.");
        prm.declare_entry("Elements along flank",
                          "10",
                          Patterns::Integer(1),
                          "Element layers from the apex to the top surface "
                          "(builtin). Must be a multiple of 'Stitches/Number "
                          "of sites' so that every stitch site is a vertex. "
                          "With 'Stitches/Bite width' > 0 a layer boundary "
                          "is also put at both ends of every bite (a plain "
                          "one within a quarter spacing is moved there), so "
                          "that every mesh ties exactly the bite width.");
        prm.declare_entry("Elements below apex",
                          "4",
                          Patterns::Integer(1),
                          "Element layers through the thickness between the "
                          "bottom and the apex (builtin).");
        prm.declare_entry("Elements along half-length",
                          "12",
                          Patterns::Integer(1),
                          "Elements along x on each side of the wound, from "
                          "the side boundary to the wound (builtin).");
        prm.declare_entry("Grading toward wound",
                          "4",
                          Patterns::Double(1.0),
                          "Ratio of the largest element length along x (at "
                          "the side boundary) to the smallest (at the wound); "
                          "1 is uniform (builtin).");
        prm.declare_entry(
          "Gmsh geometry file",
          "v_wound.geo",
          Patterns::FileName(),
          "gmsh .geo file of the V-wound (Generator = gmsh); "
          "a relative path refers to the folder of the "
          "parameter file that sets it. Its physical curves carry the "
          "boundary ids, its DefineConstant[] values are "
          "overridden by the Geometry section.");
        prm.declare_entry("Mesh file",
                          "",
                          Patterns::FileName(),
                          "Generator = file: the mesh of the scene, a gmsh "
                          ".msh file or a .geo script (meshed by gmsh's API; "
                          "a script that runs programs or writes files is "
                          "refused). Quadrilaterals only (recombined); its "
                          "physical curves name the boundaries the Scene "
                          "section refers to. In 3D ('Geometry/Dimension = "
                          "3') the file is meshed in 3D, hexahedra only; its "
                          "physical surfaces name the boundaries and its "
                          "physical volumes the regions, and the skin "
                          "surface is z = 0. A relative path refers to the "
                          "folder of the parameter file that sets it.");
        prm.declare_entry("Gmsh size at wound",
                          "0.0015",
                          Patterns::Double(0.0, 10.0),
                          "Target element size at the flanks (gmsh). "
                          "Units: m.");
        prm.declare_entry("Gmsh size far",
                          "0.005",
                          Patterns::Double(0.0, 10.0),
                          "Target element size at the side boundaries (gmsh). "
                          "Units: m.");
        prm.declare_entry("Graded size at flank",
                          "0.001",
                          Patterns::Double(1e-7, 10.0),
                          "Element edge length along both flanks (Generator "
                          "= graded). Units: m.");
        prm.declare_entry("Graded size at bite ends",
                          "0.00025",
                          Patterns::Double(1e-7, 10.0),
                          "Element edge length at both ends of every bite "
                          "(at the stitch sites for node-pair ties), where "
                          "the stress under a tie is singular and the "
                          "stitch forces are decided (Generator = graded). "
                          "Units: m.");
        prm.declare_entry("Graded size at apex",
                          "0.001",
                          Patterns::Double(1e-7, 10.0),
                          "Element edge length at the apex of the V "
                          "(Generator = graded). The default is the flank's: "
                          "the stitch forces do not need the apex refined, "
                          "and without contact a fully closed V creases "
                          "there once the mesh resolves it (the tangent "
                          "loses positive definiteness near the apex and "
                          "Newton stagnates). Units: m.");
        prm.declare_entry("Graded size far",
                          "0.005",
                          Patterns::Double(1e-7, 10.0),
                          "The largest element edge length, away from the "
                          "wound (Generator = graded). Units: m.");
        prm.declare_entry("Graded growth",
                          "0.3",
                          Patterns::Double(0.05, 2.0),
                          "Growth of the edge length with the distance r "
                          "from the flank and from the singular points: h = "
                          "h_0 + growth r, so that the element layers around "
                          "a singular point grow geometrically, by about the "
                          "factor 1 + growth (Generator = graded).");
        prm.declare_entry("Elements along wound length",
                          "4",
                          Patterns::Integer(1),
                          "Element layers along z (Dimension = 3 only).");
        prm.declare_entry("Global refinements",
                          "0",
                          Patterns::Integer(0, 12),
                          "Uniform refinements of the coarse mesh; each "
                          "halves the element size and keeps the stitch "
                          "sites vertices.");
        prm.declare_entry("Max DoFs",
                          "2e7",
                          Patterns::Double(1),
                          "The largest number of degrees of freedom a run "
                          "may set up. The program estimates cells, DoFs "
                          "and memory from the parameters before it builds "
                          "anything (suture --check prints it) and refuses "
                          "a run beyond this, or beyond the memory the "
                          "machine has available.");
      }
      prm.leave_subsection();
    }

    void
    Mesh::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Mesh");
      {
        const std::string g  = prm.get("Generator");
        generator            = g == "builtin" ? MeshGenerator::builtin :
                               g == "graded"  ? MeshGenerator::graded :
                               g == "gmsh"    ? MeshGenerator::gmsh :
                                                MeshGenerator::file;
        mesh_file            = prm.get("Mesh file");
        elements_along_flank = prm.get_integer("Elements along flank");
        elements_below_apex  = prm.get_integer("Elements below apex");
        elements_along_half_length =
          prm.get_integer("Elements along half-length");
        grading                  = prm.get_double("Grading toward wound");
        gmsh_file                = prm.get("Gmsh geometry file");
        gmsh_size_at_wound       = prm.get_double("Gmsh size at wound");
        gmsh_size_far            = prm.get_double("Gmsh size far");
        graded_size_at_flank     = prm.get_double("Graded size at flank");
        graded_size_at_bite_ends = prm.get_double("Graded size at bite ends");
        graded_size_at_apex      = prm.get_double("Graded size at apex");
        graded_size_far          = prm.get_double("Graded size far");
        graded_growth            = prm.get_double("Graded growth");
        elements_along_wound_length =
          prm.get_integer("Elements along wound length");
        global_refinements = prm.get_integer("Global refinements");
        max_dofs           = prm.get_double("Max DoFs");
      }
      prm.leave_subsection();
    }

    void
    Mesh::validate(const Geometry    &geometry,
                   const unsigned int n_sites,
                   const std::string &input_directory) const
    {
      if (generator == MeshGenerator::builtin &&
          elements_along_flank % n_sites != 0)
        reject("Mesh",
               "Elements along flank",
               to_string(elements_along_flank),
               "must be a multiple of 'Stitches/Number of sites' = " +
                 to_string(n_sites) + " so that every stitch site is a vertex");
      if (generator == MeshGenerator::graded)
        {
          // gmsh's geometric tolerance is 1e-8 m: cells much below a
          // micrometre come out degenerate
          for (const auto &[entry, value] :
               {std::pair<std::string, double>{"Graded size at flank",
                                               graded_size_at_flank},
                {"Graded size at bite ends", graded_size_at_bite_ends},
                {"Graded size at apex", graded_size_at_apex},
                {"Graded size far", graded_size_far}})
            if (!(value >= 1e-5 * geometry.length))
              reject("Mesh",
                     entry,
                     to_string(value),
                     "must be >= 1e-5 x 'Geometry/Length' = " +
                       to_string(1e-5 * geometry.length) +
                       " m (the graded mesh resolves the bite ends "
                       "geometrically; finer cells than that are "
                       "degenerate in gmsh)");
          if (!(graded_size_at_flank <= graded_size_far))
            reject("Mesh",
                   "Graded size at flank",
                   to_string(graded_size_at_flank),
                   "must be <= 'Graded size far' = " +
                     to_string(graded_size_far));
          for (const auto &[entry, value] :
               {std::pair<std::string, double>{"Graded size at bite ends",
                                               graded_size_at_bite_ends},
                {"Graded size at apex", graded_size_at_apex}})
            if (!(value <= graded_size_at_flank))
              reject("Mesh",
                     entry,
                     to_string(value),
                     "must be <= 'Graded size at flank' = " +
                       to_string(graded_size_at_flank));
          if (!(graded_size_far <= geometry.height))
            reject("Mesh",
                   "Graded size far",
                   to_string(graded_size_far),
                   "must be <= 'Geometry/Height' = " +
                     to_string(geometry.height) +
                     " (an element may not be thicker than the section)");
        }
      if (generator == MeshGenerator::gmsh)
        {
          const std::string geo = resolve_path(input_directory, gmsh_file);
          if (!std::ifstream(geo))
            reject("Mesh",
                   "Gmsh geometry file",
                   gmsh_file,
                   "cannot read '" + geo +
                     "' (a relative path refers to "
                     "the folder of the parameter file that sets it)");
          if (!(gmsh_size_far >= gmsh_size_at_wound))
            reject("Mesh",
                   "Gmsh size far",
                   to_string(gmsh_size_far),
                   "must be >= 'Gmsh size at wound' = " +
                     to_string(gmsh_size_at_wound));
        }
      if (generator == MeshGenerator::file)
        {
          const std::string file = resolve_path(input_directory, mesh_file);
          const std::string ext  = std::filesystem::path(file).extension();
          if (mesh_file.empty())
            reject("Mesh",
                   "Mesh file",
                   "''",
                   "must name the scene's .msh or .geo file (Generator = "
                   "file)");
          if (ext != ".msh" && ext != ".geo")
            reject("Mesh",
                   "Mesh file",
                   mesh_file,
                   "must be a gmsh mesh (.msh) or script (.geo)");
          if (!std::filesystem::is_regular_file(file) || !std::ifstream(file))
            reject("Mesh",
                   "Mesh file",
                   mesh_file,
                   "cannot read '" + file +
                     "' (a relative path refers to "
                     "the folder of the parameter file that sets it)");
          if (geometry.domain == Domain::left_half)
            reject("Geometry",
                   "Domain",
                   "left_half",
                   "needs the built-in V-wound's mirror symmetry; a scene "
                   "read from 'Mesh/Mesh file' is modelled whole (Domain = "
                   "full)");
        }
    }
  } // namespace Parameters
} // namespace Suture
