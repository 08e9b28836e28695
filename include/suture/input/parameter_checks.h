#ifndef suture_input_parameter_checks_h
#define suture_input_parameter_checks_h

#include <suture/input/input_error.h>

#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>

/**
 * What the sections' validate() functions share: the message of a refused
 * entry, and numbers written as the user wrote them.
 */
namespace Suture
{
  namespace Parameters
  {
    /** @p x as the shortest text that reads back to it (stream default). */
    template <typename Number>
    std::string
    to_string(const Number x)
    {
      std::ostringstream s;
      s << x;
      return s.str();
    }

    /** @p text with every run of the characters @p separators (default:
     * white space) replaced by one space (no regular expression: a value
     * of any length). */
    inline std::string
    squeeze(const std::string &text, const char *separators = " \t\n\r\f\v")
    {
      std::string out;
      bool        gap = false;
      for (const char c : text)
        {
          const bool separator = c != '\0' && std::strchr(separators, c);
          if (separator && !gap)
            out += ' ';
          else if (!separator)
            out += c;
          gap = separator;
        }
      return out;
    }

    /** The variables of the Scene section's expressions in a scene of
     * @p dim dimensions, as muparser reads them: the reference position
     * and, last, the load factor (the parser's time). */
    inline std::string
    expression_variables(const unsigned int dim)
    {
      return dim == 2 ? "x,y,lambda" : "x,y,z,lambda";
    }

    /** @p file resolved against @p directory when it is relative (a
     * parameter file's relative file entries refer to its folder). */
    inline std::string
    resolve_path(const std::string &directory, const std::string &file)
    {
      const std::filesystem::path p(file);
      if (p.is_absolute() || directory.empty())
        return p.string();
      return (std::filesystem::path(directory) / p).string();
    }

    /** Throws InputError for entry @p entry of @p section: "parameter
     * 'section/entry' = value is not allowed: allowed". */
    [[noreturn]] inline void
    reject(const std::string &section,
           const std::string &entry,
           const std::string &value,
           const std::string &allowed)
    {
      throw InputError("parameter '" + section + "/" + entry + "' = " + value +
                       " is not allowed: " + allowed);
    }
  } // namespace Parameters
} // namespace Suture

#endif
