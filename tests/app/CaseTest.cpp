// The full riser schema: every shipped input validates, and malformed inputs name the
// key, the line and what is allowed.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/Case.hpp"
#include "app/CaseEstimates.hpp"

using namespace riser;
namespace fs = std::filesystem;

namespace {

const std::string TINY = std::string(RISER_TEST_DATA) + "/tiny_riser.yaml";

std::string loadError(const std::vector<std::string>& overrides, const std::string& path = TINY) {
  try {
    app::Case::load(path, overrides);
  } catch (const core::ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Case, EveryShippedInputValidates) {
  int n = 0;
  // (inputs/verification/ holds `riser verify` cases, tested with the verification library.)
  for (const auto& dir : {fs::path(RISER_SOURCE_DIR) / "inputs"}) {
    for (const auto& entry : fs::directory_iterator(dir)) {
      const std::string name = entry.path().filename().string();
      if (entry.path().extension() != ".yaml" || name.rfind("sweep_", 0) == 0) continue;
      EXPECT_NO_THROW(app::Case::load(entry.path().string(), {})) << name;
      ++n;
    }
  }
  EXPECT_GE(n, 3);
}

struct Bad {
  std::vector<std::string> set;
  std::vector<std::string> expected;
};

class MalformedCase : public ::testing::TestWithParam<Bad> {};

TEST_P(MalformedCase, NamesKeyAndAllowed) {
  const std::string msg = loadError(GetParam().set);
  ASSERT_FALSE(msg.empty());
  for (const auto& s : GetParam().expected) EXPECT_NE(msg.find(s), std::string::npos) << msg << "\nmissing: " << s;
}

INSTANTIATE_TEST_SUITE_P(
    Riser, MalformedCase,
    ::testing::Values(
        Bad{{"particles.restitution=1.5"}, {"--set particles.restitution", "(0, 1]"}},
        Bad{{"particles.wall_restitution=0"}, {"particles.wall_restitution", "(0, 1]"}},
        Bad{{"particles.diameter=-1 um"}, {"particles.diameter", "> 0"}},
        Bad{{"particles.time_step=3e-5"}, {"particles.time_step", "whole multiple"}},
        Bad{{"particles.inlet.number_flux=1e6"},
            {"particles.inlet.number_flux", "either mass_flux or number_flux"}},
        Bad{{"particles.drag.model=schiller"},
            {"particles.drag.model", "unknown name 'schiller'", "di_felice"}},
        Bad{{"collision.model=lbm"}, {"collision.model", "unknown name 'lbm'", "dsmc"}},
        Bad{{"agglomeration.model=glue"}, {"agglomeration.model", "unknown name 'glue'", "iwadate_horio"}},
        Bad{{"gas.model=potential"}, {"gas.model", "unknown name 'potential'", "kfix"}},
        Bad{{"gas.subgrid.c_t=-0.1"}, {"gas.subgrid.c_t"}},
        Bad{{"geometry.nx=2"}, {"geometry.nx", "[3, 100000]"}},
        Bad{{"cohesion.hamaker=1e-19 m"}, {"cohesion.hamaker", "expected J"}},
        Bad{{"run.sample_interval=1e-5"}, {"run.sample_interval"}},
        Bad{{"run.end_time=-1"}, {"run.end_time", "> 0"}},
        Bad{{"particles.densty=1600"}, {"--set particles.densty", "did you mean 'density'"}},
        // Issue 18, item 12: removed, it did not conserve momentum (docs/dsmc.md).
        Bad{{"gas.coupling=implicit"},
            {"gas.coupling", "implicit was removed", "conserve momentum", "explicit"}},
        Bad{{"gas.coupling=semi"}, {"gas.coupling", "unknown coupling 'semi'", "valid: explicit"}},
        // Issue #19: what still works in the x-y plane only is refused in a deeper slab.
        Bad{{"geometry.depth=6 um", "particles.cohesive_force=true"}, {"particles.cohesive_force", "geometry.depth"}},
        Bad{{"geometry.depth=6 um", "agglomeration.tracking.move_as_one_body=true"},
            {"agglomeration.tracking.move_as_one_body", "x-y plane"}},
        Bad{{"geometry.depth=6 um"}, {"agglomeration.tracking.break_separation", "set it to 0"}},
        Bad{{"collision.subcells=[2, 2, 3]"}, {"collision.subcells", "one layer"}},
        Bad{{"collision.subcells=[2, 2, 3, 1]"}, {"collision.subcells", "[sx, sy, sz]"}},
        Bad{{"boundaries.front_back.type=open"}, {"boundaries.front_back.type", "wall, periodic"}},
        // Issue #24: an output interval longer than the run (tiny_riser: 20 ms) writes nothing.
        Bad{{"run.sample_interval=30 ms"},
            {"--set run.sample_interval", "longer than run.end_time (0.02 s)", "no field frame",
             "<= run.end_time"}},
        Bad{{"run.series_interval=25 ms", "run.sample_interval=25 ms"},
            {"run.series_interval", "longer than run.end_time", "no time-series sample"}},
        Bad{{"run.parcel_snapshot_interval=1 s"},
            {"run.parcel_snapshot_interval", "no parcel snapshot", "(0: none)"}},
        // ... and one that is not a whole number of gas steps would be rounded silently.
        Bad{{"run.sample_interval=2.56 ms"},
            {"run.sample_interval", "whole multiple of gas.time_step (0.0001 s)", "nearest: 0.0026 s"}},
        Bad{{"run.end_time=20.05 ms"}, {"run.end_time", "whole multiple of gas.time_step"}},
        // Gas velocities beyond the incompressible model (Mach 0.3) or the step (CFL 0.7).
        Bad{{"boundaries.bottom.gas_velocity=1e9 m/s"},
            {"--set boundaries.bottom.gas_velocity", "Mach 2.91e+06", "up to Mach 0.3", "|u| <= 103 m/s",
             "c = sqrt(gamma R T / M) = 343.2 m/s", "gas.temperature = 293.15 K"}},
        Bad{{"boundaries.bottom.gas_velocity=20 m/s"},
            {"boundaries.bottom.gas_velocity", "gas Courant number", "= 1 (0.0001 s, 0.002 m cells)",
             "converges up to 0.7", "|u| <= 14 m/s"}},
        Bad{{"boundaries.left.velocity=200 m/s"}, {"boundaries.left.velocity", "Mach 0.583"}},
        Bad{{"gas.temperature=1 K", "boundaries.bottom.gas_velocity=10 m/s"},
            {"boundaries.bottom.gas_velocity", "Mach 0.499", "T = gas.temperature = 1 K"}},
        Bad{{"gas.initial.velocity_x=10 m/s"}, {"gas.initial.velocity_x", "Courant number", "0.001 m cells"}},
        // Parcels that would cross more than a cell per particle step.
        Bad{{"particles.inlet.velocity=50 m/s"},
            {"particles.inlet.velocity", "1.25 cells per particles.time_step", "|u| <= 40 m/s"}},
        Bad{{"particles.initial.velocity=[0, 50]"},
            {"particles.initial.velocity", "cells per particles.time_step"}},
        Bad{{"particles.initial.granular_temperature=1000"},
            {"particles.initial.granular_temperature", "cells per particles.time_step"}},
        // Parcel counts beyond memory (and a 1e300 s run beyond the step counter).
        Bad{{"particles.inlet.mass_flux=1e20"},
            {"particles.inlet.mass_flux", "parcels per particle step", "<= 1e+09"}},
        Bad{{"particles.initial.solids_fraction=0.5", "geometry.depth=1 mm", "agglomeration.tracking.break_separation=0"},
            {"particles.initial.solids_fraction", "parcels; allowed: <= 1e+09"}},
        Bad{{"run.end_time=1e300"}, {"run.end_time", "gas steps", "<= 2^53"}},
        // A profile above the domain.
        Bad{{"postproc.profile_heights=[0.01, 0.05]"},
            {"postproc.profile_heights", "0.05 m is above the domain (geometry.height = 0.04 m)"}},
        Bad{{"geometry.nx=100000", "geometry.ny=100000"}, {"geometry.ny", "10000000000 cells"}},
        // Issue #22: an obstacle's centre is required (the reference said optional), and the
        // inlet takes either a velocity or the gas's.
        Bad{{"geometry.obstacles=[{shape: circle, diameter: 2 mm}]"},
            {"geometry.obstacles.0.centre", "required key is missing"}},
        Bad{{"particles.inlet.with_gas_velocity=true"},
            {"particles.inlet.velocity", "either velocity or with_gas_velocity"}},
        // A parabolic inlet: the limits apply to its peak (1.5 x the mean: 14 m/s is CFL 0.7
        // uniform, 1.05 parabolic), and particles cannot take one gas velocity from it.
        Bad{{"boundaries.bottom.profile=parabolic", "boundaries.bottom.gas_velocity=14 m/s"},
            {"boundaries.bottom.gas_velocity", "21 m/s gives a gas Courant number"}},
        Bad{{"boundaries.bottom.profile=parabolic", "particles.inlet.velocity=", "particles.inlet.with_gas_velocity=true"},
            {"particles.inlet.with_gas_velocity", "uniform inlet only"}}),
    [](const auto& info) {  // test name from the override: "particles_restitution_1_5"
      std::string name;
      for (char ch : info.param.set.front()) name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
      return name + "_" + std::to_string(info.index);
    });

TEST(Case, ExplicitCouplingIsStillAccepted) { EXPECT_EQ(loadError({"gas.coupling=explicit"}), ""); }

// A slab deeper than one particle is a valid DSMC case once the planar-only models are off.
TEST(Case, DeepSlabWithPeriodicFacesIsAccepted) {
  EXPECT_EQ(loadError({"geometry.depth=6 um", "agglomeration.tracking.break_separation=0",
                       "boundaries.front_back.type=periodic"}),
            "");
}

// Issue #24: the limits reject only what is beyond them (CFL 0.695 and 0.35 cells per step).
TEST(Case, VelocitiesInsideTheLimitsAreAccepted) {
  EXPECT_EQ(loadError({"boundaries.bottom.gas_velocity=13.9 m/s", "particles.inlet.velocity=13.9 m/s"}), "");
  EXPECT_EQ(loadError({"run.sample_interval=20 ms", "run.parcel_snapshot_interval=20 ms"}), "");
  // The final checkpoint is written whatever the interval: a longer one loses nothing.
  EXPECT_EQ(loadError({"run.checkpoint_interval=1 s"}), "");
}

// A run that marches to a steady state (cylinder_wake_re40: CFL 1.5) accepts non-converged
// steps, so the Courant bound is not its limit; the Mach bound still is.
TEST(Case, SteadyMarchingIsNotHeldToTheCourantBound) {
  EXPECT_EQ(loadError({"boundaries.bottom.gas_velocity=20 m/s", "gas.solver.max_nonconverged_fraction=1"}), "");
  EXPECT_NE(loadError({"boundaries.bottom.gas_velocity=200 m/s", "gas.solver.max_nonconverged_fraction=1"})
                .find("Mach"),
            std::string::npos);
}

TEST(Case, ErrorsInTheFileCarryTheLine) {
  const fs::path p = fs::temp_directory_path() / "riser_bad_case.yaml";
  {
    std::ofstream out(p);
    out << "geometry: {width: 10 mm, height: 40 mm, nx: 10, ny: 20}\n"
           "boundaries: {bottom: {gas_velocity: 1 m/s}}\n"
           "particles:\n"
           "  diameter: 1 um\n"
           "  restitution: 1.2\n";
  }
  const std::string msg = loadError({}, p.string());
  EXPECT_NE(msg.find(p.string() + ":5:3: particles.restitution"), std::string::npos) << msg;
}

// Derived quantities (CaseEstimates) against hand computations (docs/seed-errata.md #1).
TEST(CaseEstimates, BaseCaseInletAndEstimates) {
  auto c = app::Case::load(std::string(RISER_SOURCE_DIR) + "/inputs/base_case.yaml", {});
  const auto d = app::CaseEstimates::of(c);
  const double m = 1600.0 * M_PI / 6.0 * 1e-18;
  EXPECT_NEAR(d.particle_mass, m, 1e-12 * m);
  EXPECT_NEAR(d.real_rate, 0.245 * 0.05 * 1e-6 / m, 1e-9 * d.real_rate);  // 1.462e7 1/s
  EXPECT_NEAR(d.parcel_rate, d.real_rate / 100.0, 1e-9 * d.parcel_rate);
  EXPECT_NEAR(d.relaxation_time, 1600.0 * 1e-12 / (18 * 1.5e-5), 1e-15);
  // Stokes settling 5.81e-5 m/s; Di Felice's C_D at Re ~ 5e-6 is within a few % of 24/Re.
  EXPECT_NEAR(d.terminal_velocity, (1600.0 - 1.2) * 1e-12 * 9.80665 / (18 * 1.5e-5), 0.05 * 5.8e-5);
  EXPECT_NEAR(d.solids_fraction, 0.245 / (1600.0 * (0.46 - d.terminal_velocity)), 1e-12);
  EXPECT_NEAR(d.critical_velocity_eq14, 0.0521, 5e-5);
  EXPECT_NEAR(d.parcels_per_cell, 53.0, 0.5);
}

// Issue #18 item 7: Ag is seed 004's, v_crit of Eq. (2) in Eq. (16); the Eq. (14) variant is
// reported under its own name. W of the van der Waals law (seed 000 Eq. 11, force held at
// s_cut below it) in closed form: W = A d/24 (1/s_cut - 1/x_max) = 1.0406e-17 J at Table 1, so
// v_crit^2 = 2 W (1 - e^2)/((m/2) e^2) = 0.08833 m^2/s^2 (v_crit = 0.2972 m/s); Eq. (14) gives
// 0.0521 m/s, a factor (0.2972/0.0521)^2 = 32.5 below in Ag. Tolerance: the code integrates W
// by quadrature to 1e-10 relative; 1e-8 covers it.
TEST(CaseEstimates, AgglomerateNumberIsSeed004s) {
  auto c = app::Case::load(std::string(RISER_SOURCE_DIR) + "/inputs/base_case.yaml", {});
  const auto d = app::CaseEstimates::of(c);
  const double m = 1600.0 * M_PI / 6.0 * 1e-18, e = 0.6;
  const double w = 1e-19 * 1e-6 / 24.0 * (1.0 / 4e-10 - 1.0 / 4e-7);
  const double vcrit2 = 2.0 * w * (1.0 - e * e) / (0.5 * m * e * e);  // seed 004 Eq. (2)
  const double ut2 = d.terminal_velocity * d.terminal_velocity;
  EXPECT_NEAR(d.agglomerate_number, vcrit2 / (3.0 * ut2), 1e-8 * d.agglomerate_number);  // seed 004 Eq. (16)
  const double v14 = d.critical_velocity_eq14;
  EXPECT_NEAR(d.agglomerate_number_eq14, v14 * v14 / (3.0 * ut2), 1e-12 * d.agglomerate_number_eq14);
  EXPECT_NEAR(d.agglomerate_number / d.agglomerate_number_eq14, 32.54, 0.01);
  bool labelled = false;
  for (const auto& line : d.lines()) {
    if (line.name == "agglomerate_number_riser") {
      EXPECT_EQ(line.value, d.agglomerate_number);
    }
    if (line.name == "agglomerate_number_riser_eq14") {
      labelled = true;
      EXPECT_EQ(line.value, d.agglomerate_number_eq14);
      EXPECT_NE(line.meaning.find("Eq. (14)"), std::string::npos) << line.meaning;
    }
  }
  EXPECT_TRUE(labelled);
}
