#include <gtest/gtest.h>

#include "core/Config.hpp"

using namespace riser::core;

namespace {

const char* SAMPLE = R"(particles:
  diameter: 1 um
  density: 1600
  drag: {model: stokes}
  heights: [0.1, 0.5 m]
run:
  seed: 7
)";

}  // namespace

TEST(Config, ReadsQuantitiesInAnyUnitAsSI) {
  auto cfg = Config::fromString(SAMPLE, "sample.yaml");
  const Node p = cfg.root().child("particles");
  EXPECT_DOUBLE_EQ(p.quantity("diameter", "m", Range::positive()), 1e-6);
  EXPECT_DOUBLE_EQ(p.quantity("density", "kg/m^3", Range::positive()), 1600.0);
  EXPECT_DOUBLE_EQ(p.quantity("restitution", "", 0.6, Range::restitution()), 0.6);
  EXPECT_EQ(p.child("drag").choice("model", {"stokes", "di_felice"}, "di_felice"), "stokes");
  EXPECT_EQ(p.quantities("heights", "m", {}), (std::vector<double>{0.1, 0.5}));
  EXPECT_EQ(cfg.root().child("run").integer("seed", 1L), 7);
  EXPECT_NO_THROW(cfg.checkAllKeysUsed());
}

TEST(Config, ResolvedYamlHasDefaultsAndIsValidYaml) {
  auto cfg = Config::fromString(SAMPLE, "sample.yaml");
  const Node p = cfg.root().child("particles");
  p.quantity("diameter", "m");
  p.number("restitution", 0.6, Range::restitution(), "particle restitution");
  const std::string text = cfg.resolvedYaml();
  EXPECT_NE(text.find("diameter: 1e-06  # m"), std::string::npos) << text;
  EXPECT_NE(text.find("restitution: 0.6  # default"), std::string::npos) << text;
  // The resolved text parses again and gives the same values.
  auto again = Config::fromString(text, "resolved");
  EXPECT_DOUBLE_EQ(again.root().child("particles").quantity("diameter", "m"), 1e-6);
  EXPECT_NE(cfg.reference().find("| `particles.restitution` | – | `0.6` | (0, 1] | particle restitution |"),
            std::string::npos) << cfg.reference();
}

TEST(Config, SetOverridesAnyKeyAndCreatesSections) {
  auto cfg = Config::fromString(SAMPLE, "sample.yaml");
  cfg.set("particles.diameter=2 um");
  cfg.set("cohesion.hamaker=1e-18");
  EXPECT_DOUBLE_EQ(cfg.root().child("particles").quantity("diameter", "m"), 2e-6);
  EXPECT_DOUBLE_EQ(cfg.root().child("cohesion").quantity("hamaker", "J"), 1e-18);
  EXPECT_EQ(cfg.root().child("particles").location("diameter"), "--set particles.diameter");
}

TEST(Config, LocationsAreOneBasedLineColumn) {
  auto cfg = Config::fromString(SAMPLE, "sample.yaml");
  EXPECT_EQ(cfg.root().child("particles").location("density"), "sample.yaml:3:3");
  EXPECT_EQ(cfg.root().child("run").location("seed"), "sample.yaml:7:3");
}

TEST(Config, EmptyDocumentGivesDefaults) {
  auto cfg = Config::fromString("", "empty.yaml");
  EXPECT_DOUBLE_EQ(cfg.root().child("gas").quantity("density", "kg/m^3", 1.2), 1.2);
  EXPECT_NO_THROW(cfg.checkAllKeysUsed());
}

TEST(Config, FlagsAndText) {
  auto cfg = Config::fromString("a: {on: yes, off: false, name: hello}\n");
  const Node a = cfg.root().child("a");
  EXPECT_TRUE(a.flag("on", false));
  EXPECT_FALSE(a.flag("off", true));
  EXPECT_EQ(a.text("name", ""), "hello");
  EXPECT_TRUE(cfg.root().isMap("a"));
  EXPECT_EQ(a.keys(), (std::vector<std::string>{"on", "off", "name"}));
}
