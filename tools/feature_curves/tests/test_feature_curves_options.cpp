// Tests of the options of the feature_curves tool: its parser (Parse_options.h)
// and its checks (Check_options.h),
// the table of its parameters (Parameter_options.h) and its help (Help.h),
// and that the defaults it states are the library's.
#include "Check_options.h"
#include "Help.h"
#include "Parse_options.h"

#include <CGAL/Feature_curves/compute_principal_curvatures.h>
#include <CGAL/Feature_curves/fit_parametric_curves.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace feature_curves_tool;
typedef fc::Parametric_curve_network<Kernel> Parametric_network;

Options parse(const std::vector<std::string>& arguments) { return parse_command_line(arguments); }

// The message of the Usage_error that `f` throws ("" if none).
std::string usage_error(const std::function<void()>& f)
{
  try {
    f();
  } catch (const Usage_error& e) {
    return e.what();
  }
  return "";
}

std::string command_line_error(const std::vector<std::string>& arguments)
{
  return usage_error([&] { parse(arguments); });
}

std::string configuration_error(const std::string& text)
{
  return usage_error([&] { parse_configuration(text, "test.cfg"); });
}

bool same(const Parameters& a, const Parameters& b)
{
  return a.number_of_neighbors == b.number_of_neighbors && a.neighbor_radius == b.neighbor_radius &&
         a.neighbor_radius_factor == b.neighbor_radius_factor && a.ridge_threshold == b.ridge_threshold &&
         a.valley_threshold == b.valley_threshold && a.correlation_threshold == b.correlation_threshold &&
         a.correlation_radius == b.correlation_radius && a.ellipsoid_ratio == b.ellipsoid_ratio &&
         a.gap_cone_angle == b.gap_cone_angle && a.maximum_gap_length == b.maximum_gap_length &&
         a.minimum_curve_length == b.minimum_curve_length && a.degree_fitting == b.degree_fitting &&
         a.degree_monge == b.degree_monge && a.heuristic == b.heuristic &&
         a.join_t_junctions == b.join_t_junctions;
}

bool unset(const Parameters& p) { return same(p, Parameters()); }

// One value for every parameter option, and what it must set.
struct Case
{
  std::vector<std::string> names; // the option and its alias
  std::string value;              // "" for a flag
  std::function<bool(const Parameters&)> check;
};

std::vector<Case> every_parameter()
{
  return {
    {{"--neighbors"}, "30", [](const Parameters& p) { return p.number_of_neighbors == 30; }},
    {{"--degree-fitting"}, "3", [](const Parameters& p) { return p.degree_fitting == 3; }},
    {{"--degree-monge"}, "3", [](const Parameters& p) { return p.degree_monge == 3; }},
    {{"--kappa"}, "3.5", [](const Parameters& p) { return p.neighbor_radius_factor == 3.5; }},
    {{"--radius"}, "0.25", [](const Parameters& p) { return p.neighbor_radius == 0.25; }},
    {{"--upper-bound", "--ridge-threshold"}, "12.5", [](const Parameters& p) { return p.ridge_threshold == 12.5; }},
    {{"--lower-bound", "--valley-threshold"}, "-7", [](const Parameters& p) { return p.valley_threshold == -7; }},
    {{"--heuristic"}, "incremental", [](const Parameters& p) { return p.heuristic == Heuristic::INCREMENTAL; }},
    {{"--sigma", "--correlation-threshold"}, "0.75",
     [](const Parameters& p) { return p.correlation_threshold == 0.75; }},
    {{"--delta", "--correlation-radius"}, "1e-2", [](const Parameters& p) { return p.correlation_radius == 0.01; }},
    {{"--ellipsoid-ratio"}, "0.3", [](const Parameters& p) { return p.ellipsoid_ratio == 0.3; }},
    {{"--xi", "--gap-cone-angle"}, "20", [](const Parameters& p) { return p.gap_cone_angle == 20; }},
    {{"--max-gap"}, "4", [](const Parameters& p) { return p.maximum_gap_length == 4; }},
    {{"--min-length"}, "0", [](const Parameters& p) { return p.minimum_curve_length == 0; }},
    {{"--join-tees"}, "", [](const Parameters& p) { return p.join_t_junctions == true; }},
    {{"--no-join-tees"}, "", [](const Parameters& p) { return p.join_t_junctions == false; }},
  };
}

TEST(FeatureCurvesOptions, TheCasesCoverTheTable)
{
  std::size_t names = 0;
  for (const Case& c : every_parameter()) names += c.names.size();
  std::size_t table = 0;
  for (const Parameter_option& o : parameter_options()) table += o.alias ? 2 : 1;
  EXPECT_EQ(names, table);
  EXPECT_EQ(every_parameter().size(), parameter_options().size());
}

TEST(FeatureCurvesOptions, EveryParameterOptionSetsItsParameter)
{
  for (const Case& c : every_parameter())
    for (const std::string& name : c.names) {
      SCOPED_TRACE(name);
      std::vector<std::string> arguments = {"in.xyz", name};
      if (!c.value.empty()) arguments.push_back(c.value);
      const Options o = parse(arguments);
      EXPECT_TRUE(c.check(o.parameters));
      EXPECT_EQ(o.input, "in.xyz");
      if (!c.value.empty()) {
        // The --name=value form gives the same.
        const Options inline_form = parse({"in.xyz", name + "=" + c.value});
        EXPECT_TRUE(same(inline_form.parameters, o.parameters));
      } else {
        EXPECT_NE(command_line_error({name + "=1"}).find("takes no value"), std::string::npos);
      }
    }
}

TEST(FeatureCurvesOptions, OnlyTheGivenParameterIsSet)
{
  const Options o = parse({"--kappa", "2", "x.xyz"});
  Parameters expected;
  expected.neighbor_radius_factor = 2.0;
  EXPECT_TRUE(same(o.parameters, expected));
  EXPECT_TRUE(unset(parse({"x.xyz", "-o", "y"}).parameters));
}

TEST(FeatureCurvesOptions, ToolOptions)
{
  const Options o = parse({"-o", "out.polylines.txt", "--types", "t.txt", "--config", "c.cfg", "--sequential",
                           "in.ply"});
  EXPECT_EQ(o.input, "in.ply");
  EXPECT_EQ(o.output, "out.polylines.txt");
  EXPECT_EQ(o.types_output, "t.txt");
  EXPECT_EQ(o.config_file, "c.cfg");
  EXPECT_TRUE(o.sequential);
  EXPECT_FALSE(o.help);
  EXPECT_EQ(parse({"--output=a b.txt"}).output, "a b.txt");
  EXPECT_FALSE(parse({}).sequential);
  EXPECT_TRUE(parse({"-h"}).help);
  EXPECT_TRUE(parse({"--help"}).help);
  EXPECT_NO_THROW(check_complete(parse({"--help"})));
}

TEST(FeatureCurvesOptions, ParsingReadsNoFile)
{
  // --config only records the name; main.cpp reads the file.
  EXPECT_EQ(parse({"--config", "/no/such/file.cfg"}).config_file, "/no/such/file.cfg");
  EXPECT_EQ(parse({"/no/such/input.xyz"}).input, "/no/such/input.xyz");
}

TEST(FeatureCurvesOptions, ValuesMayStartWithADash)
{
  EXPECT_EQ(parse({"--lower-bound", "-3"}).parameters.valley_threshold, -3.0);
  EXPECT_EQ(parse({"-o", "-weird"}).output, "-weird");
  EXPECT_EQ(parse({"--", "-input.xyz"}).input, "-input.xyz");
  EXPECT_EQ(parse({"-"}).input, "-");
}

TEST(FeatureCurvesOptions, LaterOccurrencesWin)
{
  const Options o = parse({"--kappa", "2", "--kappa", "3", "--no-join-tees", "--join-tees", "-o", "a", "-o", "b"});
  EXPECT_EQ(o.parameters.neighbor_radius_factor, 3.0);
  EXPECT_EQ(o.parameters.join_t_junctions, true);
  EXPECT_EQ(o.output, "b");
}

TEST(FeatureCurvesOptions, HeuristicNames)
{
  EXPECT_EQ(parse({"--heuristic", "ellipsoid"}).parameters.heuristic, Heuristic::ELLIPSOID);
  EXPECT_EQ(parse({"--heuristic", "pca"}).parameters.heuristic, Heuristic::ELLIPSOID);
  EXPECT_EQ(parse({"--heuristic", "PCA"}).parameters.heuristic, Heuristic::ELLIPSOID);
  EXPECT_EQ(parse({"--heuristic", "incremental"}).parameters.heuristic, Heuristic::INCREMENTAL);
  for (const char* bad : {"sphere", "", "pca2", "ellipsoid "}) {
    SCOPED_TRACE(bad);
    EXPECT_NE(command_line_error({"--heuristic", bad}).find("is not a heuristic"), std::string::npos);
  }
}

TEST(FeatureCurvesOptions, NumbersAreStrict)
{
  EXPECT_EQ(parse({"--kappa", "+2.5"}).parameters.neighbor_radius_factor, 2.5);
  EXPECT_EQ(parse({"--kappa", ".5"}).parameters.neighbor_radius_factor, 0.5);
  EXPECT_EQ(parse({"--kappa", "5E-1"}).parameters.neighbor_radius_factor, 0.5);
  EXPECT_EQ(parse({"--kappa", "-0"}).parameters.neighbor_radius_factor, 0.0); // the library refuses it
  struct Bad
  {
    const char* value;
    const char* message;
  };
  const Bad bad[] = {{"1e400", "'1e400' is out of range"}, {"-1e400", "out of range"},
                     {"nan", "'nan' is not finite"},        {"inf", "'inf' is not finite"},
                     {"-infinity", "not finite"},           {"3x", "'3x' is not a number"},
                     {"", "missing value"},                 {" 1", "not a number"},
                     {"1 ", "not a number"},                {"0x10", "not a number"},
                     {"1,5", "not a number"},               {"--", "not a number"},
                     {"++1", "not a number"},               {"e5", "not a number"}};
  for (const Bad& b : bad) {
    SCOPED_TRACE(b.value);
    const std::string error = command_line_error({"--kappa", b.value});
    EXPECT_NE(error.find("option --kappa: "), std::string::npos) << error;
    EXPECT_NE(error.find(b.message), std::string::npos) << error;
  }
  for (const char* name : {"--radius", "--sigma", "--delta", "--ellipsoid-ratio", "--xi", "--max-gap",
                           "--min-length"})
    EXPECT_NE(command_line_error({name, "inf"}).find("not finite"), std::string::npos) << name;
}

TEST(FeatureCurvesOptions, ThresholdsAcceptInfinity)
{
  // The library documents +inf (no ridges) and -inf (no valleys).
  EXPECT_EQ(parse({"--upper-bound", "inf"}).parameters.ridge_threshold, std::numeric_limits<double>::infinity());
  EXPECT_EQ(parse({"--lower-bound", "-inf"}).parameters.valley_threshold, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(parse({"--ridge-threshold", "infinity"}).parameters.ridge_threshold,
            std::numeric_limits<double>::infinity());
  EXPECT_NE(command_line_error({"--upper-bound", "nan"}).find("not finite"), std::string::npos);
  EXPECT_NE(command_line_error({"--upper-bound", "1e400"}).find("out of range"), std::string::npos);
}

TEST(FeatureCurvesOptions, IntegersAreStrict)
{
  EXPECT_EQ(parse({"--neighbors", "-5"}).parameters.number_of_neighbors, -5); // the library refuses it
  EXPECT_EQ(parse({"--neighbors", "+12"}).parameters.number_of_neighbors, 12);
  for (const char* bad : {"12.5", "1e2", "24.0", "x", "", "99999999999999999999"}) {
    SCOPED_TRACE(bad);
    for (const char* name : {"--neighbors", "--degree-fitting", "--degree-monge"})
      EXPECT_NE(command_line_error({name, bad}).find(std::string("option ") + name + ": "), std::string::npos);
  }
  EXPECT_NE(command_line_error({"--neighbors", "12.5"}).find("expected an integer"), std::string::npos);
}

TEST(FeatureCurvesOptions, UsageErrors)
{
  EXPECT_NE(command_line_error({"--frobnicate"}).find("unknown option '--frobnicate'"), std::string::npos);
  EXPECT_NE(command_line_error({"-x"}).find("unknown option '-x'"), std::string::npos);
  EXPECT_NE(command_line_error({"--kappa"}).find("option --kappa needs a value"), std::string::npos);
  EXPECT_NE(command_line_error({"in.xyz", "-o"}).find("option -o needs a value"), std::string::npos);
  EXPECT_NE(command_line_error({"-o", ""}).find("needs a file name"), std::string::npos);
  EXPECT_NE(command_line_error({"--types="}).find("needs a file name"), std::string::npos);
  EXPECT_NE(command_line_error({"--config", ""}).find("needs a file name"), std::string::npos);
  EXPECT_NE(command_line_error({"a.xyz", "b.xyz"}).find("more than one INPUT"), std::string::npos);
  EXPECT_NE(command_line_error({"--sequential=yes"}).find("takes no value"), std::string::npos);
  EXPECT_NE(command_line_error({"--help=1"}).find("takes no value"), std::string::npos);
  EXPECT_NE(usage_error([] { check_complete(parse({"-o", "x"})); }).find("missing INPUT"), std::string::npos);
  EXPECT_NE(usage_error([] { check_complete(parse({"in.xyz"})); }).find("missing -o"), std::string::npos);
  EXPECT_NO_THROW(check_complete(parse({"in.xyz", "-o", "x"})));
}

TEST(FeatureCurvesOptions, ConfigurationThesisKeys)
{
  const Configuration c = parse_configuration("# a configuration of the thesis\n"
                                              "file=models/fandisk.xyz\n"
                                              "  kappa = 3.5  \n"
                                              "\n"
                                              "lower_bound=-0.25\n"
                                              "upper_bound =\t0.5\n"
                                              "heuristic=incremental # trailing comment\n"
                                              "join_tees=false\n"
                                              "ground_truth=models/fandisk.labels\n",
                                              "thesis.cfg");
  EXPECT_EQ(c.file, "models/fandisk.xyz");
  Parameters expected;
  expected.neighbor_radius_factor = 3.5;
  expected.valley_threshold = -0.25;
  expected.ridge_threshold = 0.5;
  expected.heuristic = Heuristic::INCREMENTAL;
  expected.join_t_junctions = false;
  EXPECT_TRUE(same(c.parameters, expected));
  ASSERT_EQ(c.notes.size(), 1u);
  EXPECT_NE(c.notes[0].find("thesis.cfg, line 9: ground_truth is ignored"), std::string::npos) << c.notes[0];
}

TEST(FeatureCurvesOptions, ConfigurationValues)
{
  EXPECT_EQ(parse_configuration("heuristic=pca", "c").parameters.heuristic, Heuristic::ELLIPSOID);
  EXPECT_EQ(parse_configuration("heuristic=ellipsoid", "c").parameters.heuristic, Heuristic::ELLIPSOID);
  EXPECT_EQ(parse_configuration("heuristic=incremental", "c").parameters.heuristic, Heuristic::INCREMENTAL);
  EXPECT_EQ(parse_configuration("join_tees=true", "c").parameters.join_t_junctions, true);
  EXPECT_EQ(parse_configuration("join_tees = False", "c").parameters.join_t_junctions, false);
  EXPECT_EQ(parse_configuration("join_tees=0", "c").parameters.join_t_junctions, false);
  // Windows line endings, no final newline, a later line overriding an earlier one.
  const Configuration c = parse_configuration("kappa=2\r\nkappa=4\r\nfile = a b.xyz\r\n", "c");
  EXPECT_EQ(c.parameters.neighbor_radius_factor, 4.0);
  EXPECT_EQ(c.file, "a b.xyz");
  EXPECT_TRUE(unset(parse_configuration("", "c").parameters));
  EXPECT_TRUE(unset(parse_configuration("\n# only comments\n   \n", "c").parameters));
}

TEST(FeatureCurvesOptions, ConfigurationKnowsEveryParameterByItsLongName)
{
  for (const Case& c : every_parameter()) {
    if (c.value.empty()) continue; // flags: join_tees is tested above
    for (const std::string& name : c.names) {
      std::string key = name.substr(2);
      std::replace(key.begin(), key.end(), '-', '_');
      SCOPED_TRACE(key);
      const Configuration configuration = parse_configuration(key + " = " + c.value + "\n", "c");
      EXPECT_TRUE(c.check(configuration.parameters));
      EXPECT_TRUE(same(configuration.parameters, parse({name, c.value}).parameters));
    }
  }
  EXPECT_NE(configuration_error("no_join_tees=true").find("unknown key 'no_join_tees'"), std::string::npos);
}

TEST(FeatureCurvesOptions, ConfigurationErrorsGiveTheLine)
{
  struct Bad
  {
    const char* text;
    const char* message;
  };
  const Bad bad[] = {
    {"kappa=2\n\nradius_of_doom = 3\n", "test.cfg, line 3: unknown key 'radius_of_doom'"},
    {"# c\nKappa=2\n", "test.cfg, line 2: unknown key 'Kappa'"},
    {"kappa 2\n", "test.cfg, line 1: expected key=value, found 'kappa 2'"},
    {"kappa=2\n=3\n", "test.cfg, line 2: missing key"},
    {"kappa=\n", "test.cfg, line 1: kappa: missing value"},
    {"kappa=3x\n", "test.cfg, line 1: kappa: '3x' is not a number"},
    {"kappa=1e400\n", "line 1: kappa: '1e400' is out of range"},
    {"\n\nlower_bound=nan\n", "line 3: lower_bound: 'nan' is not finite"},
    {"neighbors=24.5\n", "line 1: neighbors: '24.5' is not a number (expected an integer)"},
    {"heuristic=sphere\n", "line 1: heuristic: 'sphere' is not a heuristic"},
    {"join_tees=maybe\n", "line 1: join_tees: 'maybe' is not a boolean"},
    {"file=\n", "line 1: file: missing file name"},
    {"output=x.txt\n", "line 1: unknown key 'output'"},
  };
  for (const Bad& b : bad) {
    SCOPED_TRACE(b.text);
    const std::string error = configuration_error(b.text);
    EXPECT_NE(error.find(b.message), std::string::npos) << error;
  }
}

TEST(FeatureCurvesOptions, CommandLineOverridesTheConfiguration)
{
  const Configuration configuration =
    parse_configuration("file=from_config.xyz\nkappa=2\nupper_bound=1\njoin_tees=false\nground_truth=x\n", "c");
  Options o = parse({"--kappa", "5", "--join-tees", "-o", "out"});
  apply_configuration(configuration, o);
  EXPECT_EQ(o.input, "from_config.xyz"); // no INPUT on the command line
  EXPECT_EQ(o.parameters.neighbor_radius_factor, 5.0);
  EXPECT_EQ(o.parameters.ridge_threshold, 1.0);
  EXPECT_EQ(o.parameters.join_t_junctions, true);
  EXPECT_FALSE(o.parameters.valley_threshold);
  EXPECT_EQ(o.notes.size(), 1u);
  EXPECT_NO_THROW(check_complete(o));

  Options given = parse({"given.xyz"});
  apply_configuration(configuration, given);
  EXPECT_EQ(given.input, "given.xyz");
  EXPECT_EQ(given.parameters.neighbor_radius_factor, 2.0);
  EXPECT_EQ(given.parameters.join_t_junctions, false);
}

TEST(FeatureCurvesOptions, DefaultsAgreeWithTheLibrary)
{
  // The help shows the defaults of the library's Default_parameters.
  typedef CGAL::Feature_curves::Default_parameters D;
  auto text = [](double x) {
    std::ostringstream s;
    s << x;
    return s.str();
  };
  EXPECT_EQ(find_parameter_option("--kappa")->default_text, text(D::neighbor_radius_factor));
  const std::string growth =
    " / omega, times (k / 24)^" + text(D::threshold_growth_exponent) + " for k > 24 neighbours";
  EXPECT_EQ(find_parameter_option("--upper-bound")->default_text, text(D::ridge_threshold_factor) + growth);
  EXPECT_EQ(find_parameter_option("--lower-bound")->default_text, text(D::valley_threshold_factor) + growth);
  EXPECT_EQ(find_parameter_option("--delta")->default_text, text(D::correlation_radius_factor) + " omega");
  EXPECT_EQ(find_parameter_option("--max-gap")->default_text, text(D::maximum_gap_factor) + " omega");
  EXPECT_EQ(find_parameter_option("--min-length")->default_text, text(D::minimum_curve_length_factor) + " omega");
  EXPECT_EQ(find_parameter_option("--sigma")->default_text, text(D::correlation_threshold));
  EXPECT_EQ(find_parameter_option("--ellipsoid-ratio")->default_text, text(D::ellipsoid_ratio));
  EXPECT_EQ(find_parameter_option("--xi")->default_text, text(D::gap_cone_angle));
  EXPECT_EQ(find_parameter_option("--upper-bound")->default_text.find("0.5 / omega, times (k / 24)^0.25"), 0u)
    << "format";
  EXPECT_EQ(find_parameter_option("--neighbors")->default_text, "24, more on noisy points");
}

// What a fuzzer would do, in small: random pieces of valid and invalid input
// must give a result or a Usage_error, nothing else.
TEST(FeatureCurvesOptions, ArbitraryInputGivesAResultOrAUsageError)
{
  std::vector<std::string> pieces = {"=", "#", "\n", "\r\n", " ", "\t", "-", "--", "+", ".", "e", "1", "0",
                                     "-3", "1e400", "nan", "inf", "x", "file", "ground_truth", "kappa",
                                     "join_tees", "true", "pca", "incremental", "-o", "--help", "--config",
                                     "--types", "--sequential", std::string("\0", 1), "\xff"};
  for (const Parameter_option& o : parameter_options()) {
    pieces.push_back(o.name);
    pieces.push_back(internal::config_key(o.name));
  }
  std::mt19937 rng(42);
  std::uniform_int_distribution<std::size_t> piece(0, pieces.size() - 1), length(0, 12);
  for (int run = 0; run < 3000; ++run) {
    std::string text;
    std::vector<std::string> arguments;
    for (std::size_t n = length(rng), i = 0; i < n; ++i) {
      text += pieces[piece(rng)];
      arguments.push_back(pieces[piece(rng)] + (i % 3 ? "" : pieces[piece(rng)]));
    }
    try {
      parse_configuration(text, "fuzz.cfg");
    } catch (const Usage_error&) {
    }
    try {
      Options o = parse_command_line(arguments);
      apply_configuration(Configuration(), o);
      check_complete(o);
    } catch (const Usage_error&) {
    }
  }
}

TEST(FeatureCurvesOptions, HelpListsEveryOptionWithItsDefault)
{
  const std::string help = help_text("feature_curves");
  std::string flat; // the help with its line breaks and indentation as single spaces
  for (char c : help)
    if (!(c == ' ' || c == '\n') || flat.empty() || flat.back() != ' ') flat += c == '\n' ? ' ' : c;
  for (const Parameter_option& o : parameter_options()) {
    EXPECT_NE(help.find(o.name), std::string::npos) << o.name;
    if (o.alias) EXPECT_NE(help.find(o.alias), std::string::npos) << o.alias;
    EXPECT_NE(help.find(o.library_name), std::string::npos) << o.library_name;
    if (!o.default_text.empty())
      EXPECT_NE(flat.find("default: " + o.default_text), std::string::npos) << o.name;
  }
  for (const char* tool_option : {"--output", "--types", "--config", "--sequential", "--help"})
    EXPECT_NE(help.find(tool_option), std::string::npos) << tool_option;
  for (int status = 0; status <= 5; ++status)
    EXPECT_NE(help.find("\n  " + std::to_string(status) + "  "), std::string::npos) << status;
  for (const std::string line : {std::string("Usage: feature_curves INPUT -o OUTPUT.polylines.txt")})
    EXPECT_EQ(help.find(line), 0u);
}

// ---------------------------------------------------------------- outputs, picture, fit

// Each command line, parsed and checked complete, is refused with a usage
// error whose message contains the given text.
void expect_complete_command_lines_refused(
  const std::vector<std::pair<std::vector<std::string>, std::string>>& cases)
{
  for (const auto& c : cases) {
    std::string shown;
    for (const std::string& a : c.first) shown += a + " ";
    SCOPED_TRACE(shown);
    const std::string message = usage_error([&] { check_complete(parse(c.first)); });
    EXPECT_NE(message.find(c.second), std::string::npos) << message;
  }
}

TEST(ToolOptions, Outputs)
{
  const Options o = parse({"in.ply", "--ply", "c.ply", "--obj", "c.obj", "--points", "p.ply", "--json=s.json",
                           "--render", "r.png", "--binary", "-q", "--progress", "ALWAYS"});
  EXPECT_EQ(o.ply_output, "c.ply");
  EXPECT_EQ(o.obj_output, "c.obj");
  EXPECT_EQ(o.points_output, "p.ply");
  EXPECT_EQ(o.json_output, "s.json");
  EXPECT_EQ(o.render_output, "r.png");
  EXPECT_TRUE(o.binary);
  EXPECT_TRUE(o.quiet);
  EXPECT_EQ(o.progress, Progress_mode::ALWAYS);
  EXPECT_NO_THROW(check_complete(o)); // no -o: other outputs suffice
  EXPECT_EQ(o.output_files().size(), 5u);
  EXPECT_EQ(o.output_files().back().first, std::string("--json")); // the summary is written last
  EXPECT_TRUE(parse({"--quiet"}).quiet);
  EXPECT_TRUE(parse({"--version"}).version);
  EXPECT_NO_THROW(check_complete(parse({"--version"})));
  EXPECT_EQ(parse({}).progress, Progress_mode::AUTO);
  EXPECT_EQ(parse({"--progress", "never"}).progress, Progress_mode::NEVER);
}

TEST(ToolOptions, Picture)
{
  const Options o = parse({"in.xyz", "--render", "r.png", "--view", "10,20", "--view=-30.5,-90", "--up-axis", "Y",
                           "--render-size", "320x200", "--render-points", "features", "--render-curves", "c.txt",
                           "--render-curve-types", "c.types"});
  ASSERT_EQ(o.render.views.size(), 2u); // the first --view replaces the default views
  EXPECT_EQ(o.render.views[0], (std::array<double, 2>{10, 20}));
  EXPECT_EQ(o.render.views[1], (std::array<double, 2>{-30.5, -90}));
  EXPECT_EQ(o.render.up_axis, 1);
  EXPECT_EQ(o.render.width, 320);
  EXPECT_EQ(o.render.height, 200);
  EXPECT_EQ(o.render.point_colors, Point_colors::FEATURES);
  EXPECT_EQ(o.render.curves_file, "c.txt");
  EXPECT_EQ(o.render.curve_types_file, "c.types");
  EXPECT_NO_THROW(check_complete(o));

  const Options d = parse({"in.xyz", "--render", "r.png", "--render-size", "64", "--render-curves", "none"});
  EXPECT_EQ(d.render.views.size(), 2u);
  EXPECT_EQ(d.render.width, 64);
  EXPECT_EQ(d.render.height, 64);
  EXPECT_FALSE(d.render.draw_curves);
  EXPECT_TRUE(parse({"--render-curves", "detected"}).render.draw_curves);
  EXPECT_TRUE(parse({"--render-curves", "detected"}).render.curves_file.empty());
}

TEST(ToolOptions, Errors)
{
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
    {{"in.xyz", "--render", "r.png", "--view", "30"}, "is not AZIMUTH,ELEVATION"},
    {{"in.xyz", "--render", "r.png", "--view", "30,"}, "is not AZIMUTH,ELEVATION"},
    {{"in.xyz", "--render", "r.png", "--view", "a,b"}, "is not AZIMUTH,ELEVATION"},
    {{"in.xyz", "--render", "r.png", "--view", "0,90.5"}, "is not in [-90, 90]"},
    {{"in.xyz", "--render", "r.png", "--render-size", "15"}, "each in [16, 8192]"},
    {{"in.xyz", "--render", "r.png", "--render-size", "100x9000"}, "each in [16, 8192]"},
    {{"in.xyz", "--render", "r.png", "--render-size", "100x"}, "is not WIDTH or WIDTHxHEIGHT"},
    {{"in.xyz", "--render", "r.png", "--render-size", "1.5"}, "is not WIDTH or WIDTHxHEIGHT"},
    {{"in.xyz", "--render", "r.png", "--up-axis", "up"}, "is not one of x, y, z"},
    {{"in.xyz", "--render", "r.png", "--render-points", "rainbow"}, "is not one of plain, phase"},
    {{"in.xyz", "--render", "r.png", "--render-curves", ""}, "needs 'detected', 'none' or a file name"},
    {{"in.xyz", "--render", ""}, "option --render needs a file name"},
    {{"in.xyz", "--ply"}, "option --ply needs a value"},
    {{"in.xyz", "--binary=1"}, "takes no value"},
    {{"in.xyz", "--progress", "often"}, "is not one of auto, always, never"},
    {{"in.xyz", "-o", "a", "--up-axis", "y"}, "need --render FILE.png"},
    {{"in.xyz", "-o", "a", "--render-size", "100"}, "need --render FILE.png"},
    {{"in.xyz", "-o", "a", "--render-points", "phase"}, "need --render FILE.png"},
    {{"in.xyz", "--render", "r.png", "--render-curve-types", "t"}, "needs --render-curves FILE"},
    {{"in.xyz", "-o", "a", "--json", "a"}, "options -o and --json name the same file 'a'"},
    {{"in.xyz", "--quiet"}, "missing -o OUTPUT.polylines.txt, or another output"},
    {{"in.xyz", "-o", "a.txt", "--types", "./a.txt"}, "options -o and --types name the same file './a.txt'"},
    // An output named with the extension of another format.
    {{"in.xyz", "--render", "r.jpg"}, "option --render: 'r.jpg' ends in .jpg, but --render writes a PNG image: name it .png"},
    {{"in.xyz", "--ply", "c.OBJ"}, "option --ply: 'c.OBJ' ends in .obj, but --ply writes a PLY file: name it .ply"},
    {{"in.xyz", "--points", "p.xyz"}, "option --points: 'p.xyz' ends in .xyz, but --points writes a PLY file"},
    {{"in.xyz", "-o", "c.json"}, "option -o: 'c.json' ends in .json, but -o writes polylines as text: name it .polylines.txt"},
    {{"in.xyz", "--types", "t.ply"}, "option --types: 't.ply' ends in .ply, but --types writes curve types as text"},
    {{"in.xyz", "--json", "s.txt"}, "option --json: 's.txt' ends in .txt, but --json writes JSON: name it .json"},
    {{"in.xyz", "--parametric", "p.png"}, "option --parametric: 'p.png' ends in .png, but --parametric writes JSON"},
    // --render-curves naming an output of the run.
    {{"in.xyz", "--ply", "c.ply", "--render", "r.png", "--render-curves", "c.ply"},
     "option --render-curves: 'c.ply' is the file of --ply of this run, which holds no polylines"},
    {{"in.xyz", "-o", "c.txt", "--render", "r.png", "--render-curves", "./c.txt", "--render-curve-types", "t.types"},
     "the curves of -o of this run are drawn with their own types"},
    {{"in.xyz", "-o", "c.txt", "--parametric-types", "p.types", "--render", "r.png", "--render-curves", "c.txt",
      "--render-curve-types", "p.types"},
     "option --render-curve-types: 'p.types' is the file of --parametric-types of this run, not the types of the curves drawn"},
    {{"in.xyz", "--types", "t.types", "--render", "r.png", "--render-curves", "old.txt", "--render-curve-types", "t.types"},
     "'t.types' is the file of --types of this run"},
  };
  expect_complete_command_lines_refused(cases);
}

TEST(ToolOptions, NamesOfTheOutputs)
{
  // Extensions of the format, in any case, or that name no format, or none.
  EXPECT_NO_THROW(check_complete(parse({"in.xyz", "-o", "c.polylines.txt", "--types", "c.types", "--ply", "C.PLY",
                                        "--obj", "c", "--points", "p.ply", "--json", "s.JSON", "--render", "r.Png",
                                        "--parametric", "p.json", "--parametric-polylines", "p.polylines",
                                        "--parametric-types", "p.txt"})));
  // The polylines of -o and --parametric-polylines of the run can be drawn.
  const Options own = parse({"in.xyz", "-o", "c.txt", "--types", "c.types", "--parametric-polylines", "p.txt",
                             "--render", "r.png", "--render-curves", "./p.txt"});
  EXPECT_NO_THROW(check_complete(own));
  EXPECT_EQ(own.output_option_of(own.render.curves_file), "--parametric-polylines");
  EXPECT_EQ(own.output_option_of("c.types"), "--types");
  EXPECT_EQ(own.output_option_of("elsewhere/c.txt"), "");
  EXPECT_TRUE(own.samples_parametric_curves());
  EXPECT_NO_THROW(check_complete(parse({"in.xyz", "-o", "c.txt", "--types", "c.types", "--render", "r.png",
                                        "--render-curves", "c.txt", "--render-curve-types", "c.types"})));
  EXPECT_FALSE(parse({"in.xyz", "--parametric", "p.json"}).samples_parametric_curves());
}

TEST(ToolOptions, Parametric)
{
  const Options o = parse({"in.xyz", "--parametric", "p.json", "--parametric-polylines=p.polylines.txt",
                           "--fitting-tolerance", "1.5", "--corner-angle=30"});
  EXPECT_EQ(o.parametric_output, "p.json");
  EXPECT_EQ(o.parametric_polylines_output, "p.polylines.txt");
  EXPECT_EQ(o.fitting.fitting_tolerance, 1.5);
  EXPECT_EQ(o.fitting.corner_angle, 30.0);
  EXPECT_TRUE(o.fits_parametric_curves());
  EXPECT_NO_THROW(check_complete(o)); // the parametric outputs suffice
  const auto files = o.output_files();
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0].first, std::string("--parametric"));
  EXPECT_EQ(files[1].first, std::string("--parametric-polylines"));
  EXPECT_FALSE(parse({"in.xyz", "-o", "a"}).fits_parametric_curves());
  EXPECT_FALSE(parse({"in.xyz", "-o", "a"}).fitting.fitting_tolerance);
  EXPECT_TRUE(parse({"in.xyz", "--parametric-polylines", "a"}).fits_parametric_curves());
  const Options types = parse({"in.xyz", "--parametric-types=p.types", "--parametric-polylines", "p.txt"});
  EXPECT_EQ(types.parametric_types_output, "p.types");
  EXPECT_TRUE(types.fits_parametric_curves());
  EXPECT_TRUE(types.samples_parametric_curves());
  ASSERT_EQ(types.output_files().size(), 2u);
  EXPECT_EQ(types.output_files()[1].first, std::string("--parametric-types"));
  EXPECT_EQ(parse({"--corner-angle", "179.5", "--corner-angle", "0.5"}).fitting.corner_angle, 0.5);
  EXPECT_EQ(parse({"--fitting-tolerance", "1e-3"}).fitting.fitting_tolerance, 1e-3);
  // The summary is still written last.
  EXPECT_EQ(parse({"in.xyz", "--json", "s.json", "--parametric", "p.json"}).output_files().back().first,
            std::string("--json"));

  const std::string tolerance_range = "out of range (expected a positive number of average spacings)";
  const std::string angle_range = "out of range (expected an angle in degrees, in (0, 180))";
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
    {{"in.xyz", "--parametric", "p", "--fitting-tolerance", "0"}, "option --fitting-tolerance: '0' is " + tolerance_range},
    {{"in.xyz", "--parametric", "p", "--fitting-tolerance", "-0.5"}, "'-0.5' is " + tolerance_range},
    {{"in.xyz", "--parametric", "p", "--fitting-tolerance", "-0"}, "'-0' is " + tolerance_range},
    {{"in.xyz", "--parametric", "p", "--fitting-tolerance", "inf"}, "'inf' is not finite"},
    {{"in.xyz", "--parametric", "p", "--fitting-tolerance", "1e400"}, "'1e400' is out of range"},
    {{"in.xyz", "--parametric", "p", "--fitting-tolerance", "two"}, "'two' is not a number"},
    {{"in.xyz", "--parametric", "p", "--fitting-tolerance="}, "option --fitting-tolerance: missing value"},
    {{"in.xyz", "--parametric", "p", "--fitting-tolerance"}, "option --fitting-tolerance needs a value"},
    {{"in.xyz", "--parametric", "p", "--corner-angle", "0"}, "option --corner-angle: '0' is " + angle_range},
    {{"in.xyz", "--parametric", "p", "--corner-angle", "180"}, "'180' is " + angle_range},
    {{"in.xyz", "--parametric", "p", "--corner-angle", "270"}, "'270' is " + angle_range},
    {{"in.xyz", "--parametric", "p", "--corner-angle", "-45"}, "'-45' is " + angle_range},
    {{"in.xyz", "--parametric", "p", "--corner-angle", "nan"}, "'nan' is not finite"},
    {{"in.xyz", "--parametric", "p", "--corner-angle", "45deg"}, "'45deg' is not a number"},
    {{"in.xyz", "--parametric", ""}, "option --parametric needs a file name"},
    {{"in.xyz", "--parametric-polylines="}, "option --parametric-polylines needs a file name"},
    {{"in.xyz", "-o", "a", "--fitting-tolerance", "2"}, "need --parametric FILE.json or --parametric-polylines FILE"},
    {{"in.xyz", "-o", "a", "--corner-angle", "30"}, "need --parametric FILE.json or --parametric-polylines FILE"},
    {{"in.xyz", "--parametric", "a", "--parametric-polylines", "a"},
     "options --parametric and --parametric-polylines name the same file 'a'"},
    {{"in.xyz", "-o", "a", "--parametric", "a"}, "options -o and --parametric name the same file 'a'"},
  };
  expect_complete_command_lines_refused(cases);
}

// The defaults that --help prints are those of fit_parametric_curves().
TEST(ToolOptions, FittingDefaultsAgreeWithTheLibrary)
{
  namespace fcp = CGAL::Feature_curves::parameters;
  const double s = 0.05;
  // Polylines that turn once by 30, 44, 46 and 60 degrees: the corner angle decides which are split.
  fc::Feature_curve_network<Kernel> bent;
  const double pi = 3.14159265358979323846;
  for (double turn : {30.0, 44.0, 46.0, 60.0}) {
    std::vector<Point_3> p;
    const double z = turn; // one plane per polyline, far apart
    for (int i = 0; i <= 30; ++i) p.emplace_back(i * s, 0.0, z);
    const double a = turn * pi / 180;
    for (int i = 1; i <= 30; ++i) p.emplace_back(30 * s + i * s * std::cos(a), i * s * std::sin(a), z);
    bent.polylines.push_back(p);
    bent.types.push_back(fc::Feature_type::RIDGE);
  }
  const Parametric_network by_default = fc::fit_parametric_curves(bent, s);
  const Parametric_network given = fc::fit_parametric_curves(
    bent, s,
    fcp::combine(fcp::fitting_tolerance(Defaults::fitting_tolerance), fcp::corner_angle(Defaults::corner_angle)));
  EXPECT_EQ(double(by_default.tolerance), Defaults::fitting_tolerance * s);
  EXPECT_EQ(double(given.tolerance), double(by_default.tolerance));
  ASSERT_EQ(given.size(), by_default.size());
  for (std::size_t k = 0; k < given.size(); ++k) {
    EXPECT_EQ(given.segments[k].type, by_default.segments[k].type);
    EXPECT_EQ(given.segments[k].source, by_default.segments[k].source);
    EXPECT_EQ(given.segments[k].target, by_default.segments[k].target);
  }
  // And the corner angle matters here: a smaller one splits more polylines
  // at their corner, into two lines that end at the corner vertex (where the
  // curve turns by less than the corner angle, a line may still run into a
  // small arc: no line ends at the corner then).
  auto corners = [&](const Parametric_network& net) {
    std::size_t line_ends = 0;
    for (const auto& g : net.segments)
      if (g.type == fc::Parametric_curve_type::LINE)
        for (const Point_3& end : {g.source, g.target})
          line_ends += std::sqrt(CGAL::squared_distance(end, Point_3(30 * s, 0.0, end.z()))) < 0.1 * s;
    return line_ends / 2;
  };
  const Parametric_network finer = fc::fit_parametric_curves(bent, s, fcp::corner_angle(20.0));
  std::cout << "[ measured ] bent polylines split at their corner: " << corners(by_default)
            << " at the default corner angle, " << corners(finer) << " at 20 degrees\n";
  EXPECT_EQ(corners(by_default), 2u); // the turns of 46 and 60 degrees
  EXPECT_EQ(corners(finer), 3u);      // and 44
}

TEST(ToolOptions, Tiles)
{
  const Options a = parse({"big.ply", "-o", "c.polylines.txt", "--tiles", "auto"});
  EXPECT_TRUE(a.tiles.enabled);
  EXPECT_EQ(a.tiles.tile_points, 0u); // the library's default
  EXPECT_TRUE(a.tiles.directory.empty());
  EXPECT_FALSE(a.tiles.keep);
  EXPECT_NO_THROW(check_complete(a));
  const Options b = parse({"big.ply", "-o", "c.polylines.txt", "--tile-points=2500000", "--tile-dir", "/scratch/t",
                           "--keep-tiles"});
  EXPECT_TRUE(b.tiles.enabled);
  EXPECT_EQ(b.tiles.tile_points, 2500000u);
  EXPECT_EQ(b.tiles.directory, "/scratch/t");
  EXPECT_TRUE(b.tiles.keep);
  EXPECT_NO_THROW(check_complete(b));
  // The steps of a distributed run: the per-tile ones need their tile, all the folder.
  const Options c = parse({"--tile-step", "fit", "--tile", "3", "--tile-dir", "t"});
  EXPECT_EQ(c.tiles.step, "fit");
  EXPECT_EQ(c.tiles.tile, 3);
  EXPECT_NO_THROW(check_complete(c));
  EXPECT_NO_THROW(check_complete(parse({"big.ply", "--tile-step", "plan", "--tile-dir", "t"})));
  EXPECT_NO_THROW(check_complete(parse({"--tile-step", "chain", "--tile-dir", "t", "-o", "c.polylines.txt"})));
  EXPECT_FALSE(parse({"big.ply", "-o", "c.txt"}).tiles.enabled);
}

TEST(ToolOptions, TileErrors)
{
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
    {{"big.ply", "-o", "c.txt", "--tiles", "8"}, "option --tiles: '8' is not one of auto"},
    {{"big.ply", "-o", "c.txt", "--tile-points", "0"}, "option --tile-points needs a positive number of points, got '0'"},
    {{"big.ply", "-o", "c.txt", "--tile-points", "4e6"}, "needs a positive number of points, got '4e6'"},
    {{"big.ply", "-o", "c.txt", "--tiles", "auto", "--points", "p.ply"}, "--points and --render need the points in memory"},
    {{"big.ply", "--tiles", "auto", "--render", "r.png"}, "--points and --render need the points in memory"},
    {{"big.ply", "-o", "c.txt", "--tile-dir", "t"}, "--tile-dir and --keep-tiles need --tiles auto"},
    {{"big.ply", "-o", "c.txt", "--keep-tiles"}, "--tile-dir and --keep-tiles need --tiles auto"},
    {{"--tile-step", "fit", "--tile-dir", "t"}, "option --tile-step fit needs --tile T"},
    {{"--tile-step", "grow", "--tile", "1", "--tile-dir", "t"}, "option --tile needs --tile-step sort, scale"},
    {{"big.ply", "-o", "c.txt", "--tile", "1"}, "option --tile needs --tile-step"},
    {{"--tile-step", "sort", "--tile", "0"}, "option --tile-step needs --tile-dir DIR"},
    {{"--tile-step", "crest", "--tile", "-1", "--tile-dir", "t"}, "option --tile needs a tile number, got '-1'"},
    {{"--tile-step", "shuffle", "--tile-dir", "t"}, "option --tile-step: 'shuffle' is not one of plan, sort"},
    {{"--tile-step", "plan", "--tile-dir", "t"}, "missing INPUT"},
    {{"--tile-step", "chain", "--tile-dir", "t"}, "missing -o OUTPUT.polylines.txt"},
  };
  expect_complete_command_lines_refused(cases);
}

TEST(ToolOptions, HelpListsEveryToolOption)
{
  const std::string help = help_text("feature_curves");
  std::string flat; // line breaks and indentation as single spaces
  for (char c : help)
    if (!(c == ' ' || c == '\n') || flat.empty() || flat.back() != ' ') flat += c == '\n' ? ' ' : c;
  for (const char* option : {"--ply FILE", "--obj FILE", "--points FILE", "--json FILE", "--binary", "--render FILE",
                             "--view AZ,EL", "--up-axis AXIS", "--render-size W[xH]", "--render-points MODE",
                             "--render-curves WHAT", "--render-curve-types FILE", "--progress WHEN", "-q, --quiet",
                             "--version", "default: 800x800", "default: auto", "default: z", "default: plain",
                             "default: detected", "default: 30,20 and 210,20", "--parametric FILE",
                             "--parametric-polylines FILE", "--parametric-types FILE", "--fitting-tolerance S",
                             "--corner-angle DEG", "--tiles auto", "--tile-points N", "--tile-dir DIR",
                             "--keep-tiles", "--tile-step STEP", "--tile T", "default: 1000000",
                             "default: 2; fitting_tolerance", "default: 45; corner_angle"})
    EXPECT_NE(flat.find(option), std::string::npos) << option;
  EXPECT_NE(help.find("\n  130  interrupted"), std::string::npos);
}

} // namespace
