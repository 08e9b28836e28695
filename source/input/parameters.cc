#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <suture/input/parameter_checks.h>
#include <suture/input/parameters.h>
#include <suture/mesh/boundary_ids.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>

namespace Suture
{
  using namespace dealii;

  InputError::InputError(const std::string &message)
    : std::runtime_error(message)
  {}

  namespace
  {
    /** deal.II's multi-line exception text on one line. */
    std::string
    one_line(const std::string &text)
    {
      return Utilities::trim(Parameters::squeeze(text));
    }

    /** The longest line a parameter file may hold. */
    constexpr std::size_t max_line_length = 100000;

    /**
     * The first character of @p line (outside its comment) that shows as
     * nothing or as a space but is neither (a UTF-8 byte-order mark, a
     * no-break or zero-width space), named with its column, or empty.
     */
    std::string
    invisible_character(const std::string &line)
    {
      static const std::vector<std::pair<std::string, std::string>> invisible =
        {{"\xEF\xBB\xBF", "a UTF-8 byte-order mark (U+FEFF)"},
         {"\xC2\xA0", "a no-break space (U+00A0)"},
         {"\xE2\x80\xAF", "a narrow no-break space (U+202F)"},
         {"\xE2\x80\x8B", "a zero-width space (U+200B)"},
         {"\xE2\x80\x8C", "a zero-width non-joiner (U+200C)"},
         {"\xE2\x80\x8D", "a zero-width joiner (U+200D)"},
         {"\xE2\x81\xA0", "a word joiner (U+2060)"}};
      const std::size_t end = line.find('#');
      for (std::size_t i = 0, column = 1; i < line.size() && i < end; ++i)
        {
          for (const auto &[bytes, name] : invisible)
            if (line.compare(i, bytes.size(), bytes) == 0)
              return "column " + std::to_string(column) + ": " + name;
          // a column per character: UTF-8 continuation bytes add none
          if ((static_cast<unsigned char>(line[i]) & 0xC0) != 0x80)
            ++column;
        }
      return "";
    }

    /**
     * If the code of a line (@p code, without its comment) is the keyword
     * @p word followed by white space and more, that rest (trimmed) in
     * @p rest.  A plain scan, not a regular expression: a line of any
     * length.
     */
    bool
    keyword_line(const std::string &code,
                 const std::string &word,
                 std::string       &rest)
    {
      const std::string line = Utilities::trim(code);
      if (line.size() <= word.size() ||
          line.compare(0, word.size(), word) != 0 ||
          !std::isspace(static_cast<unsigned char>(line[word.size()])))
        return false;
      rest = Utilities::trim(line.substr(word.size()));
      return !rest.empty();
    }

    /**
     * A parameter file with its `include <file>` lines replaced by the
     * included files (recursively), each relative path resolved against the
     * folder of the file that names it; @p origin gives every line's file
     * and line number, for the messages.  An unreadable, self-including or
     * too deeply nested include is an InputError naming the line.
     */
    void
    expand_includes(const std::filesystem::path                       &file,
                    std::string                                       &text,
                    std::vector<std::pair<std::string, unsigned int>> &origin,
                    std::vector<std::filesystem::path>                &stack)
    {
      std::ifstream in(file);
      std::string   line;
      for (unsigned int n = 1; std::getline(in, line); ++n)
        {
          if (line.size() > max_line_length)
            throw InputError(
              "in parameter file '" + file.string() + "', line " +
              std::to_string(n) + " holds " + std::to_string(line.size()) +
              " characters, and a line may hold at most " +
              std::to_string(max_line_length) + " (about 5,000 numbers)");
          if (const std::string why = invisible_character(line); !why.empty())
            throw InputError("in parameter file '" + file.string() +
                             "', line " + std::to_string(n) + ", " + why +
                             ", which looks like a space or like nothing but "
                             "is not one to the parser: retype the line "
                             "without it");
          std::string       included;
          const std::string code = line.substr(0, line.find('#'));
          if (!keyword_line(code, "include", included) &&
              !keyword_line(code, "INCLUDE", included))
            {
              text += line + "\n";
              origin.emplace_back(file.string(), n);
              continue;
            }
          const std::string where = "in parameter file '" + file.string() +
                                    "', line " + std::to_string(n) +
                                    ": include '" + included + "': ";
          std::filesystem::path target(included);
          if (target.is_relative())
            target = file.parent_path() / target;
          if (!std::filesystem::is_regular_file(target) ||
              !std::ifstream(target))
            throw InputError(where + "cannot read '" + target.string() +
                             "' (a relative path refers to the folder of "
                             "the file that includes it)");
          target = std::filesystem::canonical(target);
          if (std::find(stack.begin(), stack.end(), target) != stack.end())
            throw InputError(where + "'" + target.string() +
                             "' includes itself (directly or through other "
                             "files)");
          if (stack.size() >= 16)
            throw InputError(where + "includes nest deeper than 16 files");
          stack.push_back(target);
          expand_includes(target, text, origin, stack);
          stack.pop_back();
        }
    }

    /**
     * Refuse an entry set twice in one file of the expanded parameter text
     * (naming both lines; a file may override an entry of a file it
     * includes); returns every entry set with the line (of @p text) that
     * sets the value it takes.
     */
    std::map<std::string, unsigned int>
    check_entries(
      const std::string                                       &file,
      const std::string                                       &text,
      const std::vector<std::pair<std::string, unsigned int>> &origin)
    {
      std::istringstream                  in(text);
      std::string                         line;
      std::vector<std::string>            sections;
      std::map<std::string, unsigned int> first;
      const auto                          at = [&](const unsigned int k) {
        return "line " + std::to_string(origin[k].second) + " of '" +
               origin[k].first + "'";
      };
      for (unsigned int k = 0; std::getline(in, line); ++k)
        {
          const std::string code = line.substr(0, line.find('#'));
          std::string       rest;
          if (keyword_line(code, "subsection", rest))
            sections.push_back(rest);
          else if (Utilities::trim(code) == "end" && !sections.empty())
            sections.pop_back();
          else if (keyword_line(code, "set", rest) &&
                   rest.find('=') != std::string::npos)
            {
              const std::string name =
                Utilities::trim(rest.substr(0, rest.find('=')));
              if (name.empty())
                continue;
              std::string entry;
              for (const std::string &section : sections)
                entry += section + "/";
              entry += Parameters::squeeze(name);
              // a file may override what it includes, not itself
              const auto [where, fresh] = first.emplace(entry, k);
              if (!fresh && origin[where->second].first != origin[k].first)
                where->second = k;
              else if (!fresh)
                throw InputError("in parameter file '" + file +
                                 "': the entry '" + entry + "' is set twice, " +
                                 at(where->second) + " and " + at(k) +
                                 "; set it once");
            }
        }
      return first;
    }

    /**
     * @p message of deal.II's parser, which names the lines of the expanded
     * text as "Line <k> of file <@p file>" (with or without the closing
     * '>'), with each such line replaced by the file and line it came from
     * (@p origin).  A plain scan: a message of any length.
     */
    std::string
    with_file_lines(
      const std::string                                       &message,
      const std::string                                       &file,
      const std::vector<std::pair<std::string, unsigned int>> &origin)
    {
      std::string       out;
      std::size_t       from    = 0;
      const std::string of_file = "> of file <" + file;
      for (std::size_t at;
           (at = message.find("Line <", from)) != std::string::npos;)
        {
          const std::size_t digits = at + 6;
          const std::size_t close  = message.find('>', digits);
          const std::string number = close == std::string::npos ?
                                       "" :
                                       message.substr(digits, close - digits);
          if (number.empty() || number.size() > 9 ||
              number.find_first_not_of("0123456789") != std::string::npos ||
              message.compare(close, of_file.size(), of_file) != 0)
            {
              out += message.substr(from, digits - from);
              from = digits;
              continue;
            }
          std::size_t end = close + of_file.size();
          if (end < message.size() && message[end] == '>')
            ++end;
          const unsigned long k = std::stoul(number);
          out += message.substr(from, at - from);
          out += k >= 1 && k <= origin.size() ?
                   "line " + std::to_string(origin[k - 1].second) + " of '" +
                     origin[k - 1].first + "'" :
                   message.substr(at, end - at);
          from = end;
        }
      return out + message.substr(from);
    }
  } // namespace

  namespace Parameters
  {
    // ------------------------------------------------------------ Geometry
    void
    Geometry::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Geometry");
      {
        prm.declare_entry("Dimension",
                          "2",
                          Patterns::Integer(2, 3),
                          "Space dimension: 2 (plane section) or 3 (section "
                          "extruded along z by the wound length).");
        prm.declare_entry("Length",
                          "0.10",
                          Patterns::Double(0.0, 10.0),
                          "L: length of the tissue section along x. Units: m.");
        prm.declare_entry("Height",
                          "0.02",
                          Patterns::Double(0.0, 10.0),
                          "H: thickness of the tissue section along y; the "
                          "bottom is y = 0, the skin surface y = H. Units: m.");
        prm.declare_entry("Notch depth",
                          "0.015",
                          Patterns::Double(0.0, 10.0),
                          "d: depth of the V-shaped wound; the apex is at "
                          "(x_c, H - d). Must be < H. Units: m.");
        prm.declare_entry("Wound centre",
                          "0.05",
                          Patterns::Double(0.0, 10.0),
                          "x_c: x coordinate of the apex of the V. Units: m.");
        prm.declare_entry("Flank definition",
                          "width",
                          Patterns::Selection("width|angles"),
                          "How the flanks are given: 'width' uses Opening "
                          "width and Left share of opening; 'angles' uses the "
                          "two flank angles.");
        prm.declare_entry("Opening width",
                          "0.01",
                          Patterns::Double(0.0, 10.0),
                          "w: width of the wound at the top surface y = H "
                          "(Flank definition = width). Units: m.");
        prm.declare_entry("Left share of opening",
                          "0.5",
                          Patterns::Double(0.0, 1.0),
                          "Fraction of w left of x_c: the left flank ends at "
                          "x_c - share w, the right at x_c + (1 - share) w. "
                          "0.5 is a symmetric V. Must be in (0, 1).");
        prm.declare_entry("Left flank angle",
                          "18.434948822922",
                          Patterns::Double(0.0, 90.0),
                          "Angle of the left flank from the vertical "
                          "(Flank definition = angles), in (0, 90). Units: "
                          "degrees.");
        prm.declare_entry("Right flank angle",
                          "18.434948822922",
                          Patterns::Double(0.0, 90.0),
                          "Angle of the right flank from the vertical "
                          "(Flank definition = angles), in (0, 90). Units: "
                          "degrees.");
        prm.declare_entry("Wound length",
                          "0.03",
                          Patterns::Double(0.0, 10.0),
                          "Extent of the wound along z (Dimension = 3 only). "
                          "Units: m.");
        prm.declare_entry(
          "Domain",
          "full",
          Patterns::Selection("full|left_half"),
          "'full': the whole section. 'left_half': only x <= x_c of a "
          "mirror-symmetric scene, with u_x = 0 on the centre line below "
          "the apex and every tied left-flank node pulled onto the centre "
          "line, where its mirror image meets it (u_y stays free: by "
          "symmetry the tie carries no force along y). The program checks "
          "that the geometry, the mesh and the stitches are mirror-"
          "symmetric and refuses otherwise. The energy and the surface "
          "displacements it reports are those of the whole section; the "
          "VTU files show the half.");
      }
      prm.leave_subsection();
    }

    void
    Geometry::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Geometry");
      {
        dimension         = prm.get_integer("Dimension");
        length            = prm.get_double("Length");
        height            = prm.get_double("Height");
        notch_depth       = prm.get_double("Notch depth");
        wound_centre      = prm.get_double("Wound centre");
        flank_definition  = prm.get("Flank definition") == "width" ?
                              FlankDefinition::width :
                              FlankDefinition::angles;
        opening_width     = prm.get_double("Opening width");
        left_share        = prm.get_double("Left share of opening");
        left_flank_angle  = prm.get_double("Left flank angle");
        right_flank_angle = prm.get_double("Right flank angle");
        wound_length      = prm.get_double("Wound length");
        domain = prm.get("Domain") == "full" ? Domain::full : Domain::left_half;
      }
      prm.leave_subsection();
    }

    double
    Geometry::left_half_width() const
    {
      return flank_definition == FlankDefinition::width ?
               left_share * opening_width :
               notch_depth * std::tan(left_flank_angle * M_PI / 180);
    }

    double
    Geometry::right_half_width() const
    {
      return flank_definition == FlankDefinition::width ?
               (1 - left_share) * opening_width :
               notch_depth * std::tan(right_flank_angle * M_PI / 180);
    }

    void
    Geometry::validate(const AllParameters &all) const
    {
      const Geometry &g = *this;
      // a mesh file is its own geometry (in 3D its hexahedra): the V's
      // entries do not apply
      if (all.mesh.generator == MeshGenerator::file)
        return;
      if (g.dimension == 3 && !(g.wound_length > 0))
        reject("Geometry",
               "Wound length",
               to_string(g.wound_length),
               "must be > 0 in 3D");
      if (!(g.length > 0))
        reject("Geometry", "Length", to_string(g.length), "must be > 0");
      if (!(g.height > 0))
        reject("Geometry", "Height", to_string(g.height), "must be > 0");
      if (!(g.notch_depth > 0 && g.notch_depth < g.height))
        reject("Geometry",
               "Notch depth",
               to_string(g.notch_depth),
               "must lie in (0, Height = " + to_string(g.height) + ")");

      if (g.flank_definition == FlankDefinition::width)
        {
          if (!(g.opening_width > 0))
            reject("Geometry",
                   "Opening width",
                   to_string(g.opening_width),
                   "must be > 0");
          if (!(g.left_share > 0 && g.left_share < 1))
            reject("Geometry",
                   "Left share of opening",
                   to_string(g.left_share),
                   "must lie in (0, 1)");
        }
      else
        {
          for (const auto &[name, a] :
               {std::make_pair("Left flank angle", g.left_flank_angle),
                std::make_pair("Right flank angle", g.right_flank_angle)})
            if (!(a > 0 && a < 90))
              reject("Geometry", name, to_string(a), "must lie in (0, 90)");
        }
      const double wl = left_half_width(), wr = right_half_width();
      if (!(g.wound_centre - wl > 0 && g.wound_centre + wr < g.length))
        reject("Geometry",
               "Wound centre",
               to_string(g.wound_centre),
               "the opening [" + to_string(g.wound_centre - wl) + ", " +
                 to_string(g.wound_centre + wr) +
                 "] must lie inside (0, Length = " + to_string(g.length) + ")");
    }

    // ---------------------------------------------------------------- Mesh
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

    Mesh::SizeEstimate
    Mesh::estimate_size(const AllParameters &all,
                        const double         coarse_cells) const
    {
      const unsigned int dim = all.geometry.dimension;
      const double       p   = all.finite_element.polynomial_degree;
      double             cells;
      if (generator == MeshGenerator::builtin)
        {
          // the builtin blocks: 2 nx columns by (below apex + flank rows),
          // the flank rows with up to two more per bite
          const double rows =
            elements_along_flank +
            (all.stitches.bite_width > 0 ? 2.0 * all.stitches.n_sites : 0.0);
          cells =
            2.0 * elements_along_half_length * (elements_below_apex + rows);
        }
      else if (generator == MeshGenerator::graded)
        {
          // Cells of edge h(r) = h_0 + growth r cover an area h^2 each:
          // the far field at h_far, a band along each flank out to where h
          // reaches h_far (int dr / h^2 per unit length), and a half disc
          // around each bite end and the apex out to where its size
          // reaches the flank's (int pi r dr / h^2).
          const Geometry &geo = all.geometry;
          const double    g   = graded_growth;
          const double    flank =
            std::hypot(geo.left_half_width(), geo.notch_depth) +
            std::hypot(geo.right_half_width(), geo.notch_depth);
          const double n_ends = 2.0 * all.stitches.n_sites *
                                (all.stitches.bite_width > 0 ? 2.0 : 1.0);
          const double hf = graded_size_far, hw = graded_size_at_flank;
          const auto   point_cells = [&](const double h0) {
            return M_PI / (g * g) * (std::log(hw / h0) + h0 / hw - 1.0);
          };
          cells = geo.length * geo.height / (hf * hf) +
                  flank / g * (1.0 / hw - 1.0 / hf) +
                  n_ends * point_cells(graded_size_at_bite_ends) +
                  point_cells(graded_size_at_apex);
        }
      else if (generator == MeshGenerator::file)
        // known once the file is read
        cells = coarse_cells;
      else
        {
          // gmsh: the section's area over the square of the size at the
          // wound (its quadrilaterals split triangles: about that many)
          const double size = gmsh_size_at_wound;
          cells =
            std::max(1.0,
                     all.geometry.length * all.geometry.height / (size * size));
        }
      if (dim == 3 && generator != MeshGenerator::file)
        cells *= elements_along_wound_length;
      if (all.geometry.domain == Domain::left_half)
        cells /= 2;
      cells *= std::pow(2.0, dim * global_refinements);
      SizeEstimate e;
      e.cells = cells;
      e.dofs  = dim * cells * std::pow(p, dim);
      // direct solvers' factors: ~8 kB per DoF in 2D, ~40 kB in 3D
      e.bytes     = e.dofs * (dim == 2 ? 8e3 : 4e4);
      e.available = 0;
      std::ifstream meminfo("/proc/meminfo");
      for (std::string line; std::getline(meminfo, line);)
        if (line.rfind("MemAvailable:", 0) == 0)
          e.available = 1024.0 * std::stod(line.substr(13));
      return e;
    }

    std::string
    Mesh::SizeEstimate::describe() const
    {
      std::ostringstream s;
      if (cells == 0)
        return "known once the mesh file is read";
      s << std::setprecision(3) << "about " << cells << " cells, " << dofs
        << " DoFs and " << bytes / 1e9 << " GB";
      if (available > 0)
        s << " (" << available / 1e9 << " GB available)";
      return s.str();
    }

    void
    Mesh::check_size(const AllParameters &all,
                     const double         coarse_cells,
                     const bool           estimated) const
    {
      const SizeEstimate size = estimate_size(all, coarse_cells);
      // the entries that set the size, with their values
      std::string entries =
        generator == MeshGenerator::builtin ?
          "'Mesh/Elements along flank' = " + to_string(elements_along_flank) +
            ", 'Elements below apex' = " + to_string(elements_below_apex) +
            ", 'Elements along half-length' = " +
            to_string(elements_along_half_length) :
        generator == MeshGenerator::graded ?
          "'Mesh/Graded size at flank' = " + to_string(graded_size_at_flank) +
            ", 'Graded size at bite ends' = " +
            to_string(graded_size_at_bite_ends) +
            ", 'Graded size at apex' = " + to_string(graded_size_at_apex) +
            ", 'Graded size far' = " + to_string(graded_size_far) +
            ", 'Graded growth' = " + to_string(graded_growth) :
        generator == MeshGenerator::gmsh ?
          "'Mesh/Gmsh size at wound' = " + to_string(gmsh_size_at_wound) +
            ", 'Gmsh size far' = " + to_string(gmsh_size_far) :
          "'Mesh/Mesh file' = " + mesh_file + " (" +
            (estimated ? "about " + to_string(std::round(coarse_cells)) +
                           " cells, estimated from its curves' mesh before "
                           "gmsh meshes it" :
                         to_string(coarse_cells) + " cells") +
            ")";
      entries += ", 'Global refinements' = " + to_string(global_refinements) +
                 ", 'Finite element/Polynomial degree' = " +
                 to_string(all.finite_element.polynomial_degree);
      if (size.dofs > max_dofs)
        throw InputError("the mesh of " + entries + " would have " +
                         size.describe() +
                         ", beyond 'Mesh/Max DoFs' = " + to_string(max_dofs) +
                         "; use fewer refinements or elements (or raise "
                         "'Max DoFs' on a machine that holds it)");
      if (size.available > 0 && size.bytes > size.available)
        throw InputError("the mesh of " + entries + " would have " +
                         size.describe() +
                         ": more memory than this machine has available; "
                         "use fewer refinements or elements");
    }

    void
    Mesh::validate(const AllParameters &all) const
    {
      if (generator != MeshGenerator::file)
        check_size(all, 0);
      if (generator == MeshGenerator::builtin &&
          elements_along_flank % all.stitches.n_sites != 0)
        reject("Mesh",
               "Elements along flank",
               to_string(elements_along_flank),
               "must be a multiple of 'Stitches/Number of sites' = " +
                 to_string(all.stitches.n_sites) +
                 " so that every stitch site is a vertex");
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
            if (!(value >= 1e-5 * all.geometry.length))
              reject("Mesh",
                     entry,
                     to_string(value),
                     "must be >= 1e-5 x 'Geometry/Length' = " +
                       to_string(1e-5 * all.geometry.length) +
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
          if (!(graded_size_far <= all.geometry.height))
            reject("Mesh",
                   "Graded size far",
                   to_string(graded_size_far),
                   "must be <= 'Geometry/Height' = " +
                     to_string(all.geometry.height) +
                     " (an element may not be thicker than the section)");
        }
      if (generator == MeshGenerator::gmsh)
        {
          const std::string geo = all.resolve_path(gmsh_file);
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
          const std::string file = all.resolve_path(mesh_file);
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
          if (all.geometry.domain == Domain::left_half)
            reject("Geometry",
                   "Domain",
                   "left_half",
                   "needs the built-in V-wound's mirror symmetry; a scene "
                   "read from 'Mesh/Mesh file' is modelled whole (Domain = "
                   "full)");
        }
    }

    // ------------------------------------------------------- FiniteElement
    unsigned int
    FiniteElement::n_quadrature_points_1d() const
    {
      return quadrature_order > 0 ? quadrature_order : polynomial_degree + 1;
    }

    void
    FiniteElement::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Finite element");
      {
        prm.declare_entry("Polynomial degree",
                          "1",
                          Patterns::Integer(1, 4),
                          "Degree p of the continuous Lagrange elements "
                          "(Q1, Q2, ...) for the displacement.");
        prm.declare_entry("Quadrature order",
                          "0",
                          Patterns::Integer(0, 8),
                          "Gauss points per direction; 0 chooses p + 1, "
                          "and fewer than p + 1 are refused (the stiffness "
                          "would be rank-deficient).");
      }
      prm.leave_subsection();
    }

    void
    FiniteElement::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Finite element");
      {
        polynomial_degree = prm.get_integer("Polynomial degree");
        quadrature_order  = prm.get_integer("Quadrature order");
        // Q_p's stiffness needs p + 1 Gauss points per direction: with
        // fewer, each cell has more DoFs than strains to tie them
        // (hourglass modes), the tangent is rank-deficient
        if (quadrature_order > 0 && quadrature_order <= polynomial_degree)
          reject("Finite element",
                 "Quadrature order",
                 to_string(quadrature_order),
                 "must be 0 (p + 1) or at least p + 1 = " +
                   to_string(polynomial_degree + 1) +
                   " for 'Polynomial degree' = " +
                   to_string(polynomial_degree) +
                   ": fewer Gauss points leave the element's stiffness "
                   "rank-deficient (zero-energy hourglass modes), which "
                   "spoils the result or makes the tangent singular");
      }
      prm.leave_subsection();
    }

    // ------------------------------------------------------------ Material
    double
    Material::lambda() const
    {
      return youngs_modulus * poissons_ratio /
             ((1.0 + poissons_ratio) * (1.0 - 2.0 * poissons_ratio));
    }

    double
    Material::mu() const
    {
      return youngs_modulus / (2.0 * (1.0 + poissons_ratio));
    }

    double
    Material::kappa() const
    {
      return youngs_modulus / (3.0 * (1.0 - 2.0 * poissons_ratio));
    }

    void
    Material::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Material");
      {
        prm.declare_entry("Constitutive law",
                          "neo_hookean",
                          Patterns::Selection(
                            "st_venant_kirchhoff|neo_hookean|demiray|"
                            "neo_hookean_decoupled|gasser_ogden_holzapfel"),
                          "'st_venant_kirchhoff': S = D E with constant "
                          "isotropic D, the seed paper's incremental Hooke "
                          "law (eq. 8). 'neo_hookean': W = mu/2 (I1 - 3 - "
                          "2 ln J) + lambda/2 (ln J)^2. 'demiray': the "
                          "exponentially stiffening form W = mu/(2 b) "
                          "[exp(b (I1 - 3 - 2 ln J)) - 1] + lambda/2 (ln J)^2 "
                          "(set 'Stiffening exponent' b). "
                          "'neo_hookean_decoupled': Simo and Miehe's W = "
                          "mu/2 (J^-2/3 I1 - 3) + kappa/4 (J^2 - 1 - 2 ln J), "
                          "kappa = E / (3 (1 - 2 nu)), in one field (the law "
                          "of the Cook membrane benchmark, "
                          "parameters/cook_membrane.prm). All use the Lame "
                          "constants of E and nu, so they agree for small "
                          "strains. 'gasser_ogden_holzapfel': skin's "
                          "fibre-reinforced law (Gasser, Ogden and Holzapfel "
                          "2006), W = mu/2 (I1b - 3) + k1/(2 k2) sum_i "
                          "[exp(k2 <E_i>^2) - 1] + kappa/4 (J^2 - 1 - 2 ln "
                          "J), E_i = kappa_f (I1b - 3) + (1 - 3 kappa_f) "
                          "(I4b_i - 1) with the isochoric invariants, a "
                          "family bearing load only while E_i > 0; E and nu "
                          "give the ground matrix's mu and the bulk modulus "
                          "kappa, the 'Fibre ...' entries the fibres.");
        prm.declare_entry("Stiffening exponent",
                          "0",
                          Patterns::Double(0.0, 100.0),
                          "b of 'Constitutive law = demiray' (dimensionless, "
                          "> 0): how fast the tissue stiffens under stretch; "
                          "the law is neo-Hookean as b -> 0. No default: a "
                          "calibration to the tensile means of human back "
                          "skin, not a published fit, is b = 5.81 with mu = "
                          "0.393 MPa (doc/skin_law.md).");
        prm.declare_entry("Fibre k1",
                          "243.6e6",
                          Patterns::Double(0.0, 1e10),
                          "k1 of 'Constitutive law = gasser_ogden_holzapfel': "
                          "the fibres' stiffness. Units: Pa (> 0). The "
                          "default is Ni Annaidh et al. 2012 (Ann. Biomed. "
                          "Eng. 40:1666-1678), human back skin, 243.6 read "
                          "in MPa (doc/skin_law.md decides the unit).");
        prm.declare_entry("Fibre k2",
                          "0.1327",
                          Patterns::Double(0.0, 1e3),
                          "k2 of 'Constitutive law = gasser_ogden_holzapfel': "
                          "the fibres' exponential stiffening, dimensionless "
                          "(> 0). The default is Ni Annaidh et al. 2012's.");
        prm.declare_entry("Fibre dispersion",
                          "0.1404",
                          Patterns::Double(0.0, 1.0 / 3.0),
                          "kappa_f of 'Constitutive law = "
                          "gasser_ogden_holzapfel', in [0, 1/3]: 0 aligned "
                          "fibres, 1/3 isotropically dispersed ones. The "
                          "default is Ni Annaidh et al. 2012's (0.1404 +- "
                          "0.0028). Their ground matrix, mu = 0.2014 MPa, is "
                          "'Young's modulus' = 2 mu (1 + nu), e.g. 584060 "
                          "at nu = 0.45.");
        prm.declare_entry("Fibre angles",
                          "31, -31",
                          Patterns::List(Patterns::Double(-360.0, 360.0), 1, 2),
                          "The fibre families of 'Constitutive law = "
                          "gasser_ogden_holzapfel' (one or two), each as its "
                          "angle in degrees in the fibre plane (2D: the x-y "
                          "plane, from x toward y), e.g. '30, -30' for two "
                          "families at +-30 degrees to x. A region takes its "
                          "own after nu ('Scene/Regions'). The default, two "
                          "families at +-31 degrees to the Langer line along "
                          "x, is a calibration and not a published value: "
                          "the strip meets the tensile means of human back "
                          "skin (Ni Annaidh et al. 2012, J. Mech. Behav. "
                          "Biomed. Mater. 5:139-148) with the pull at 59 "
                          "degrees to the families, placed across the stiffer "
                          "Langer line (doc/skin_law.md).");
        prm.declare_entry("Fibre plane normal",
                          "0, 0, 1",
                          Patterns::List(Patterns::Double(), 3, 3),
                          "The normal of the plane the 'Fibre angles' lie "
                          "in (the skin surface's normal); the angles are "
                          "measured from the x axis projected onto the plane "
                          "(the z axis if the normal is along x) toward n x "
                          "that axis. The default z gives (cos t, sin t, 0). "
                          "In 2D (plane strain) another normal turns the "
                          "fibres out of the section: '0, 1, 0' for a "
                          "cross-section whose y is the skin's depth puts "
                          "them in the skin surface x-z, (cos t, 0, -sin t); "
                          "plane strain holds the section's u_z = 0.");
        prm.declare_entry("Young's modulus",
                          "1e6",
                          Patterns::Double(1.0, 1e10),
                          "E, small-strain Young's modulus of the tissue. "
                          "Units: Pa, from 1 Pa to 1e10 Pa (skin: 1e4 .. "
                          "1e8 Pa).");
        prm.declare_entry("Poisson's ratio",
                          "0.4",
                          Patterns::Double(-1.0, 0.5),
                          "nu, small-strain Poisson's ratio, in (-1, 0.5).");
        prm.declare_entry("Plane model",
                          "plane_strain",
                          Patterns::Selection("plane_strain|plane_stress"),
                          "2D assumption: plane strain (E33 = 0) or plane "
                          "stress (S33 = 0).");
        prm.declare_entry(
          "Formulation",
          "displacement",
          Patterns::Selection("displacement|mixed"),
          "'displacement': the displacement field alone; plain Q1 locks "
          "(is far too stiff) as nu -> 0.5. 'mixed': Q_k displacement with "
          "a discontinuous P_(k-1) pressure, condensed on each cell (Q1-P0 "
          "mean dilatation, Q2-P1, as step-44's three-field element for "
          "this volumetric energy), with the decoupled neo-Hookean law "
          "W = mu/2 (J^-2/3 I1 - 3) + kappa/2 (J - 1)^2, kappa = E / (3 (1 - "
          "2 nu)); it does not lock. Needs 'Constitutive law = "
          "neo_hookean', finite strain and the Newton scheme.");
        prm.declare_entry("Kinematics",
                          "finite_strain",
                          Patterns::Selection("finite_strain|small_strain"),
                          "'finite_strain': the total-Lagrangian model "
                          "(Green-Lagrange strain, the law above). "
                          "'small_strain': a model reduction, linear "
                          "elasticity with the law's tangent at F = I "
                          "(sigma = C : sym grad u, no geometric stiffness); "
                          "valid only while strains and rotations stay "
                          "small, which the run's max_strain shows.");
      }
      prm.leave_subsection();
    }

    void
    Material::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Material");
      {
        const std::string l = prm.get("Constitutive law");
        law = l == "neo_hookean" ? ConstitutiveLaw::neo_hookean :
              l == "demiray"     ? ConstitutiveLaw::demiray :
              l == "neo_hookean_decoupled" ?
                               ConstitutiveLaw::neo_hookean_decoupled :
              l == "gasser_ogden_holzapfel" ?
                               ConstitutiveLaw::gasser_ogden_holzapfel :
                               ConstitutiveLaw::st_venant_kirchhoff;
        stiffening_exponent = prm.get_double("Stiffening exponent");
        fibre_k1            = prm.get_double("Fibre k1");
        fibre_k2            = prm.get_double("Fibre k2");
        fibre_dispersion    = prm.get_double("Fibre dispersion");
        fibre_angles.clear();
        for (const std::string &a :
             Utilities::split_string_list(prm.get("Fibre angles")))
          fibre_angles.push_back(Utilities::string_to_double(a));
        const std::vector<std::string> normal =
          Utilities::split_string_list(prm.get("Fibre plane normal"));
        for (unsigned int d = 0; d < 3; ++d)
          fibre_plane_normal[d] = Utilities::string_to_double(normal[d]);
        youngs_modulus = prm.get_double("Young's modulus");
        poissons_ratio = prm.get_double("Poisson's ratio");
        plane_model    = prm.get("Plane model") == "plane_strain" ?
                           PlaneModel::plane_strain :
                           PlaneModel::plane_stress;
        small_strain   = prm.get("Kinematics") == "small_strain";
        formulation    = prm.get("Formulation") == "mixed" ?
                           Formulation::mixed :
                           Formulation::displacement;
      }
      prm.leave_subsection();
    }

    void
    Material::validate(const AllParameters &all) const
    {
      const double nu = poissons_ratio;
      if (!(nu > -1.0 && nu < 0.5))
        reject("Material",
               "Poisson's ratio",
               to_string(nu),
               "must lie in (-1, 0.5); 0.5 (incompressible) needs a mixed "
               "formulation");
      if (plane_model == PlaneModel::plane_stress &&
          law != ConstitutiveLaw::st_venant_kirchhoff &&
          all.geometry.dimension == 2)
        reject("Material",
               "Plane model",
               "plane_stress",
               "is available with 'Constitutive law = st_venant_kirchhoff' "
               "only; use plane_strain");
      if (formulation == Formulation::mixed)
        {
          const auto needs = [&](const bool ok, const std::string &what) {
            if (!ok)
              reject("Material", "Formulation", "mixed", "needs " + what);
          };
          needs(law == ConstitutiveLaw::neo_hookean ||
                  law == ConstitutiveLaw::gasser_ogden_holzapfel,
                "'Material/Constitutive law = neo_hookean' or "
                "gasser_ogden_holzapfel (their volumetric part is what the "
                "pressure carries)");
          needs(!small_strain, "'Material/Kinematics = finite_strain'");
          needs(all.solver.mode == SolutionMode::newton,
                "'Solver/Solution mode = newton'");
          needs(all.model_reductions.reductions.empty() &&
                  all.verification.domain == ManufacturedDomain::none,
                "no model-reduction or manufactured-solution study (they "
                "use the displacement formulation)");
        }
      if (law == ConstitutiveLaw::demiray && !(stiffening_exponent > 0))
        reject("Material",
               "Stiffening exponent",
               to_string(stiffening_exponent),
               "must be > 0 with 'Constitutive law = demiray' (b -> 0 is "
               "neo_hookean)");
      if (law == ConstitutiveLaw::gasser_ogden_holzapfel)
        {
          if (!(fibre_k1 > 0))
            reject("Material",
                   "Fibre k1",
                   to_string(fibre_k1),
                   "must be > 0 with 'Constitutive law = "
                   "gasser_ogden_holzapfel' (units: Pa; k1 -> 0 is the "
                   "decoupled neo-Hookean ground matrix alone)");
          if (!(fibre_k2 > 0))
            reject("Material",
                   "Fibre k2",
                   to_string(fibre_k2),
                   "must be > 0 with 'Constitutive law = "
                   "gasser_ogden_holzapfel' (dimensionless)");
          if (!(fibre_plane_normal.norm() > 0))
            reject("Material",
                   "Fibre plane normal",
                   "0, 0, 0",
                   "must be a non-zero vector");
        }
      if (!(youngs_modulus >= 1.0))
        reject("Material",
               "Young's modulus",
               to_string(youngs_modulus),
               "must be > 0, from 1 Pa to 1e10 Pa (units: Pa)");
    }

    // ------------------------------------------------------------ Stitches
    std::vector<unsigned int>
    Stitches::sequence() const
    {
      std::vector<unsigned int> s;
      switch (order)
        {
          case InsertionOrder::bottom_up:
            for (unsigned int k = 1; k <= n_inserted; ++k)
              s.push_back(k);
            break;
          case InsertionOrder::top_down:
            for (unsigned int k = n_inserted; k >= 1; --k)
              s.push_back(k);
            break;
          case InsertionOrder::centre_out:
            {
              const int m = n_inserted, mid = (m + 1) / 2;
              for (int d = 0; int(s.size()) < m; ++d)
                {
                  if (d == 0)
                    s.push_back(mid);
                  else
                    {
                      if (mid + d <= m)
                        s.push_back(mid + d);
                      if (mid - d >= 1)
                        s.push_back(mid - d);
                    }
                }
              break;
            }
          case InsertionOrder::custom:
            s = custom_order;
            break;
        }
      return s;
    }

    std::vector<unsigned int>
    Stitches::sequence_of(const std::string &spec,
                          const std::string &entry) const
    {
      Stitches named = *this;
      if (spec == "bottom_up")
        named.order = InsertionOrder::bottom_up;
      else if (spec == "top_down")
        named.order = InsertionOrder::top_down;
      else if (spec == "centre_out")
        named.order = InsertionOrder::centre_out;
      else
        {
          named.order = InsertionOrder::custom;
          named.custom_order.clear();
          for (const auto &item : Utilities::split_string_list(spec, ','))
            {
              const bool digits =
                !item.empty() &&
                item.find_first_not_of("0123456789") == std::string::npos;
              const int k = digits ? Utilities::string_to_int(item) : 0;
              if (!digits || k < 1 || k > int(n_sites))
                throw InputError("parameter '" + entry + "' has the order '" +
                                 spec +
                                 "': use bottom_up, top_down, centre_out or a "
                                 "comma-separated list of sites in 1.." +
                                 std::to_string(n_sites));
              named.custom_order.push_back(k);
            }
        }
      return named.sequence();
    }

    // ----------------------------------------------------------- Adaptivity
    void
    Adaptivity::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Adaptivity");
      {
        prm.declare_entry("Refinement",
                          "none",
                          Patterns::Selection(
                            "none|between_increments|final_state"),
                          "'between_increments': refine after every "
                          "converged increment and re-equilibrate on the new "
                          "mesh before going on; 'final_state': refine the "
                          "last state 'Cycles' times, re-equilibrating after "
                          "each.");
        prm.declare_entry("Indicator",
                          "kelly",
                          Patterns::Selection(
                            "kelly|stitch_weighted|goal_oriented"),
                          "'kelly': the jump of the displacement gradient "
                          "across faces; 'stitch_weighted': Kelly times "
                          "1 + 9 exp(-(r / s)^2), r the distance to the "
                          "nearest tied site, s the site spacing along y; "
                          "'goal_oriented': the dual-weighted residual of "
                          "the stitch-force sum, localised to the vertices "
                          "by the Q1 partition of unity (Richter & Wick, J. "
                          "Comput. Appl. Math. 279, 2015): the cells that "
                          "matter to the stitch forces (the bite ends, the "
                          "apex), whatever their stress jumps. It has the "
                          "conditions of 'Error estimate/Stitch forces'.");
        prm.declare_entry("Goal",
                          "sum",
                          Patterns::Anything(),
                          "What 'Indicator = goal_oriented' refines for: "
                          "'sum', the stitch-force sum, or 'stitch k', the "
                          "tension of stitch k alone (one of the inserted "
                          "sites): the cells that decide that one force.");
        prm.declare_entry("Refine fraction",
                          "0.3",
                          Patterns::Double(0, 1),
                          "Share of the estimated error whose cells are "
                          "refined (fixed fraction).");
        prm.declare_entry("Coarsen fraction",
                          "0",
                          Patterns::Double(0, 1),
                          "Share of the estimated error whose cells are "
                          "coarsened (never below the initial mesh).");
        prm.declare_entry("Max level",
                          "3",
                          Patterns::Integer(0, 20),
                          "No cell is refined beyond this many levels above "
                          "the initial mesh.");
        prm.declare_entry("Max cells",
                          "200000",
                          Patterns::Integer(1),
                          "No refinement once the mesh has this many cells.");
        prm.declare_entry("Cycles",
                          "2",
                          Patterns::Integer(1, 100),
                          "Refinement cycles of 'final_state'.");
        prm.declare_entry("Compare with a fresh solve",
                          "false",
                          Patterns::Bool(),
                          "After an adaptive run, solve the whole stitch "
                          "sequence again from the undeformed state on the "
                          "final mesh and print how far the transferred, "
                          "re-equilibrated state lies from it (displacement, "
                          "stitch tensions, residual). For hyperelastic laws "
                          "with every stitch fully closed they must agree to "
                          "solver tolerance.");
      }
      prm.leave_subsection();
    }

    void
    Adaptivity::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Adaptivity");
      {
        const std::string m    = prm.get("Refinement");
        mode                   = m == "none" ? AdaptiveRefinement::none :
                                 m == "between_increments" ?
                                               AdaptiveRefinement::between_increments :
                                               AdaptiveRefinement::final_state;
        const std::string i    = prm.get("Indicator");
        indicator              = i == "kelly" ? RefinementIndicator::kelly :
                                 i == "stitch_weighted" ?
                                                RefinementIndicator::stitch_weighted :
                                                RefinementIndicator::goal_oriented;
        refine_fraction        = prm.get_double("Refine fraction");
        coarsen_fraction       = prm.get_double("Coarsen fraction");
        max_level              = prm.get_integer("Max level");
        max_cells              = prm.get_integer("Max cells");
        cycles                 = prm.get_integer("Cycles");
        compare_fresh_solve    = prm.get_bool("Compare with a fresh solve");
        const std::string goal = Utilities::trim(prm.get("Goal"));
        goal_stitch            = 0;
        if (goal != "sum")
          {
            std::istringstream in(goal);
            std::string        word, rest;
            int                k = 0;
            if (!(in >> word >> k) || word != "stitch" || k < 1 || in >> rest)
              reject("Adaptivity",
                     "Goal",
                     "'" + goal + "'",
                     "must be 'sum' or 'stitch k', k a stitch site (1 = the "
                     "lowest)");
            goal_stitch = k;
          }
      }
      prm.leave_subsection();
    }

    void
    Adaptivity::validate(const AllParameters &all) const
    {
      if (goal_stitch != 0)
        {
          const std::string value =
            "'stitch " + std::to_string(goal_stitch) + "'";
          // a refinement study sets the refinement of its adaptive
          // discretisations itself
          const auto &studied = all.refinement_study.discretisations;
          const bool  adaptive_study =
            std::any_of(studied.begin(),
                        studied.end(),
                        [](const Discretisation &d) {
                          return d.refinement == StudyRefinement::adaptive;
                        });
          if ((mode == AdaptiveRefinement::none && !adaptive_study) ||
              indicator != RefinementIndicator::goal_oriented)
            reject("Adaptivity",
                   "Goal",
                   value,
                   "is the goal of 'Indicator = goal_oriented' with a "
                   "'Refinement' (or an adaptive discretisation of a "
                   "'Refinement study'); set them, or leave 'Goal = sum'");
          std::vector<unsigned int> sites = all.stitches.sequence();
          std::sort(sites.begin(), sites.end());
          if (!std::binary_search(sites.begin(), sites.end(), goal_stitch))
            {
              std::ostringstream inserted;
              for (unsigned int k = 0; k < sites.size(); ++k)
                inserted << (k > 0 ? ", " : "") << sites[k];
              reject("Adaptivity",
                     "Goal",
                     value,
                     "names a stitch that is not inserted; the inserted "
                     "sites are " +
                       inserted.str());
            }
        }
      if (mode != AdaptiveRefinement::none &&
          all.solver.mode != SolutionMode::newton)
        reject("Adaptivity",
               "Refinement",
               mode == AdaptiveRefinement::final_state ? "final_state" :
                                                         "between_increments",
               "needs 'Solver/Solution mode = newton' (the state is "
               "re-equilibrated on the new mesh)");
    }

    // --------------------------------------------------------- Verification
    void
    Verification::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Verification");
      {
        prm.declare_entry(
          "Manufactured solution",
          "none",
          Patterns::Selection("none|square|v_wound"),
          "Instead of the suture scene, run a convergence study against the "
          "manufactured large deformation u = H ubar(X / H), ubar = (0.1 "
          "sin(pi y) + 0.05 x^2, 0.1 sin(pi x) + 0.05 x y), with its body "
          "force -Div P and u on the whole boundary: 'square' on [0, H]^2, "
          "'v_wound' on the section of the Geometry and Mesh sections (2D). "
          "Writes convergence.txt (L2 and H1 errors and rates).");
        prm.declare_entry("Refinement levels",
                          "4",
                          Patterns::Integer(2, 10),
                          "Uniform refinement levels of the study: the mesh "
                          "of the Mesh section (v_wound) or 4 x 4 cells "
                          "(square), refined 0 .. levels - 1 more times.");
        prm.declare_entry("Load steps",
                          "4",
                          Patterns::Integer(1, 1000),
                          "Newton load steps in which u and -Div P are "
                          "applied.");
      }
      prm.leave_subsection();
    }

    void
    Verification::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Verification");
      {
        const std::string d = prm.get("Manufactured solution");
        domain              = d == "none"   ? ManufacturedDomain::none :
                              d == "square" ? ManufacturedDomain::square :
                                              ManufacturedDomain::v_wound;
        levels              = prm.get_integer("Refinement levels");
        load_steps          = prm.get_integer("Load steps");
      }
      prm.leave_subsection();
    }

    void
    Verification::validate(const AllParameters &all) const
    {
      if (domain != ManufacturedDomain::none && all.geometry.dimension != 2)
        reject("Verification",
               "Manufactured solution",
               domain == ManufacturedDomain::square ? "square" : "v_wound",
               "is available in 2D only ('Geometry/Dimension = 2')");
      if (domain != ManufacturedDomain::none &&
          !all.sequence_study.orders.empty())
        reject("Sequence study",
               "Orders",
               "'" + all.sequence_study.orders[0] + "'",
               "cannot be combined with a manufactured-solution study; "
               "leave one of them empty / none");
    }

    // ------------------------------------------------------- SequenceStudy
    void
    SequenceStudy::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Sequence study");
      {
        prm.declare_entry("Orders",
                          "",
                          Patterns::Anything(),
                          "Insertion orders to compare, separated by ';': "
                          "bottom_up, top_down, centre_out (of the 'Stitches "
                          "inserted' lowest sites) or comma-separated site "
                          "lists, e.g. 'bottom_up; top_down; 4, 1, 7, 2, 6, "
                          "3, 5'. Every order must tie the same stitches. "
                          "Empty: a single run. Each order runs into "
                          "<Directory>/<Run name>/<order>/, and "
                          "<Directory>/<Run name>/sequence_study.txt "
                          "compares the stitch forces.");
      }
      prm.leave_subsection();
    }

    void
    SequenceStudy::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Sequence study");
      {
        orders = Utilities::split_string_list(prm.get("Orders"), ';');
        orders.erase(std::remove(orders.begin(), orders.end(), ""),
                     orders.end());
      }
      prm.leave_subsection();
    }

    void
    SequenceStudy::validate(const AllParameters &all) const
    {
      std::vector<unsigned int> study_set;
      for (const std::string &o : orders)
        {
          auto seq = all.stitches.sequence_of(o, "Sequence study/Orders");
          std::sort(seq.begin(), seq.end());
          if (std::adjacent_find(seq.begin(), seq.end()) != seq.end())
            reject("Sequence study",
                   "Orders",
                   "'" + o + "'",
                   "ties a site twice; each site may be tied once only");
          if (study_set.empty())
            study_set = seq;
          else if (seq != study_set)
            reject("Sequence study",
                   "Orders",
                   "'" + o + "'",
                   "ties other stitches than '" + orders[0] +
                     "'; every order must tie the same stitches");
        }
    }

    // ---------------------------------------------------- OrientationStudy
    void
    OrientationStudy::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Orientation study");
      {
        prm.declare_entry(
          "Angles",
          "",
          Patterns::List(Patterns::Double(-180.0, 180.0), 0, 37),
          "The angles of the fibres to the wound's long axis to compare "
          "[degrees], e.g. '0, 15, 30, 45, 60, 75, 90'. Each run turns "
          "every fibre family of 'Constitutive law = gasser_ogden_holzapfel' "
          "to 'Wound axis' + angle + its 'Material/Fibre angles' value (so "
          "'Fibre angles = 59, -59' gives two families at +-59 degrees "
          "about the direction the angle names). Empty: a single run. Each "
          "angle runs into <Directory>/<Run name>/angle_<angle>/, and "
          "<Directory>/<Run name>/orientation_study.txt (and .csv) compares "
          "them.");
        prm.declare_entry("Wound axis",
                          "0",
                          Patterns::Double(-360.0, 360.0),
                          "The wound's long axis as an angle in the fibre "
                          "plane, measured as 'Material/Fibre angles' are "
                          "[degrees]: 0 for a wound along x in the x-y "
                          "plane; 90 for the built-in V in 2D with 'Fibre "
                          "plane normal = 0, 1, 0' (the V runs along z).");
        prm.declare_entry("Skin surface",
                          "",
                          Patterns::Anything(),
                          "The boundary whose displacement along 'Material/"
                          "Fibre plane normal' is the surface profile: "
                          "'top' for the built-in V's top surface, a "
                          "physical name of a file scene's mesh (e.g. 'top' "
                          "of parameters/elliptical_excision.geo), or empty "
                          "for none. A file scene's mesh must have the "
                          "name.");
        prm.declare_entry("Stress exclusion radius",
                          "0.002",
                          Patterns::Double(0.0, 10.0),
                          "The largest first principal Cauchy stress is "
                          "taken over the quadrature points farther than "
                          "this from the notch apex and from every tied "
                          "stitch site, where the stress is singular [m].");
      }
      prm.leave_subsection();
    }

    void
    OrientationStudy::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Orientation study");
      {
        angles.clear();
        for (const std::string &a :
             Utilities::split_string_list(prm.get("Angles")))
          angles.push_back(Utilities::string_to_double(a));
        wound_axis       = prm.get_double("Wound axis");
        skin_surface     = prm.get("Skin surface");
        exclusion_radius = prm.get_double("Stress exclusion radius");
      }
      prm.leave_subsection();
    }

    void
    OrientationStudy::validate(const AllParameters &all) const
    {
      if (!skin_surface.empty() && skin_surface != "top" &&
          all.mesh.generator != MeshGenerator::file)
        reject("Orientation study",
               "Skin surface",
               "'" + skin_surface + "'",
               "names a boundary of a mesh file; the built-in V's is 'top' "
               "(or empty for none)");
      if (angles.empty())
        return;
      const auto refuse = [&](const std::string &why) {
        reject("Orientation study", "Angles", to_string(angles[0]), why);
      };
      if (!all.sequence_study.orders.empty() ||
          !all.refinement_study.discretisations.empty() ||
          !all.model_reductions.reductions.empty() ||
          all.verification.domain != ManufacturedDomain::none)
        refuse("cannot be combined with a sequence, refinement, "
               "model-reduction or manufactured-solution study; leave the "
               "others empty / none");
      if (all.solver.mode != SolutionMode::newton)
        refuse("needs 'Solver/Solution mode = newton' (a study compares "
               "converged equilibria)");
      const auto fibres = ConstitutiveLaw::gasser_ogden_holzapfel;
      bool       any    = all.material.law == fibres;
      for (const auto &r : all.scene.regions)
        {
          any = any || r.law == fibres;
          if (r.law == fibres && !r.fibre_angles.empty())
            reject("Scene",
                   "Regions",
                   "'" + r.group + ": ...'",
                   "gives fibre angles of its own, which an orientation "
                   "study cannot turn; leave them out so that the region "
                   "takes the Material section's 'Fibre angles'");
        }
      if (!any)
        refuse("needs fibres to turn: 'Material/Constitutive law = "
               "gasser_ogden_holzapfel' or a region with that law");
      std::vector<double> sorted = angles;
      std::sort(sorted.begin(), sorted.end());
      if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
        refuse("lists an angle twice; each angle may be run once only");
    }

    void
    Stitches::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Stitches");
      {
        prm.declare_entry("Number of sites",
                          "10",
                          Patterns::Integer(1, 100),
                          "n: stitch sites per flank, at reference heights "
                          "y_k = (H - d) + k d / n, k = 1..n (k = n is the "
                          "top corner of the flank).");
        prm.declare_entry("Stitches inserted",
                          "7",
                          Patterns::Integer(0, 100),
                          "How many stitches are tied: the m lowest sites "
                          "1..m, in the insertion order. Ignored for a custom "
                          "order.");
        prm.declare_entry("Insertion order",
                          "bottom_up",
                          Patterns::Selection(
                            "bottom_up|top_down|centre_out|custom"),
                          "Order in which the stitches are tied: of the "
                          "'Stitches inserted' lowest sites 1..m bottom up, "
                          "top down, or centre out (the middle one first, "
                          "then alternately above and below), or the "
                          "'Custom order'.");
        prm.declare_entry("Custom order",
                          "",
                          Patterns::List(Patterns::Integer(1, 100), 0),
                          "Comma-separated site indices, tied in this order "
                          "(Insertion order = custom), e.g. 4, 1, 7.");
        prm.declare_entry("Insertion mode",
                          "sequential",
                          Patterns::Selection("sequential|simultaneous"),
                          "'sequential': the stitches are pulled closed one "
                          "after the other in the insertion order, each over "
                          "'Increments per stitch' increments, and stay tied. "
                          "'simultaneous': all of them together over "
                          "'Increments per stitch' increments.");
        prm.declare_entry("Increments per stitch",
                          "4",
                          Patterns::Integer(1, 10000),
                          "Load increments over which each stitch is pulled "
                          "closed.");
        prm.declare_entry("Closure fraction",
                          "1",
                          Patterns::Double(0.0, 1.0),
                          "Share of its gap a stitch closes: 1 brings the two "
                          "sites together, 0.2 shortens the gap it finds "
                          "when it is inserted by 20% (a partly tightened "
                          "suture). Must be > 0.");
        prm.declare_entry("Bite width",
                          "0",
                          Patterns::Double(0.0, 10.0),
                          "Length of flank each stitch grips, centred at its "
                          "site and measured along the flank: every flank "
                          "node within half of it is tied to the point at "
                          "the same reference height on the other flank. 0 "
                          "ties single node pairs (the seed paper; "
                          "mesh-dependent in 2D). Units: m.");
        prm.declare_entry("Site fractions",
                          "",
                          Patterns::List(Patterns::Double(0.0, 1.0), 0),
                          "Where the sites lie along the wound faces, as "
                          "fractions of each face's arc length from the end "
                          "where the two faces meet (the apex of a V), "
                          "increasing, one per site (their count is then "
                          "'Number of sites'); a left-face point is tied to "
                          "the point at the same fraction of the right face. "
                          "Empty: k / n, k = 1..n (for the V: the heights "
                          "y_k above). Generator = file only; the V's sites "
                          "are fixed by the Geometry section.");
        prm.declare_entry("Suture spacing along z",
                          "0",
                          Patterns::Double(0.0, 10.0),
                          "3D only: distance between interrupted sutures "
                          "along the wound (z). Each stitch row is then "
                          "n = floor(W / spacing) separate sutures at "
                          "z = W/2 + (j - (n - 1)/2) spacing, each gripping "
                          "the flank over 'Bite width' along z as well (0: "
                          "the node layer at its z, which the mesh must "
                          "have). 0: every stitch ties its whole line along "
                          "z (a continuous suture). Units: m.");
      }
      prm.leave_subsection();
    }

    void
    Stitches::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Stitches");
      {
        n_sites             = prm.get_integer("Number of sites");
        n_inserted          = prm.get_integer("Stitches inserted");
        const std::string o = prm.get("Insertion order");
        order               = o == "bottom_up"  ? InsertionOrder::bottom_up :
                              o == "top_down"   ? InsertionOrder::top_down :
                              o == "centre_out" ? InsertionOrder::centre_out :
                                                  InsertionOrder::custom;
        custom_order.clear();
        for (const auto &item :
             Utilities::split_string_list(prm.get("Custom order")))
          custom_order.push_back(Utilities::string_to_int(item));
        mode                  = prm.get("Insertion mode") == "sequential" ?
                                  InsertionMode::sequential :
                                  InsertionMode::simultaneous;
        increments_per_stitch = prm.get_integer("Increments per stitch");
        closure_fraction      = prm.get_double("Closure fraction");
        bite_width            = prm.get_double("Bite width");
        suture_spacing        = prm.get_double("Suture spacing along z");
        site_fractions.clear();
        for (const auto &item :
             Utilities::split_string_list(prm.get("Site fractions")))
          site_fractions.push_back(Utilities::string_to_double(item));
      }
      prm.leave_subsection();
    }

    void
    Stitches::validate(const AllParameters &all) const
    {
      const Stitches &s  = *this;
      const Geometry &g  = all.geometry;
      const double    wl = g.left_half_width(), wr = g.right_half_width();
      if (s.suture_spacing > 0)
        {
          const auto bad = [&](const std::string &allowed) {
            reject("Stitches",
                   "Suture spacing along z",
                   to_string(s.suture_spacing),
                   allowed);
          };
          if (g.dimension != 3)
            bad("needs 'Geometry/Dimension = 3' (0 in 2D)");
          if (all.mesh.generator == MeshGenerator::file)
            bad("applies to the extruded V only; a 3D scene from a file "
                "places its sutures by 'Site fractions' or 'Scene/Stitch "
                "points' (0)");
          if (s.suture_spacing > g.wound_length)
            bad("must be <= 'Geometry/Wound length' = " +
                to_string(g.wound_length));
          const double layer =
            g.wound_length / all.mesh.elements_along_wound_length;
          for (const double z : s.suture_positions(g.wound_length))
            if (std::abs(z / layer - std::round(z / layer)) > 1e-6)
              bad("puts a suture at z = " + to_string(z) +
                  ", between the element layers (every " + to_string(layer) +
                  " m, 'Mesh/Elements along wound length'); choose a "
                  "spacing that lands on them");
        }
      if (s.order != InsertionOrder::custom && s.n_inserted > s.n_sites)
        reject("Stitches",
               "Stitches inserted",
               to_string(s.n_inserted),
               "must be <= 'Number of sites' = " + to_string(s.n_sites));
      if (s.order == InsertionOrder::custom)
        {
          std::vector<bool> seen(s.n_sites + 1, false);
          for (const unsigned int k : s.custom_order)
            {
              if (k > s.n_sites)
                reject("Stitches",
                       "Custom order",
                       to_string(k),
                       "site indices must lie in 1.." + to_string(s.n_sites));
              if (seen[k])
                reject("Stitches",
                       "Custom order",
                       to_string(k),
                       "each site may be tied once only");
              seen[k] = true;
            }
        }
      if (!s.site_fractions.empty())
        {
          std::ostringstream given;
          for (const double f : s.site_fractions)
            given << (given.str().empty() ? "" : ", ") << f;
          if (all.mesh.generator != MeshGenerator::file)
            reject("Stitches",
                   "Site fractions",
                   given.str(),
                   "applies to a scene read from a file ('Mesh/Generator = "
                   "file'); the V's sites are fixed by its geometry (leave "
                   "it empty)");
          if (s.site_fractions.size() != s.n_sites)
            reject("Stitches",
                   "Site fractions",
                   given.str(),
                   "must give one fraction per site: 'Number of sites' = " +
                     to_string(s.n_sites));
          for (std::size_t k = 0; k < s.site_fractions.size(); ++k)
            if (!(s.site_fractions[k] > 0) ||
                (k > 0 && !(s.site_fractions[k] > s.site_fractions[k - 1])))
              reject("Stitches",
                     "Site fractions",
                     given.str(),
                     "must increase strictly within (0, 1]");
        }
      if (all.mesh.generator != MeshGenerator::file)
        {
          // the shorter flank's site spacing, measured along the flank
          const double w       = std::min(wl, wr);
          const double spacing = std::hypot(g.notch_depth, w) / s.n_sites;
          if (!(s.bite_width >= 0 && s.bite_width < spacing))
            reject("Stitches",
                   "Bite width",
                   to_string(s.bite_width),
                   "must lie in [0, flank length / Number of sites = " +
                     to_string(spacing) +
                     " m) so that neighbouring bites do not overlap");
          const double flank = std::hypot(g.notch_depth, w);
          if (s.bite_width > 0 && s.bite_width < 1e-6 * flank)
            reject("Stitches",
                   "Bite width",
                   to_string(s.bite_width),
                   "must be 0 (single node pairs) or at least 1e-6 x the "
                   "flank length = " +
                     to_string(1e-6 * flank) +
                     " m: no mesh face is that narrow, and Newton cannot "
                     "converge on a bite it cannot resolve");
        }
      if (!(s.closure_fraction > 0))
        reject("Stitches",
               "Closure fraction",
               to_string(s.closure_fraction),
               "must lie in (0, 1]");
    }

    std::vector<double>
    Stitches::fractions() const
    {
      if (!site_fractions.empty())
        return site_fractions;
      std::vector<double> f;
      for (unsigned int k = 1; k <= n_sites; ++k)
        f.push_back(double(k) / n_sites);
      return f;
    }

    std::vector<double>
    Stitches::suture_positions(const double wound_length) const
    {
      std::vector<double> z;
      if (!(suture_spacing > 0))
        return z;
      const unsigned int n = static_cast<unsigned int>(
        std::floor(wound_length / suture_spacing + 1e-9));
      for (unsigned int j = 0; j < n; ++j)
        z.push_back(0.5 * wound_length +
                    (j - 0.5 * (n - 1.0)) * suture_spacing);
      return z;
    }

    // -------------------------------------------------- BoundaryConditions
    namespace
    {
      SideSupport
      parse_support(const std::string &s)
      {
        return s == "roller"  ? SideSupport::roller :
               s == "clamped" ? SideSupport::clamped :
                                SideSupport::free;
      }
    } // namespace

    void
    BoundaryConditions::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Boundary conditions");
      {
        prm.declare_entry("Bottom",
                          "clamped",
                          Patterns::Selection("clamped|roller|free"),
                          "Bottom y = 0 (boundary id " +
                            std::to_string(BoundaryIds::bottom) +
                            "): 'clamped' u = 0; 'roller' u_y = 0; 'free' "
                            "traction free.");
        prm.declare_entry("Sides",
                          "roller",
                          Patterns::Selection("roller|clamped|free"),
                          "Sides x = 0 and x = L (ids " +
                            std::to_string(BoundaryIds::left_side) + ", " +
                            std::to_string(BoundaryIds::right_side) +
                            "): 'roller' u_x = 0 with u_y free (the seed "
                            "paper); 'clamped' u = 0; 'free' traction free.");
      }
      prm.leave_subsection();
    }

    void
    BoundaryConditions::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Boundary conditions");
      {
        bottom = parse_support(prm.get("Bottom"));
        sides  = parse_support(prm.get("Sides"));
      }
      prm.leave_subsection();
    }

    // -------------------------------------------------------------- Solver
    void
    Solver::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Solver");
      {
        prm.declare_entry("Solution mode",
                          "newton",
                          Patterns::Selection("newton|incremental"),
                          "'newton': Newton-Raphson equilibrium iterations "
                          "in every increment. 'incremental': the seed "
                          "paper's scheme, one linear solve of the "
                          "incremental equations (eq. 7, 8) per increment.");
        prm.declare_entry("Relative residual tolerance",
                          "1e-8",
                          Patterns::Double(0.0, 1.0),
                          "Newton stops when |r| <= this times the first "
                          "residual of the increment (or the absolute one).");
        prm.declare_entry("Absolute residual tolerance",
                          "1e-10",
                          Patterns::Double(0.0),
                          "Newton stops when |r| <= this. Units: N.");
        prm.declare_entry("Update tolerance",
                          "1e-8",
                          Patterns::Double(0.0, 1.0),
                          "Newton also needs |du| <= this times |u|.");
        prm.declare_entry("Max Newton iterations",
                          "25",
                          Patterns::Integer(1, 1000),
                          "Newton iterations per increment before the "
                          "increment fails.");
        prm.declare_entry(
          "Indefinite tangent",
          "auto",
          Patterns::Selection("auto|shift|exact"),
          "What a Newton correction does where the tangent is not positive "
          "definite (found by 'Linear solver/Direct solver = cholmod'; the "
          "other solvers solve as it is). 'shift': solve it on the tangent "
          "with its diagonal raised until it is positive definite, a "
          "direction in which the energy falls, toward a stable state (what "
          "carries the adaptive study past the apex's loss of stability). "
          "'exact': the Newton step on the tangent as it is (LU). 'auto': "
          "shift, except for St. Venant-Kirchhoff, whose energy falls "
          "toward collapse under compression, so that descent there "
          "crushes elements.");
        prm.declare_entry("Line search",
                          "false",
                          Patterns::Bool(),
                          "Energy line search on the Newton corrections: a "
                          "correction that raises the strain energy above "
                          "the Armijo bound W0 + 1e-4 alpha dW/dalpha is "
                          "halved until it does not (the prescribed stitch "
                          "increments stay whole). Off by default: it slows "
                          "the stitch scenes, whose full Newton steps raise "
                          "the energy transiently and still converge.");
        prm.declare_entry("Line search steps",
                          "6",
                          Patterns::Integer(1, 30),
                          "Most halvings of one correction by the line "
                          "search.");
        prm.declare_entry("Max increment cuts",
                          "4",
                          Patterns::Integer(0, 20),
                          "When Newton fails (no convergence, divergence, "
                          "stagnation, det F <= 0 at a quadrature point, or "
                          "a stretch below 'Min admissible stretch'), the "
                          "load step is halved and retried, at most this "
                          "many times in a row; then the run stops with a "
                          "message, keeping every converged increment.");
        prm.declare_entry("Easy step iterations",
                          "5",
                          Patterns::Integer(0, 100),
                          "After a cut, a sub-step that converged in at most "
                          "this many linear solves (the predictor included) "
                          "doubles the next sub-step, up to the whole "
                          "increment; 0 keeps the cut size.");
        prm.declare_entry("Min admissible stretch",
                          "0",
                          Patterns::Double(0, 1),
                          "A converged state whose smallest principal "
                          "stretch lies below this is rejected and the load "
                          "step cut, as if Newton had failed. 0: only det F "
                          "<= 0 is rejected. For St. Venant-Kirchhoff, whose "
                          "uniaxial stress peaks at a stretch of 1/sqrt(3) = "
                          "0.577, 0.6 keeps the run off the softening "
                          "branch.");
      }
      prm.leave_subsection();
    }

    void
    Solver::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Solver");
      {
        mode = prm.get("Solution mode") == "newton" ? SolutionMode::newton :
                                                      SolutionMode::incremental;
        residual_tolerance_relative =
          prm.get_double("Relative residual tolerance");
        residual_tolerance_absolute =
          prm.get_double("Absolute residual tolerance");
        update_tolerance = prm.get_double("Update tolerance");
        // double precision resolves a relative change of about 2.2e-16:
        // a tolerance below a few of those is never met, Newton stagnates
        const std::string precision =
          "double precision resolves relative changes of about 2.2e-16, so "
          "a smaller tolerance is never met and Newton stagnates";
        if (update_tolerance < 1e-15)
          reject("Solver",
                 "Update tolerance",
                 to_string(update_tolerance),
                 "must be >= 1e-15: " + precision);
        if (residual_tolerance_relative < 1e-15 &&
            !(residual_tolerance_absolute > 0))
          reject("Solver",
                 "Relative residual tolerance",
                 to_string(residual_tolerance_relative),
                 "must be >= 1e-15 when 'Absolute residual tolerance' = " +
                   to_string(residual_tolerance_absolute) +
                   " (Newton stops at either): " + precision);
        max_newton_iterations  = prm.get_integer("Max Newton iterations");
        max_increment_cuts     = prm.get_integer("Max increment cuts");
        easy_step_iterations   = prm.get_integer("Easy step iterations");
        min_admissible_stretch = prm.get_double("Min admissible stretch");
        line_search            = prm.get_bool("Line search");
        line_search_steps      = prm.get_integer("Line search steps");
      }
      prm.leave_subsection();
    }

    // -------------------------------------------------------------- Output
    std::string
    Output::run_directory() const
    {
      return (std::filesystem::path(directory) / run_name).string();
    }

    void
    Output::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Output");
      {
        prm.declare_entry("Directory",
                          "output",
                          Patterns::DirectoryName(),
                          "Folder for all runs, relative to the working "
                          "directory; results go to <Directory>/<Run name>/.");
        prm.declare_entry("Run name",
                          "v_wound",
                          Patterns::Anything(),
                          "Name of this run's folder; letters, digits, '_', "
                          "'-' and '.' only.");
        prm.declare_entry("Verbosity",
                          "normal",
                          Patterns::Selection("quiet|normal|verbose"),
                          "'quiet': warnings and errors only; 'normal': the "
                          "scene, a progress line per increment and the "
                          "final summary; 'verbose': also every Newton "
                          "iteration and the mesh details. The warnings "
                          "(flanks crossing, stitches pushing, a law "
                          "outside its range) reach stdout at every level.");
        prm.declare_entry("Test mode",
                          "false",
                          Patterns::Bool(),
                          "Print only deterministic quantities (no timings, "
                          "no paths), for the test suite.");
        prm.declare_entry("Write VTU",
                          "true",
                          Patterns::Bool(),
                          "Write one .vtu per increment and the .pvd record.");
        prm.declare_entry("Checkpoint every",
                          "0",
                          Patterns::Integer(0),
                          "Write the run's state to <run folder>/checkpoint "
                          "after every k-th increment and after the last "
                          "(0: never). 'suture --restart <file.prm>' resumes "
                          "a stopped or killed run from it: the table and "
                          "the VTU series go on from the checkpointed "
                          "increment, and the result is the uninterrupted "
                          "run's. The checkpoint holds the (adaptively "
                          "refined) p4est mesh and resumes on any number "
                          "of MPI ranks.");
        prm.declare_entry("Probe points",
                          "",
                          Patterns::Anything(),
                          "Reference points whose displacement the run "
                          "reports after every increment, as 'x, y; x, y' "
                          "('x, y, z' in 3D) [m]: columns probe_k_ux, "
                          "probe_k_uy (probe_k_uz) of the table, k = 1, 2, "
                          "..., and a line each in the summary. A point "
                          "outside the mesh is refused.");
      }
      prm.leave_subsection();
    }

    void
    Output::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Output");
      {
        directory           = prm.get("Directory");
        run_name            = prm.get("Run name");
        const std::string v = prm.get("Verbosity");
        verbosity           = v == "quiet"  ? Verbosity::quiet :
                              v == "normal" ? Verbosity::normal :
                                              Verbosity::verbose;
        test_mode           = prm.get_bool("Test mode");
        write_vtu           = prm.get_bool("Write VTU");
        checkpoint_every    = prm.get_integer("Checkpoint every");
        probe_points.clear();
        const std::string points = prm.get("Probe points");
        for (const std::string &item :
             Utilities::split_string_list(points, ';'))
          {
            const std::vector<std::string> xyz =
              Utilities::split_string_list(item, ',');
            std::array<double, 3> p{{0, 0, 0}};
            try
              {
                if (xyz.size() < 2 || xyz.size() > 3)
                  throw std::invalid_argument(item);
                for (unsigned int d = 0; d < xyz.size(); ++d)
                  p[d] = Utilities::string_to_double(xyz[d]);
              }
            catch (...)
              {
                reject("Output",
                       "Probe points",
                       "'" + points + "'",
                       "'" + item + "' is not a point 'x, y' or 'x, y, z' [m]");
              }
            probe_points.push_back(p);
          }
      }
      prm.leave_subsection();
    }

    void
    Output::validate(const AllParameters &all) const
    {
      if (probe_points.size() > 100)
        reject("Output",
               "Probe points",
               to_string(probe_points.size()) + " points",
               "at most 100 points");
      for (const auto &p : probe_points)
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]) ||
            !std::isfinite(p[2]) || (all.geometry.dimension == 2 && p[2] != 0))
          reject("Output",
                 "Probe points",
                 "'" + to_string(p[0]) + ", " + to_string(p[1]) + ", " +
                   to_string(p[2]) + "'",
                 "a point needs finite coordinates, and a 2D scene's points "
                 "have two");
      if (run_name == "." || run_name == "..")
        reject("Output",
               "Run name",
               "'" + run_name + "'",
               "'" + run_name +
                 "' is the output folder itself or its parent, not a run "
                 "folder of its own; give the run a name such as v_wound");
      if (run_name.empty() || run_name.size() > 255 ||
          run_name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                     "abcdefghijklmnopqrstuvwxyz"
                                     "0123456789_.-") != std::string::npos)
        reject("Output",
               "Run name",
               "'" + run_name + "'",
               "use letters, digits, '_', '-' and '.' only (at most 255)");
      if (directory.empty())
        reject("Output", "Directory", "''", "must not be empty");
    }

    // ------------------------------------------------------------- Contact
    void
    Contact::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Contact");
      {
        prm.declare_entry(
          "Mode",
          "off",
          Patterns::Selection("off|on|auto"),
          "Frictionless contact between the wound faces. 'off': the seed "
          "paper's model, in which the flanks may pass through each other "
          "near the apex (the run reports by how much); 'on': penalty "
          "contact throughout; 'auto': the run starts without contact and, "
          "when an increment ends with the flanks crossing, switches contact "
          "on and solves that increment again, saying so.");
        prm.declare_entry(
          "Surfaces",
          "left_flank, right_flank",
          Patterns::List(Patterns::Selection("bottom|left_side|right_side|"
                                             "top_left|top_right|left_flank|"
                                             "right_flank"),
                         2,
                         2),
          "The two surfaces in contact, slave then master: the slave's "
          "quadrature points are kept out of the master's faces.");
        prm.declare_entry(
          "Penalty factor",
          "100",
          Patterns::Double(0.0, 1e8),
          "alpha in the penalty eps = alpha E' / h per slave face (E' = E / "
          "(1 - nu^2), h the face length, in 3D the square root of the face "
          "area). A contact pressure p leaves a "
          "penetration p h / (alpha E'), i.e. p / (alpha E') of a face: at "
          "alpha = 100 and p = E' / 10, 1/1000 of a face. Larger alpha: "
          "less penetration, a stiffer Newton system.");
      }
      prm.leave_subsection();
    }

    void
    Contact::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Contact");
      {
        const std::string m = prm.get("Mode");
        mode                = m == "off" ? ContactMode::off :
                              m == "on"  ? ContactMode::on :
                                           ContactMode::automatic;
        const auto names =
          Utilities::split_string_list(prm.get("Surfaces"), ',');
        const auto id = [](const std::string &name) -> types::boundary_id {
          for (types::boundary_id i = 1; i < 8; ++i)
            if (BoundaryIds::name(i) ==
                Utilities::replace_in_string(name, "_", " "))
              return i;
          AssertThrow(false, ExcInternalError());
          return 0;
        };
        slave          = id(names[0]);
        master         = id(names[1]);
        penalty_factor = prm.get_double("Penalty factor");
      }
      prm.leave_subsection();
    }

    void
    Contact::validate(const AllParameters &all) const
    {
      if (mode != ContactMode::off)
        {
          const std::string shown = mode == ContactMode::on ? "on" : "auto";
          if (all.solver.mode != SolutionMode::newton)
            reject("Contact",
                   "Mode",
                   shown,
                   "needs 'Solver/Solution mode = newton' (the contact "
                   "forces are not linear in the increment)");
          if (all.geometry.domain == Domain::left_half)
            reject("Contact",
                   "Mode",
                   shown,
                   "needs 'Geometry/Domain = full' (the mirrored flank is "
                   "not a surface of the half model)");
          if (!(penalty_factor > 0))
            reject("Contact",
                   "Penalty factor",
                   to_string(penalty_factor),
                   "must be > 0 with 'Contact/Mode = " + shown +
                     "' (0 leaves the flanks free to pass through each "
                     "other; use 'Mode = off' for that)");
          if (slave == master)
            reject("Contact",
                   "Surfaces",
                   BoundaryIds::name(slave),
                   "needs two different surfaces");
        }
    }

    // ---------------------------------------------------- RefinementStudy
    std::string
    Discretisation::label() const
    {
      return "q" + std::to_string(degree) +
             (refinement == StudyRefinement::uniform ? "_uniform" :
                                                       "_adaptive");
    }

    Discretisation
    Discretisation::parse(const std::string &spec, const std::string &entry)
    {
      const std::string allowed =
        "write 'Q<degree> uniform <first>..<last>' or 'Q<degree> adaptive "
        "<level> cycles <n>', e.g. 'Q1 uniform 0..3' or 'Q2 adaptive 0 "
        "cycles 4' (degree 1..4, levels 0..8, cycles 1..12)";
      const auto       slash   = entry.find('/');
      const auto       section = entry.substr(0, slash);
      const auto       name    = entry.substr(slash + 1);
      std::smatch      m;
      const auto       quoted = "'" + spec + "'";
      const std::regex uniform(
        R"(\s*[Qq]([1-4])\s+uniform\s+([0-9]+)\s*\.\.\s*([0-9]+)\s*)");
      const std::regex adaptive(
        R"(\s*[Qq]([1-4])\s+adaptive\s+([0-9]+)\s+cycles\s+([0-9]+)\s*)");
      Discretisation d;
      if (spec.size() > 200)
        reject(section,
               name,
               "a text of " + std::to_string(spec.size()) + " characters",
               allowed);
      if (std::regex_match(spec, m, uniform))
        {
          d.refinement  = StudyRefinement::uniform;
          d.first_level = std::stoi(m[2]);
          d.last_level  = std::stoi(m[3]);
          d.cycles      = 0;
          if (d.last_level < d.first_level || d.last_level > 8)
            reject(section,
                   name,
                   quoted,
                   "the levels must satisfy first <= last <= 8");
        }
      else if (std::regex_match(spec, m, adaptive))
        {
          d.refinement  = StudyRefinement::adaptive;
          d.first_level = std::stoi(m[2]);
          d.last_level  = d.first_level;
          d.cycles      = std::stoi(m[3]);
          if (d.first_level > 8 || d.cycles < 1 || d.cycles > 12)
            reject(section, name, quoted, allowed);
        }
      else
        reject(section, name, quoted, allowed);
      d.degree = std::stoi(m[1]);
      return d;
    }

    void
    RefinementStudy::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Refinement study");
      {
        prm.declare_entry(
          "Discretisations",
          "",
          Patterns::Anything(),
          "Discretisations to compare, separated by ';': 'Q<degree> uniform "
          "<first>..<last>' runs the scene once per level of 'Mesh/Global "
          "refinements'; 'Q<degree> adaptive <level> cycles <n>' runs it at "
          "that level and then refines the final state n times (indicator, "
          "fractions and limits from the Adaptivity section), each cycle a "
          "run of the study. Empty: no study. Runs go to <Directory>/<Run "
          "name>/<q2_uniform_3 ...>/, the table to refinement_study.csv and "
          "the report to refinement_study.txt there.");
        prm.declare_entry("Reference degree",
                          "0",
                          Patterns::Integer(0, 4),
                          "The reference values are extrapolated from the "
                          "uniform discretisation of this degree (0: the "
                          "highest degree among the uniform ones).");
        prm.declare_entry("Richardson levels",
                          "3",
                          Patterns::Integer(3, 9),
                          "How many of the reference's finest levels the "
                          "extrapolation Q(h) = Q* + C h^p is fitted to.");
        prm.declare_entry("Surface points",
                          "0.025, 0.04",
                          Patterns::List(Patterns::Double(), 0, 20),
                          "x of the points on the top surface whose "
                          "displacement is a quantity of interest [m]. The "
                          "built-in V's top surface y = H: not sampled on a "
                          "scene read from 'Mesh/Mesh file'.");
        prm.declare_entry("Stress exclusion radius",
                          "0.002",
                          Patterns::Double(0.0, 10.0),
                          "The largest first principal Cauchy stress is "
                          "taken over the quadrature points farther than "
                          "this from the notch apex and from every tied "
                          "stitch site, where the stress is singular [m].");
        prm.declare_entry("Error tolerances",
                          "0.01, 0.001",
                          Patterns::List(Patterns::Double(0.0, 1.0), 1, 10),
                          "Relative errors of the stitch-force sum for which "
                          "the report names the cheapest discretisation.");
      }
      prm.leave_subsection();
    }

    void
    RefinementStudy::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Refinement study");
      {
        discretisations.clear();
        for (const std::string &spec :
             Utilities::split_string_list(prm.get("Discretisations"), ';'))
          if (!spec.empty())
            discretisations.push_back(
              Discretisation::parse(spec, "Refinement study/Discretisations"));
        reference_degree  = prm.get_integer("Reference degree");
        richardson_levels = prm.get_integer("Richardson levels");
        surface_points    = Utilities::string_to_double(
          Utilities::split_string_list(prm.get("Surface points")));
        exclusion_radius = prm.get_double("Stress exclusion radius");
        tolerances       = Utilities::string_to_double(
          Utilities::split_string_list(prm.get("Error tolerances")));
      }
      prm.leave_subsection();
    }

    void
    RefinementStudy::validate(const AllParameters &all) const
    {
      const RefinementStudy &rs = *this;
      const Geometry        &g  = all.geometry;
      const double wl = g.left_half_width(), wr = g.right_half_width();
      if (!rs.discretisations.empty())
        {
          const std::string spec = "'" + rs.discretisations[0].label() + "'";
          if (all.verification.domain != ManufacturedDomain::none ||
              !all.sequence_study.orders.empty())
            reject("Refinement study",
                   "Discretisations",
                   spec,
                   "cannot be combined with a manufactured-solution or a "
                   "sequence study; leave the others empty / none");
          if (all.solver.mode != SolutionMode::newton)
            reject("Refinement study",
                   "Discretisations",
                   spec,
                   "needs 'Solver/Solution mode = newton' (a study compares "
                   "converged equilibria)");
          if (all.adaptivity.mode != AdaptiveRefinement::none)
            reject("Adaptivity",
                   "Refinement",
                   all.adaptivity.mode == AdaptiveRefinement::final_state ?
                     "final_state" :
                     "between_increments",
                   "must be none in a refinement study: the study sets it "
                   "per discretisation");
          unsigned int best = 0, levels = 0;
          for (const Discretisation &d : rs.discretisations)
            if (d.refinement == StudyRefinement::uniform &&
                (rs.reference_degree == 0 ? d.degree >= best :
                                            d.degree == rs.reference_degree))
              {
                best   = d.degree;
                levels = d.last_level - d.first_level + 1;
              }
          if (best == 0)
            reject("Refinement study",
                   "Reference degree",
                   to_string(rs.reference_degree),
                   "no uniform discretisation of " +
                     std::string(rs.reference_degree == 0 ? "any degree" :
                                                            "this degree") +
                     " is listed in 'Discretisations' to extrapolate the "
                     "reference from");
          if (levels < rs.richardson_levels)
            reject("Refinement study",
                   "Discretisations",
                   "'Q" + to_string(best) + " uniform' with " +
                     to_string(levels) + " levels",
                   "the reference discretisation needs at least 'Richardson "
                   "levels' = " +
                     to_string(rs.richardson_levels) + " levels");
        }
      // both kinds of study sample the surface points
      if ((!rs.discretisations.empty() ||
           !all.model_reductions.reductions.empty()) &&
          all.mesh.generator != MeshGenerator::file)
        for (const double x : rs.surface_points)
          if (!(x >= 0 && x <= g.length) ||
              (x > g.wound_centre - wl && x < g.wound_centre + wr))
            reject("Refinement study",
                   "Surface points",
                   to_string(x),
                   "must lie on the top surface: in [0, Length] outside "
                   "the opening (" +
                     to_string(g.wound_centre - wl) + ", " +
                     to_string(g.wound_centre + wr) + ")");
    }

    // ------------------------------------------------------- LinearSolver
    void
    LinearSolver::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Linear solver");
      {
        prm.declare_entry(
          "Back end",
          "auto",
          Patterns::Selection("auto|deal.II|trilinos"),
          "Whose vectors and matrices hold the equilibrium system.  The mesh "
          "is always a p4est parallel::distributed::Triangulation, split "
          "over the MPI ranks (mpirun -np N), and every feature runs on any "
          "number of ranks.  'deal.II': deal.II's sparse matrices, direct "
          "solves by UMFPACK; one MPI rank only (UMFPACK is serial). "
          "'trilinos': Trilinos' distributed matrices, direct solves by "
          "Amesos KLU, a parallel VTU (.pvtu) per increment on more than "
          "one rank. 'auto': deal.II on one rank, trilinos on more.");
        prm.declare_entry(
          "Type",
          "auto",
          Patterns::Selection("auto|direct|amg_cg"),
          "'direct': sparse direct ('Direct solver'). 'amg_cg': conjugate gradients "
          "preconditioned by Trilinos ML smoothed-aggregation AMG. 'auto': "
          "direct up to 'Direct solver limit' DoFs, amg_cg above.");
        prm.declare_entry(
          "Direct solver",
          "cholmod",
          Patterns::Selection("cholmod|umfpack"),
          "The sparse direct solver of the deal.II back end. 'cholmod': "
          "CHOLMOD's supernodal Cholesky factorisation of the symmetric "
          "tangent, its symbolic analysis (ordering, supernodes) done once "
          "per mesh and reused by every Newton iteration; a tangent that "
          "is not positive definite (an instability, a locking scene) is "
          "factorised by UMFPACK instead and counted. 'umfpack': UMFPACK's "
          "LU for every solve. The Trilinos back end solves directly with "
          "Amesos KLU.");
        prm.declare_entry(
          "Cholesky ordering",
          "nested_dissection",
          Patterns::Selection("nested_dissection|minimum_degree"),
          "The fill-reducing ordering of 'Direct solver = cholmod': METIS' "
          "nested dissection or approximate minimum degree (AMD).");
        prm.declare_entry(
          "Direct solver limit",
          "auto",
          Patterns::Anything(),
          "Largest number of DoFs 'Type = auto' solves directly: a positive "
          "integer, or 'auto': 1000000 in 2D, 150000 in 3D, where a direct "
          "solve stops being faster than AMG-CG (doc/solvers.md).");
        prm.declare_entry(
          "Near null space",
          "rigid_body",
          Patterns::Selection("rigid_body|translations"),
          "What ML is told about the near null space of elasticity: "
          "'rigid_body' gives the translations and the rotations (1 in 2D, "
          "3 in 3D) built from the nodes' reference positions; "
          "'translations' the constant modes alone (ML's default use in "
          "deal.II), with which the iterations grow under refinement.");
        prm.declare_entry("Krylov tolerance",
                          "1e-8",
                          Patterns::Double(0.0, 1.0),
                          "CG stops when the residual is this fraction of "
                          "the right-hand side (with Eisenstat-Walker: the "
                          "smallest forcing term).");
        prm.declare_entry("Eisenstat-Walker",
                          "false",
                          Patterns::Bool(),
                          "Inexact Newton: solve iteration k only to "
                          "eta_k = min(0.1, 0.9 (r_k / r_k-1)^2) of its "
                          "right-hand side (choice 2 of Eisenstat & Walker, "
                          "SIAM J. Sci. Comput. 17 (1996) 16-32), never "
                          "below 'Krylov tolerance'.");
        prm.declare_entry("Max Krylov iterations",
                          "1000",
                          Patterns::Integer(1),
                          "CG gives up after this many iterations; the "
                          "solve is then repeated on a fresh hierarchy and, "
                          "failing that, directly (said in the log).");
        prm.declare_entry("AMG rebuild growth",
                          "1.5",
                          Patterns::Double(1.0),
                          "The AMG hierarchy built on one tangent is reused "
                          "for the next ones until a solve needs this many "
                          "times the iterations of the first solve after "
                          "the build; 1 rebuilds for every solve.");
      }
      prm.leave_subsection();
    }

    void
    LinearSolver::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Linear solver");
      {
        const std::string b     = prm.get("Back end");
        back_end                = b == "deal.II"  ? BackEnd::dealii :
                                  b == "trilinos" ? BackEnd::trilinos :
                                                    BackEnd::automatic;
        const std::string t     = prm.get("Type");
        type                    = t == "auto"   ? LinearSolverType::automatic :
                                  t == "direct" ? LinearSolverType::direct :
                                                  LinearSolverType::amg_cg;
        const std::string limit = prm.get("Direct solver limit");
        if (limit == "auto")
          direct_limit = 0;
        else
          {
            // at most 10 digits, so that the bound check cannot overflow
            if (!std::regex_match(limit, std::regex("[1-9][0-9]{0,9}")) ||
                std::stoll(limit) > 2000000000)
              reject("Linear solver",
                     "Direct solver limit",
                     limit,
                     "must be 'auto' or a whole number of DoFs from 1 to "
                     "2000000000");
            direct_limit = static_cast<unsigned int>(std::stoll(limit));
          }
        direct = prm.get("Direct solver") == "cholmod" ? DirectSolver::cholmod :
                                                         DirectSolver::umfpack;
        nested_dissection = prm.get("Cholesky ordering") == "nested_dissection";
        rigid_body_modes  = prm.get("Near null space") == "rigid_body";
        krylov_tolerance  = prm.get_double("Krylov tolerance");
        eisenstat_walker  = prm.get_bool("Eisenstat-Walker");
        max_krylov_iterations = prm.get_integer("Max Krylov iterations");
        rebuild_growth        = prm.get_double("AMG rebuild growth");
      }
      prm.leave_subsection();
    }

    // ---------------------------------------------------- ModelReductions
    void
    ModelReductions::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Model reductions");
      {
        prm.declare_entry(
          "Reductions",
          "",
          Patterns::MultipleSelection("small_strain|half_domain|incremental"),
          "Cheaper models to compare with the full one (Newton, finite "
          "strain) on this scene: 'small_strain' (linear elasticity, "
          "'Material/Kinematics = small_strain'), 'half_domain' (the left "
          "half with a symmetry condition, 'Geometry/Domain = left_half'; "
          "reported not applicable when the scene is not mirror-symmetric), "
          "'incremental' (the seed paper's scheme without equilibrium "
          "iterations, with as many increments as Newton needs linear "
          "solves: equal cost). Empty: a single run. Runs go to <Directory>/<Run name>/<full, ...>/ and "
          "the comparison to model_reductions.txt there.");
        prm.declare_entry("Tolerance",
                          "0.05",
                          Patterns::Double(0.0, 1.0),
                          "A reduction is adequate for the scene when its "
                          "error on every stitch tension (relative to the "
                          "largest), on their sum and on the strain energy "
                          "(relative) is at most this.");
      }
      prm.leave_subsection();
    }

    void
    ModelReductions::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Model reductions");
      {
        reductions = Utilities::split_string_list(prm.get("Reductions"));
        reductions.erase(std::remove(reductions.begin(), reductions.end(), ""),
                         reductions.end());
        tolerance = prm.get_double("Tolerance");
      }
      prm.leave_subsection();
    }

    void
    ModelReductions::validate(const AllParameters &all) const
    {
      if (!reductions.empty())
        {
          const std::string first = "'" + reductions[0] + "'";
          if (!all.refinement_study.discretisations.empty() ||
              !all.sequence_study.orders.empty() ||
              all.verification.domain != ManufacturedDomain::none)
            reject("Model reductions",
                   "Reductions",
                   first,
                   "cannot be combined with a refinement, sequence or "
                   "manufactured-solution study; leave the others empty / "
                   "none");
          if (all.solver.mode != SolutionMode::newton ||
              all.material.small_strain ||
              all.adaptivity.mode != AdaptiveRefinement::none)
            reject("Model reductions",
                   "Reductions",
                   first,
                   "are compared with the full model: set 'Solver/Solution "
                   "mode = newton', 'Material/Kinematics = finite_strain' "
                   "and 'Adaptivity/Refinement = none'");
          for (const std::string &r : reductions)
            if (all.contact.mode != ContactMode::off &&
                (r == "half_domain" || r == "incremental"))
              reject("Model reductions",
                     "Reductions",
                     "'" + r + "'",
                     "has no contact between the wound faces (the half "
                     "model has one flank, the incremental scheme no "
                     "Newton iterations); with 'Contact/Mode' on or auto "
                     "compare small_strain only");
        }
    }

    // ------------------------------------------------------ ErrorEstimate
    void
    ErrorEstimate::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Error estimate");
      {
        prm.declare_entry(
          "Stitch forces",
          "false",
          Patterns::Bool(),
          "Estimate the discretisation error of every stitch tension and of "
          "their sum at the final state (and at every sample of a study): a "
          "dual-weighted residual with the influence function of each "
          "stitch's reaction in the space one degree higher on the same "
          "mesh, one factorisation for all stitches. Printed beside each "
          "tension with the corrected value. It is reliable where the mesh "
          "resolves the bite ends and underestimates the error where it "
          "does not (doc/error_estimates.md).");
        prm.declare_entry(
          "Energy",
          "false",
          Patterns::Bool(),
          "Estimate the discretisation error of the energy at the final "
          "state (and at every sample of a study): the strain energy, with "
          "contact the penalty's too (the table's 'energy'), and with dead "
          "loads their potential (the potential energy, printed on a line "
          "of its own). Its change along the Newton step of the problem "
          "one degree higher on the same mesh, on the stitch forces' "
          "factorisation.");
        prm.declare_entry(
          "Probe displacements",
          "false",
          Patterns::Bool(),
          "Estimate the discretisation error of every displacement "
          "component at the 'Output/Probe points' at the final state, as "
          "'Energy' does the energy's.");
      }
      prm.leave_subsection();
    }

    void
    ErrorEstimate::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Error estimate");
      stitch_forces       = prm.get_bool("Stitch forces");
      energy              = prm.get_bool("Energy");
      probe_displacements = prm.get_bool("Probe displacements");
      prm.leave_subsection();
    }

    bool
    ErrorEstimate::needed(const AllParameters &all) const
    {
      return stitch_forces || energy || probe_displacements ||
             (all.adaptivity.mode != AdaptiveRefinement::none &&
              all.adaptivity.indicator == RefinementIndicator::goal_oriented);
    }

    void
    ErrorEstimate::validate(const AllParameters &all) const
    {
      if (!needed(all))
        return;
      if (probe_displacements && all.output.probe_points.empty())
        reject("Error estimate",
               "Probe displacements",
               "true",
               "needs at least one point in 'Output/Probe points'");
      // the entry that asked for the estimate
      const bool        asked = stitch_forces || energy || probe_displacements;
      const std::string section = asked ? "Error estimate" : "Adaptivity",
                        entry   = !asked        ? "Indicator" :
                                  stitch_forces ? "Stitch forces" :
                                  energy        ? "Energy" :
                                                  "Probe displacements",
                        value   = asked ? "true" : "goal_oriented";
      if (all.material.formulation == Formulation::mixed)
        reject(section,
               entry,
               value,
               "is available with 'Material/Formulation = displacement' "
               "only (the mixed formulation's pressure space depends on the "
               "degree, so its residual in the enriched space is not the "
               "primal one)");
      if (all.solver.mode != SolutionMode::newton)
        reject(section,
               entry,
               value,
               "needs 'Solver/Solution mode = newton': the estimate assumes "
               "an equilibrium state, which the incremental scheme does not "
               "reach");
    }

    // ------------------------------------------------------- AllParameters
    void
    AllParameters::declare_parameters(ParameterHandler &prm)
    {
      Geometry::declare_parameters(prm);
      Mesh::declare_parameters(prm);
      FiniteElement::declare_parameters(prm);
      Material::declare_parameters(prm);
      Stitches::declare_parameters(prm);
      BoundaryConditions::declare_parameters(prm);
      Scene::declare_parameters(prm);
      Solver::declare_parameters(prm);
      LinearSolver::declare_parameters(prm);
      Output::declare_parameters(prm);
      Contact::declare_parameters(prm);
      SequenceStudy::declare_parameters(prm);
      OrientationStudy::declare_parameters(prm);
      Verification::declare_parameters(prm);
      Adaptivity::declare_parameters(prm);
      RefinementStudy::declare_parameters(prm);
      ModelReductions::declare_parameters(prm);
      ErrorEstimate::declare_parameters(prm);
    }

    void
    AllParameters::parse_parameters(ParameterHandler &prm)
    {
      geometry.parse_parameters(prm);
      mesh.parse_parameters(prm);
      finite_element.parse_parameters(prm);
      material.parse_parameters(prm);
      stitches.parse_parameters(prm);
      boundary_conditions.parse_parameters(prm);
      scene.parse_parameters(prm);
      solver.parse_parameters(prm);
      linear_solver.parse_parameters(prm);
      output.parse_parameters(prm);
      contact.parse_parameters(prm);
      sequence_study.parse_parameters(prm);
      orientation_study.parse_parameters(prm);
      verification.parse_parameters(prm);
      adaptivity.parse_parameters(prm);
      refinement_study.parse_parameters(prm);
      model_reductions.parse_parameters(prm);
      error_estimate.parse_parameters(prm);
      {
        // 'Solver/Indefinite tangent = auto' depends on the material
        prm.enter_subsection("Solver");
        const std::string t = prm.get("Indefinite tangent");
        prm.leave_subsection();
        solver.shift_indefinite =
          t == "shift" ||
          (t == "auto" && material.law != ConstitutiveLaw::st_venant_kirchhoff);
      }
    }

    std::string
    AllParameters::resolve_path(const std::string &file) const
    {
      const std::filesystem::path p(file);
      if (p.is_absolute() || input_directory.empty())
        return p.string();
      return (std::filesystem::path(input_directory) / p).string();
    }

    void
    AllParameters::validate() const
    {
      geometry.validate(*this);
      mesh.validate(*this);
      material.validate(*this);
      stitches.validate(*this);
      scene.validate(*this);
      output.validate(*this);
      verification.validate(*this);
      adaptivity.validate(*this);
      contact.validate(*this);
      refinement_study.validate(*this);
      model_reductions.validate(*this);
      sequence_study.validate(*this);
      orientation_study.validate(*this);
      error_estimate.validate(*this);
    }

    void
    set_entry(ParameterHandler  &prm,
              const std::string &section,
              const std::string &entry,
              const std::string &value)
    {
      prm.enter_subsection(section);
      prm.set(entry, value);
      prm.leave_subsection();
    }

    AllParameters
    read(const std::string &filename, ParameterHandler &prm)
    {
      AllParameters::declare_parameters(prm);

      if (!std::filesystem::is_regular_file(filename) ||
          !std::ifstream(filename))
        throw InputError("parameter file '" + filename +
                         "' cannot be read: no such readable file. Usage: "
                         "suture <file.prm>; the files in parameters/ are "
                         "examples.");
      std::string                                       text;
      std::vector<std::pair<std::string, unsigned int>> origin;
      std::vector<std::filesystem::path>                stack{
        std::filesystem::canonical(filename)};
      const std::string extension =
        std::filesystem::path(filename).extension().string();
      if (extension == ".xml" || extension == ".json")
        throw InputError("parameter file '" + filename +
                         "': parameter files are read in deal.II's text "
                         "format (subsection / set / end, as in "
                         "parameters/v_wound.prm), not as " +
                         extension.substr(1) +
                         "; 'suture --defaults' prints every entry in it");
      expand_includes(filename, text, origin, stack);
      const std::map<std::string, unsigned int> set_at =
        check_entries(filename, text, origin);
      const std::size_t n_entries = set_at.size();
      try
        {
          std::istringstream input(text);
          prm.parse_input(input, filename, "", false);
        }
      catch (const ExceptionBase &e)
        {
          std::ostringstream info;
          e.print_info(info);
          // deal.II counts the lines of the expanded text: name the file
          // and line they came from
          std::string message = one_line(info.str());
          message             = with_file_lines(message, filename, origin);
          throw InputError("in parameter file '" + filename + "': " + message +
                           " Run 'suture --defaults' for every entry and "
                           "what it allows.");
        }

      // a relative file name refers to the folder of the file that sets
      // it, as an include does
      for (const auto &[section, entry] :
           {std::pair<std::string, std::string>{"Mesh", "Mesh file"},
            {"Mesh", "Gmsh geometry file"}})
        {
          const auto it = set_at.find(section + "/" + entry);
          if (it == set_at.end())
            continue;
          const std::filesystem::path from(origin[it->second].first);
          prm.enter_subsection(section);
          const std::filesystem::path value(prm.get(entry));
          if (value.is_relative() && !value.empty() &&
              from.string() != filename &&
              from.parent_path() != stack.front().parent_path())
            prm.set(entry, (from.parent_path() / value).string());
          prm.leave_subsection();
        }
      if (n_entries == 0 &&
          Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
        std::cerr << "Warning: parameter file '" << filename
                  << "' sets no entry: the built-in default scene runs "
                     "(every default: suture --defaults)"
                  << std::endl;
      return parse(prm, std::filesystem::path(filename).parent_path().string());
    }

    AllParameters
    parse(ParameterHandler &prm, const std::string &input_directory)
    {
      AllParameters p;
      p.input_directory = input_directory;
      try
        {
          p.parse_parameters(prm);
        }
      catch (const ExceptionBase &e)
        {
          // a value its pattern let through but that cannot be converted
          // (e.g. 1e-400, below the smallest double)
          std::ostringstream info;
          e.print_info(info);
          const std::string what = one_line(info.str());
          throw InputError(
            what +
            (what.find("to a double") != std::string::npos ?
               " A number must be 0 or lie between 2.2e-308 and 1.8e308 in "
               "size (a double), and in the entry's range." :
               "") +
            " Run 'suture --defaults' for every entry and what it allows.");
        }
      p.validate();
      return p;
    }
  } // namespace Parameters
} // namespace Suture
