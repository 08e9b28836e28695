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
      return Parameters::resolve_path(input_directory, file);
    }

    void
    AllParameters::validate() const
    {
      const bool file_scene = mesh.generator == MeshGenerator::file;
      geometry.validate(file_scene);
      // the size first: a mesh too large to build says so before its
      // entries are checked one by one (a file's once it is read)
      if (!file_scene)
        mesh.check_size(*this, 0);
      mesh.validate(geometry, stitches.n_sites, input_directory);
      material.validate(geometry.dimension, solver.mode, displacement_study());
      stitches.validate(geometry, file_scene, mesh.elements_along_wound_length);
      scene.validate(*this);
      output.validate(geometry.dimension);
      check_one_study();
      verification.validate(geometry.dimension);
      adaptivity.validate(refinement_study.adaptive(),
                          stitches.sequence(),
                          solver.mode);
      contact.validate(solver.mode, geometry.domain);
      refinement_study.validate(geometry,
                                file_scene,
                                solver.mode,
                                adaptivity.mode,
                                !model_reductions.reductions.empty());
      model_reductions.validate(solver.mode,
                                material.small_strain,
                                adaptivity.mode,
                                contact.mode);
      sequence_study.validate(stitches);
      orientation_study.validate(file_scene,
                                 solver.mode,
                                 material.law,
                                 scene.regions);
      error_estimate.validate(adaptivity,
                              !output.probe_points.empty(),
                              material.formulation,
                              solver.mode);
    }

    bool
    AllParameters::displacement_study() const
    {
      return !model_reductions.reductions.empty() ||
             verification.domain != ManufacturedDomain::none;
    }

    void
    AllParameters::check_one_study() const
    {
      // each study that the file sets: its entry, first value and name
      struct Study
      {
        std::string section, entry, value, name;
      };
      std::vector<Study> set;
      if (!sequence_study.orders.empty())
        set.push_back({"Sequence study",
                       "Orders",
                       "'" + sequence_study.orders[0] + "'",
                       "a sequence study"});
      if (!refinement_study.discretisations.empty())
        set.push_back({"Refinement study",
                       "Discretisations",
                       "'" + refinement_study.discretisations[0].label() + "'",
                       "a refinement study"});
      if (!model_reductions.reductions.empty())
        set.push_back({"Model reductions",
                       "Reductions",
                       "'" + model_reductions.reductions[0] + "'",
                       "a model-reduction study"});
      if (!orientation_study.angles.empty())
        set.push_back({"Orientation study",
                       "Angles",
                       to_string(orientation_study.angles[0]),
                       "an orientation study"});
      if (verification.domain != ManufacturedDomain::none)
        set.push_back({"Verification",
                       "Manufactured solution",
                       verification.domain == ManufacturedDomain::square ?
                         "square" :
                         "v_wound",
                       "a manufactured-solution study"});
      if (set.size() > 1)
        reject(set[1].section,
               set[1].entry,
               set[1].value,
               "cannot be combined with " + set[0].name + " ('" +
                 set[0].section + "/" + set[0].entry + "' = " + set[0].value +
                 "): a parameter file runs one study; leave the others "
                 "empty / none");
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
