// The bottom layer of the `feature_curves` tool (see README.md): the types
// that every other header speaks of, the errors that main() turns into exit
// statuses, and the names of the curves' types in its files.
#ifndef FEATURE_CURVES_TOOL_TYPES_H
#define FEATURE_CURVES_TOOL_TYPES_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Feature_curves/Feature_curve_network.h>
#include <CGAL/Point_set_3.h>

#include <cctype>
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#ifndef FEATURE_CURVES_VERSION
#define FEATURE_CURVES_VERSION "unknown"
#endif

namespace feature_curves_tool {

namespace fc = CGAL::Feature_curves;

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point_3;
typedef Kernel::Vector_3 Vector_3;
/// Points, with a normal map only when the file gives normals.
typedef CGAL::Point_set_3<Point_3, Vector_3> Point_set;
typedef std::vector<std::vector<Point_3>> Polylines;

/// A bad command line or configuration file; `what()` is a one-line message.
class Usage_error : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// An input file that cannot be read; `what()` names the file (and the line).
class Input_error : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// An output that cannot be written; `what()` names the file.
class Output_error : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// The run was stopped by Ctrl-C or SIGTERM.
class Interrupted : public std::runtime_error
{
public:
  Interrupted() : std::runtime_error("interrupted: no file written") {}
};

/// Throws the error of an input file at a line: "'FILE', line N: message".
[[noreturn]] inline void fail_at_line(const std::string& file, std::size_t line, const std::string& message)
{
  throw Input_error("'" + file + "', line " + std::to_string(line) + ": " + message);
}

/// Checks that `filename` names something that exists and is not a directory.
/// \throws Input_error "'FILE': no such file", or "'FILE': is a directory,
/// not WHAT".
inline void check_file_exists(const std::string& filename, const std::string& what)
{
  std::error_code error;
  if (std::filesystem::is_directory(filename, error))
    throw Input_error("'" + filename + "': is a directory, not " + what);
  if (!std::filesystem::exists(filename, error)) throw Input_error("'" + filename + "': no such file");
}

/// Exit statuses of the tool.
enum class Exit_status : int
{
  SUCCESS = 0,
  USAGE = 1,
  INPUT = 2,
  REFUSED = 3,
  OUTPUT = 4,
  INTERNAL = 5,
  INTERRUPTED = 130 ///< 128 + SIGINT, as shells report a process stopped by Ctrl-C
};

/// Lower-case extension of `filename`, with the dot ("" if none).
inline std::string extension_of(const std::string& filename)
{
  std::string e = std::filesystem::path(filename).extension().string();
  for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

/// Whether two paths name the same file, as far as their text says (relative
/// to the working directory, "." and ".." resolved, links not followed).
inline bool same_file(const std::string& a, const std::string& b)
{
  std::error_code error;
  const std::filesystem::path pa = std::filesystem::absolute(a, error).lexically_normal();
  const std::filesystem::path pb = std::filesystem::absolute(b, error).lexically_normal();
  return pa == pb;
}

/// The word of a curve's type in the files of the tool: "ridge", "valley", "none".
inline const char* type_name(fc::Feature_type t)
{
  switch (t) {
  case fc::Feature_type::RIDGE: return "ridge";
  case fc::Feature_type::VALLEY: return "valley";
  default: return "none";
  }
}

} // namespace feature_curves_tool

#endif // FEATURE_CURVES_TOOL_TYPES_H
