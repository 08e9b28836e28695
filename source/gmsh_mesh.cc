// The gmsh route of the coarse mesh (make_gmsh_mesh).  A .geo file is a
// program: before gmsh runs it, the script (and every file it includes) is
// read and refused if it uses a command that reaches outside the mesh
// (a shell, a file written, renamed or deleted, the process ended); and the
// program's system() refuses every shell command, so that no path of
// gmsh's interpreter can start one.

#include <deal.II/grid/grid_in.h>

#include <suture/geometry.h>
#include <suture/gmsh_error.h>

#include <gmsh.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

/**
 * The C library's system(), replaced for the whole program (this library
 * precedes libc in the symbol lookup of every library, gmsh's included):
 * no shell is available.  gmsh's SystemCall asks system(nullptr) first and
 * gives up ("Could not find /bin/sh"); this program itself never starts a
 * shell.
 */
extern "C" int
system(const char *)
{
  return 0;
}

namespace Suture
{
  using namespace dealii;

  namespace
  {
    /** @p text without its // and C comments; string literals kept. */
    std::string
    without_comments(const std::string &text)
    {
      std::string out;
      for (std::size_t i = 0; i < text.size(); ++i)
        {
          if (text[i] == '"')
            {
              const std::size_t end = text.find('"', i + 1);
              const std::size_t stop =
                end == std::string::npos ? text.size() : end + 1;
              out += text.substr(i, stop - i);
              i = stop - 1;
            }
          else if (text.compare(i, 2, "//") == 0)
            i = std::min(text.find('\n', i), text.size()) - 1;
          else if (text.compare(i, 2, "/*") == 0)
            {
              const std::size_t end = text.find("*/", i + 2);
              i = end == std::string::npos ? text.size() : end + 1;
            }
          else
            out += text[i];
        }
      return out;
    }

    /**
     * Refuse (InputError) a gmsh script @p file that uses a command
     * reaching outside the mesh, or that includes a file other than by a
     * literal name; the included files are checked too.
     */
    void
    check_gmsh_script(const std::filesystem::path &file,
                      const std::string           &entry,
                      unsigned int                 depth = 0)
    {
      const auto refuse = [&](const std::string &why) {
        throw InputError("parameter '" + entry + "' = " + file.string() +
                         " is not allowed: " + why);
      };
      std::ifstream in(file);
      if (!in)
        refuse("the file cannot be read");
      std::ostringstream all;
      all << in.rdbuf();
      const std::string code = without_comments(all.str());
      // outside string literals
      std::string bare;
      bool        quoted = false;
      for (const char c : code)
        {
          if (c == '"')
            quoted = !quoted;
          bare += quoted || c == '"' ? ' ' : c;
        }
      static const std::regex forbidden(
        "\\b(SystemCall|NonBlockingSystemCall|OnelabRun|Exit|Abort|Save|"
        "Print|CreateDir|DeleteFile|RenameFile|Plugin|Solver\\.[A-Za-z0-9]+)\\b");
      std::smatch m;
      if (std::regex_search(bare, m, forbidden))
        refuse("it uses '" + m[1].str() +
               "', which reaches outside the mesh (a shell, a file written or "
               "removed, another solver, the process ended); a geometry file "
               "for this program may only describe geometry and mesh");
      if (std::regex_search(bare, std::regex("Printf[^;]*>")))
        refuse("a Printf into a file writes "
               "outside the mesh");
      // includes and merged files (a CAD file, another script): by a
      // literal name only; the scripts among them checked in turn
      static const std::regex include(
        "\\b(?:Include|Merge|MergeWithBoundingBox)\\s*(\"([^\"]*)\")?");
      for (std::sregex_iterator i(code.begin(), code.end(), include), end;
           i != end;
           ++i)
        {
          if (!(*i)[1].matched)
            refuse("an Include or Merge must name "
                   "its file literally (Include \"part.geo\")");
          if (depth >= 16)
            refuse("its Includes nest deeper than "
                   "16 files");
          std::filesystem::path part((*i)[2].str());
          if (part.is_relative())
            part = file.parent_path() / part;
          const std::string ext = part.extension().string();
          if (ext == ".geo" || ext.empty())
            check_gmsh_script(part, entry, depth + 1);
          else if (!std::regex_match(ext,
                                     std::regex("\\.(msh|step|stp|iges|igs|"
                                                "brep|stl|pos)")))
            refuse("it reads '" + (*i)[2].str() +
                   "', which is neither a .geo script nor a mesh "
                   "or CAD file (.msh, .step, .iges, .brep, .stl)");
        }
    }
  } // namespace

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
    return why;
  }

  // ------------------------------------------------------------ gmsh mesh
  void
  make_gmsh_mesh(const VWound           &g,
                 const Parameters::Mesh &mesh,
                 const std::string      &geo_file,
                 Triangulation<2>       &tria)
  {
    const std::string entry = "Mesh/Gmsh geometry file";
    check_gmsh_script(geo_file, entry);
    const std::filesystem::path msh =
      std::filesystem::temp_directory_path() /
      ("suture-" + std::to_string(::getpid()) + ".msh");

    std::string shape;
    gmsh::initialize();
    try
      {
        gmsh::option::setNumber("General.Terminal", 0);
        gmsh::option::setNumber("General.Verbosity", 1);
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
        gmsh::open(geo_file);
        gmsh::model::mesh::generate(2);
        // quadrilaterals only (gmsh element type 3)
        std::vector<int> types;
        gmsh::model::mesh::getElementTypes(types, 2);
        if (types.empty())
          shape = "it defines no surface to mesh";
        for (const int type : types)
          if (type != 3)
            shape = "gmsh meshes it with " +
                    std::string(type == 2 ? "triangles" : "other elements") +
                    ", and this program needs quadrilaterals: recombine "
                    "them ('Recombine Surface{...};' or "
                    "'Mesh.RecombineAll = 1;' in the file)";
        gmsh::option::setNumber("Mesh.MshFileVersion", 2.2);
        gmsh::option::setNumber("Mesh.SaveAll", 0);
        gmsh::write(msh.string());
      }
    catch (...)
      {
        const std::string why = finalize_gmsh_after_error();
        std::filesystem::remove(msh);
        throw InputError("parameter 'Mesh/Gmsh geometry file' = " + geo_file +
                         " is not allowed: gmsh cannot mesh it" +
                         (why.empty() ? std::string() : " (" + why + ")") +
                         "; it must be a gmsh .geo script with the physical "
                         "curves of parameters/v_wound.geo");
      }
    gmsh::finalize();
    if (!shape.empty())
      {
        std::filesystem::remove(msh);
        throw InputError("parameter '" + entry + "' = " + geo_file +
                         " is not allowed: " + shape);
      }

    tria.clear();
    GridIn<2> grid_in;
    grid_in.attach_triangulation(tria);
    {
      std::ifstream in(msh);
      grid_in.read_msh(in);
    }
    std::filesystem::remove(msh);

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
  }
} // namespace Suture
