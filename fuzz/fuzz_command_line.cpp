// Fuzz target: feature_curves_tool::parse_command_line
// (tools/feature_curves/Parse_options.h).  The input is split at NUL bytes into
// arguments.
//
// Property: any argument list is either refused with Usage_error or parsed;
// parsing the same list twice gives the same options; --help text is built
// without error.
#include "Check_options.h"
#include "Help.h"
#include "Parse_options.h"

#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  using namespace feature_curves_tool;
  std::vector<std::string> arguments(1);
  for (std::size_t i = 0; i < size && arguments.size() <= 256; ++i) {
    if (data[i] == 0) arguments.emplace_back();
    else arguments.back().push_back(char(data[i]));
  }
  Options options;
  try {
    options = parse_command_line(arguments);
  } catch (const Usage_error&) {
    return 0;
  }
  const Options again = parse_command_line(arguments);
  if (again.input != options.input || again.output != options.output || again.help != options.help ||
      again.parameters.neighbor_radius != options.parameters.neighbor_radius)
    std::abort();
  try {
    check_complete(options);
  } catch (const Usage_error&) {
  }
  if (options.help && help_text("feature_curves").empty()) std::abort();
  return 0;
}
