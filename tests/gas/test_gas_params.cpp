// GasParams::fromYaml: units, defaults, validation.
#include <gtest/gtest.h>

#include "core/Config.hpp"
#include "gas/GasParams.hpp"

namespace riser::gas {
namespace {

TEST(GasParams, DefaultsMatchTheSeed) {
  const core::Config cfg = core::Config::fromString("gas: {}\n");
  const GasParams p = GasParams::fromYaml(cfg.root().child("gas"));
  EXPECT_DOUBLE_EQ(p.density, 1.2);
  EXPECT_DOUBLE_EQ(p.viscosity, 1.5e-5);
  EXPECT_DOUBLE_EQ(p.time_step, 1e-5);
  EXPECT_DOUBLE_EQ(p.gravity, 9.80665);
  EXPECT_EQ(p.subgrid_model, "deardorff");
  EXPECT_DOUBLE_EQ(p.c_t, 0.1);
  EXPECT_EQ(p.solver.pressure_solver, "auto");
  EXPECT_EQ(p.solver.convection, Convection::VanLeer);
  EXPECT_DOUBLE_EQ(p.body_force_x, 0.0);
}

TEST(GasParams, ReadsUnitsAndNestedSections) {
  const core::Config cfg = core::Config::fromString(
      "gas:\n  density: 1.0 kg/m^3\n  viscosity: 1.8e-5 Pa s\n  time_step: 20 us\n  body_force: [3, 0]\n"
      "  subgrid: {model: none}\n  solver: {max_iterations: 7, tolerance: 1e-8, pressure_solver: eigen, convection: "
      "central}\n  initial: {velocity_y: 0.4 m/s}\n");
  const GasParams p = GasParams::fromYaml(cfg.root().child("gas"));
  EXPECT_DOUBLE_EQ(p.time_step, 2e-5);
  EXPECT_DOUBLE_EQ(p.viscosity, 1.8e-5);
  EXPECT_EQ(p.subgrid_model, "none");
  EXPECT_EQ(p.solver.max_iterations, 7);
  EXPECT_EQ(p.solver.pressure_solver, "eigen");
  EXPECT_EQ(p.solver.convection, Convection::Central);
  EXPECT_DOUBLE_EQ(p.initial.velocity_y, 0.4);
  EXPECT_DOUBLE_EQ(p.body_force_x, 3.0);
  cfg.checkAllKeysUsed();
}

TEST(GasParams, RejectsUnknownModelsAndBadValues) {
  const auto read = [](const std::string& text) {
    const core::Config cfg = core::Config::fromString(text);
    return GasParams::fromYaml(cfg.root().child("gas"));
  };
  EXPECT_THROW(read("gas: {subgrid: {model: smagorinsky}}\n"), core::ConfigError);
  EXPECT_THROW(read("gas: {solver: {pressure_solver: sor}}\n"), core::ConfigError);
  EXPECT_THROW(read("gas: {density: -1}\n"), core::ConfigError);
  EXPECT_THROW(read("gas: {time_step: 1 m}\n"), core::ConfigError);
  EXPECT_THROW(read("gas: {body_force: [1, 2, 3]}\n"), core::ConfigError);
}

}  // namespace
}  // namespace riser::gas
