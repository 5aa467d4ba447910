// Malformed inputs: every one must give a ConfigError whose message names the file
// position, the key and what is allowed. The schema used here is the core one (grid,
// boundaries) plus a small module-like reader; the full riser schema has its own
// table in tests/app.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "core/Boundaries.hpp"
#include "core/Config.hpp"
#include "core/Grid.hpp"

using namespace riser::core;

namespace {

// A reader shaped like a module's fromYaml, exercising every accessor kind.
void readAll(Config& cfg) {
  const Node root = cfg.root();
  Grid::fromYaml(root.child("geometry"), 1e-6);
  Boundaries::fromYaml(root.child("boundaries"));
  const Node p = root.child("particles");
  p.quantity("diameter", "m", 1e-6, Range::positive());
  p.quantity("density", "kg/m^3", 1600.0, Range::positive());
  p.number("restitution", 0.6, Range::restitution());
  p.integer("real_per_parcel", 100L, Range::atLeast(1));
  p.child("drag").choice("model", {"di_felice", "stokes", "none"}, "di_felice");
  p.flag("cohesive_force", false);
  p.quantities("heights", "m", {0.1}, Range::nonNegative());
  root.child("run").quantity("end_time", "s", 1.0, Range::positive());
  cfg.checkAllKeysUsed();
}

const std::string GRID_ONLY = "geometry: {width: 50 mm, height: 1 m, nx: 40, ny: 150}\n";
const std::string GOOD_GEOMETRY = GRID_ONLY + "boundaries: {bottom: {gas_velocity: 1 m/s}}\n";

struct Case {
  std::string name;
  std::string yaml;
  std::vector<std::string> expected;  // substrings the message must contain
};

class Malformed : public ::testing::TestWithParam<Case> {};

TEST_P(Malformed, GivesLocatedMessage) {
  const Case& c = GetParam();
  try {
    auto cfg = Config::fromString(c.yaml, "in.yaml");
    readAll(cfg);
    FAIL() << "no error for " << c.name;
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    for (const auto& s : c.expected) EXPECT_NE(msg.find(s), std::string::npos) << "message: " << msg << "\nmissing: " << s;
  }
}

const std::vector<Case> CASES = {
    {"yaml_syntax", "geometry: {width: 1\n", {"in.yaml:", "YAML syntax error"}},
    {"not_a_map", "- 1\n- 2\n", {"in.yaml:1:1", "map of sections"}},
    {"unknown_top_key", GOOD_GEOMETRY + "partcles: {diameter: 1 um}\n", {"in.yaml:3:1", "unknown key 'partcles'", "did you mean 'particles'"}},
    {"unknown_nested_key", GOOD_GEOMETRY + "particles:\n  diamter: 1 um\n", {"in.yaml:4:3", "particles.diamter", "did you mean 'diameter'", "density"}},
    {"missing_required", "geometry: {width: 50 mm, height: 1 m, nx: 40}\n", {"geometry.ny", "required key is missing"}},
    {"negative_diameter", GOOD_GEOMETRY + "particles: {diameter: -1 um}\n", {"in.yaml:3:13", "particles.diameter", "out of range", "> 0"}},
    {"zero_diameter", GOOD_GEOMETRY + "particles: {diameter: 0}\n", {"particles.diameter", "> 0"}},
    {"restitution_above_one", GOOD_GEOMETRY + "particles: {restitution: 1.2}\n", {"particles.restitution", "(0, 1]"}},
    {"restitution_zero", GOOD_GEOMETRY + "particles: {restitution: 0}\n", {"particles.restitution", "(0, 1]"}},
    {"too_few_cells", "geometry: {width: 50 mm, height: 1 m, nx: 2, ny: 150}\n", {"in.yaml:1:39", "geometry.nx", "[3, 100000]"}},
    {"fractional_cells", "geometry: {width: 50 mm, height: 1 m, nx: 40.5, ny: 150}\n", {"geometry.nx", "whole number"}},
    {"wrong_dimension", "geometry: {width: 50 kg, height: 1 m, nx: 40, ny: 150}\n", {"geometry.width", "units of kg", "expected m"}},
    {"unknown_unit", "geometry: {width: 50 furlong, height: 1 m, nx: 40, ny: 150}\n", {"geometry.width", "unknown unit 'furlong'"}},
    {"not_a_number", "geometry: {width: wide, height: 1 m, nx: 40, ny: 150}\n", {"geometry.width", "not a number"}},
    {"number_is_map", "geometry: {width: {a: 1}, height: 1 m, nx: 40, ny: 150}\n", {"geometry.width", "got a section"}},
    {"number_is_list", "geometry: {width: [1, 2], height: 1 m, nx: 40, ny: 150}\n", {"geometry.width", "got a list"}},
    {"section_is_scalar", GOOD_GEOMETRY + "particles: 3\n", {"in.yaml:3:1", "particles", "expected a section"}},
    {"unknown_model", GOOD_GEOMETRY + "particles: {drag: {model: schiller}}\n", {"particles.drag.model", "unknown name 'schiller'", "di_felice, stokes, none"}},
    {"model_is_list", GOOD_GEOMETRY + "particles: {drag: {model: [a]}}\n", {"particles.drag.model", "expected one of"}},
    {"bad_flag", GOOD_GEOMETRY + "particles: {cohesive_force: maybe}\n", {"particles.cohesive_force", "true or false"}},
    {"bad_list_item", GOOD_GEOMETRY + "particles: {heights: [0.1, x]}\n", {"particles.heights", "not a number"}},
    {"list_out_of_range", GOOD_GEOMETRY + "particles: {heights: [0.1, -2]}\n", {"particles.heights", "out of range"}},
    {"integer_too_small", GOOD_GEOMETRY + "particles: {real_per_parcel: 0}\n", {"particles.real_per_parcel", ">= 1"}},
    {"periodic_unpaired_x", GRID_ONLY + "boundaries: {left: {type: periodic}, bottom: {gas_velocity: 1}}\n", {"in.yaml:2:21", "boundaries.left.type", "periodic sides come in pairs"}},
    {"periodic_unpaired_y", GRID_ONLY + "boundaries: {top: {type: periodic}, bottom: {gas_velocity: 1}}\n", {"boundaries.top.type", "bottom and top"}},
    {"lateral_inlet", GRID_ONLY + "boundaries: {left: {type: inlet}}\n", {"boundaries.left.type", "unknown name 'inlet'", "wall, periodic"}},
    {"inlet_on_top", GRID_ONLY + "boundaries: {bottom: {type: wall}, top: {type: inlet, gas_velocity: 1}}\n", {"boundaries.top.type", "inlet is at the bottom"}},
    {"inlet_without_velocity", GRID_ONLY + "boundaries: {bottom: {type: inlet}}\n", {"boundaries.bottom.gas_velocity", "required"}},
    {"unknown_inlet_profile", GRID_ONLY + "boundaries: {bottom: {gas_velocity: 1, profile: plug}}\n", {"in.yaml:2:40", "boundaries.bottom.profile", "uniform, parabolic"}},
    {"parabolic_inlet_slip_wall", GRID_ONLY + "boundaries: {left: {type: wall, slip: true}, bottom: {gas_velocity: 1, profile: parabolic}}\n", {"boundaries.bottom.profile", "two no-slip walls"}},
    {"parabolic_inlet_periodic", GRID_ONLY + "boundaries: {left: {type: periodic}, right: {type: periodic}, bottom: {gas_velocity: 1, profile: parabolic}}\n", {"boundaries.bottom.profile", "two no-slip walls"}},
    {"negative_inlet", GRID_ONLY + "boundaries: {bottom: {gas_velocity: -1 m/s}}\n", {"boundaries.bottom.gas_velocity", ">= 0"}},
    {"end_time_zero", GOOD_GEOMETRY + "run: {end_time: 0 s}\n", {"run.end_time", "> 0"}},
    {"end_time_wrong_units", GOOD_GEOMETRY + "run: {end_time: 1 m}\n", {"run.end_time", "units of m", "expected s"}},
    {"key_for_other_model_side", GRID_ONLY + "boundaries: {left: {type: wall, pressure: 0}, bottom: {gas_velocity: 1}}\n", {"boundaries.left.pressure", "unknown key", "slip, type, velocity"}},
    // Issue #24: yaml-cpp keeps both entries of a duplicated key and reads the first.
    {"duplicate_key", "geometry:\n  width: 50 mm\n  height: 1 m\n  nx: 20\n  nx: 30\n  ny: 150\n", {"in.yaml:5:3", "geometry.nx", "duplicated key", "first given at line 4"}},
    {"duplicate_key_in_flow_map", "geometry: {width: 50 mm, height: 1 m, nx: 40, ny: 150, nx: 41}\n", {"in.yaml:1:56", "geometry.nx", "duplicated key"}},
    {"duplicate_key_quoted", "geometry: {width: 50 mm, height: 1 m, nx: 40, ny: 150, \"width\": 1 m}\n", {"geometry.width", "duplicated key"}},
    {"duplicate_section", GOOD_GEOMETRY + "particles: {diameter: 1 um}\nparticles: {density: 2}\n", {"in.yaml:4:1", "particles: duplicated key", "first given at line 3"}},
    {"key_is_a_list", GOOD_GEOMETRY + "? [a, b]\n: 1\n", {"in.yaml:3:3", "a key must be a plain name", "a list"}},
    {"key_is_null", GOOD_GEOMETRY + "particles: {~: 1}\n", {"particles: a key must be a plain name", "null"}},
    {"alias_cycle", GOOD_GEOMETRY + "particles: &p [*p]\n", {"particles.0.0", "nested deeper than 32 levels"}},
    {"nested_too_deep", GOOD_GEOMETRY + "particles: " + std::string(40, '[') + std::string(40, ']') + "\n", {"nested deeper than 32 levels"}},
    {"alias_expansion", GOOD_GEOMETRY + "a: &a [x, x, x, x, x, x, x, x, x, x]\nb: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a, *a]\n"
                        "c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b, *b]\nd: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c, *c]\n"
                        "e: [*d, *d, *d, *d, *d, *d, *d, *d, *d, *d]\n", {"expands to more than 100000 values"}},
    // Issue #24, fuzzing and review of the ranges: values a range did not catch.
    {"infinite_value", GOOD_GEOMETRY + "run: {end_time: inf}\n", {"run.end_time", "'inf' is not a finite number"}},
    {"nan_value", GOOD_GEOMETRY + "particles: {density: nan}\n", {"particles.density", "not a finite number"}},
    {"overflow_by_unit", "geometry: {width: 1e306 km, height: 1 m, nx: 40, ny: 150}\n", {"geometry.width", "'1e306 km' is not a finite number"}},
    {"integer_beyond_2_53", GOOD_GEOMETRY + "particles: {real_per_parcel: 1e300}\n", {"particles.real_per_parcel", "whole number of magnitude <= 2^53"}},
    {"unit_exponent_too_large", "geometry: {width: 1 m^2147483647, height: 1 m, nx: 40, ny: 150}\n", {"geometry.width", "beyond +-12"}},
    {"too_many_cells", "geometry: {width: 50 mm, height: 1 m, nx: 100000, ny: 100000}\n", {"geometry.ny", "10000000000 cells", "<= 100000000"}},
};

INSTANTIATE_TEST_SUITE_P(Core, Malformed, ::testing::ValuesIn(CASES),
                         [](const auto& info) { return info.param.name; });

TEST(MalformedSet, BadAssignment) {
  auto cfg = Config::fromString(GOOD_GEOMETRY, "in.yaml");
  try {
    cfg.set("particles.diameter");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("expected path.to.key=value"), std::string::npos);
  }
}

TEST(MalformedSet, OverrideOfUnknownKeyNamesTheOption) {
  auto cfg = Config::fromString(GOOD_GEOMETRY, "in.yaml");
  cfg.set("particles.diamter=2 um");
  try {
    readAll(cfg);
    FAIL();
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("--set particles.diamter"), std::string::npos) << msg;
    EXPECT_NE(msg.find("did you mean 'diameter'"), std::string::npos) << msg;
  }
}

TEST(MalformedSet, DuplicatedKeyInTheValue) {
  auto cfg = Config::fromString(GOOD_GEOMETRY, "in.yaml");
  try {
    cfg.set("particles={diameter: 1 um, diameter: 2 um}");
    FAIL();
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("--set particles: particles.diameter: duplicated key"), std::string::npos) << msg;
  }
}

TEST(MalformedSet, MissingFile) {
  try {
    Config::fromFile("/nonexistent/riser.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/riser.yaml: cannot open"), std::string::npos);
  }
}

}  // namespace
