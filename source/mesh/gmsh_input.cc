// What gmsh may read.  A .geo file is a program, and so is every file
// gmsh parses as one, whatever its name: a file it includes, and a
// merged or opened file that is not a mesh or CAD file by its contents
// (gmsh reads a ".msh" that does not begin with $MeshFormat as a
// script).  Before gmsh sees any of them, each is read and refused if it
// uses a command that reaches outside the mesh (a shell, a file written,
// renamed or deleted, the process ended); a .msh is opened only when it
// begins as a mesh file does; and the program's system() refuses every
// shell command, so that no path of gmsh's interpreter can start one.

#include <suture/input/input_error.h>
#include <suture/mesh/gmsh_input.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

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

    /** Whether @p file begins as a gmsh mesh file does ($MeshFormat, as
     * gmsh checks before it reads a file as a mesh and not as a script). */
    bool
    is_gmsh_mesh_file(const std::filesystem::path &file)
    {
      std::ifstream in(file, std::ios::binary);
      std::string   head(11, '\0');
      in.read(head.data(), head.size());
      return in && head == "$MeshFormat";
    }

    /** Whether @p ext names a CAD file, which gmsh reads by its extension
     * with OpenCASCADE (never as a script). */
    bool
    is_cad_extension(const std::string &ext)
    {
      for (const char *cad :
           {".step", ".stp", ".iges", ".igs", ".brep", ".stl"})
        if (ext == cad)
          return true;
      return false;
    }
  } // namespace

  /**
   * Refuse (InputError) a file that gmsh opens or merges, @p file: a
   * .msh must be a mesh file by its contents; a CAD file is read as CAD;
   * every other file is a script and checked as one.  @p who begins the
   * message ("parameter 'entry' = value").
   */
  void
  check_gmsh_input(const std::filesystem::path &file,
                   const std::string           &who,
                   unsigned int                 depth)
  {
    const std::string ext = file.extension().string();
    if (ext == ".msh")
      {
        if (!std::ifstream(file))
          throw InputError(who + " is not allowed: '" + file.string() +
                           "' cannot be read");
        if (!is_gmsh_mesh_file(file))
          throw InputError(
            who + " is not allowed: '" + file.string() +
            "' is named .msh but is not a gmsh mesh file (it does not "
            "begin with $MeshFormat), and gmsh would run it as a script");
      }
    else if (!is_cad_extension(ext))
      check_gmsh_script(file, who, depth);
  }

  /**
   * Refuse (InputError) a gmsh script @p file that uses a command
   * reaching outside the mesh, or that includes a file other than by a
   * literal name; the files it includes (scripts, whatever their names)
   * and merges are checked too.
   */
  void
  check_gmsh_script(const std::filesystem::path &file,
                    const std::string           &who,
                    unsigned int                 depth)
  {
    const auto refuse = [&](const std::string &why) {
      throw InputError(who + " is not allowed: " +
                       (depth > 0 ?
                          "'" + file.string() + "', which it reads: " :
                          std::string()) +
                       why);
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
    // a Printf with a '>' before its statement ends (a plain scan: a
    // file of any size)
    for (std::size_t at = bare.find("Printf"); at != std::string::npos;)
      {
        if (bare.find('>', at) < bare.find(';', at))
          refuse("a Printf into a file writes outside the mesh");
        at = bare.find("Printf", at + 6);
      }
    // includes and merged files (a CAD file, another script): by a
    // literal name only; the scripts among them checked in turn
    static const std::regex include(
      "\\b(Include|Merge|MergeWithBoundingBox)\\s*(\"([^\"]*)\")?");
    for (std::sregex_iterator i(code.begin(), code.end(), include), end;
         i != end;
         ++i)
      {
        if (!(*i)[2].matched)
          refuse("an Include or Merge must name "
                 "its file literally (Include \"part.geo\")");
        if (depth >= 16)
          refuse("its Includes nest deeper than "
                 "16 files");
        std::filesystem::path part((*i)[3].str());
        if (part.is_relative())
          part = file.parent_path() / part;
        const std::string ext = part.extension().string();
        // an included file is parsed as a script whatever its name
        if ((*i)[1].str() == "Include")
          check_gmsh_script(part, who, depth + 1);
        else if (ext == ".geo" || ext.empty() || ext == ".msh" ||
                 is_cad_extension(ext))
          check_gmsh_input(part, who, depth + 1);
        else
          refuse("it merges '" + (*i)[3].str() +
                 "', which is neither a .geo script nor a mesh "
                 "or CAD file (.msh, .step, .iges, .brep, .stl)");
      }
  }
} // namespace Suture
