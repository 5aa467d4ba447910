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
        // Issue #22: an obstacle's centre is required (the reference said optional), and the
        // inlet takes either a velocity or the gas's.
        Bad{{"geometry.obstacles=[{shape: circle, diameter: 2 mm}]"},
            {"geometry.obstacles.0.centre", "required key is missing"}},
        Bad{{"particles.inlet.with_gas_velocity=true"},
            {"particles.inlet.velocity", "either velocity or with_gas_velocity"}}),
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
