// gas_cavity_tool RE N OUT.csv [scheme]: lid-driven cavity to steady state, deviations from Ghia et al. (1982).
#include <cstdio>
#include <cstdlib>
#include <string>

#include "Cavity.hpp"

int main(int argc, char** argv) {
  using namespace riser::gas;
  using namespace riser::gas::test;
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s RE N OUT.csv [upwind|central|van_leer]\n", argv[0]);
    return 2;
  }
  const int re = std::atoi(argv[1]), n = std::atoi(argv[2]);
  const std::string scheme_name = argc > 4 ? argv[4] : "van_leer";
  const Convection scheme = scheme_name == "upwind" ? Convection::Upwind
                            : scheme_name == "central" ? Convection::Central
                                                       : Convection::VanLeer;
  const CavityResult r = runCavity(re, n, scheme, 0.02, 20000);
  const Profile gu = readGhia(RISER_TEST_DATA "/ghia1982_u_vertical_centreline.csv", re);
  const Profile gv = readGhia(RISER_TEST_DATA "/ghia1982_v_horizontal_centreline.csv", re);
  std::printf("Re=%d N=%d %s: max|u-Ghia| = %.4f, max|v-Ghia| = %.4f, steps %d, %.1f s\n", re, n, scheme_name.c_str(),
              maxDeviation(r.u_vertical, gu), maxDeviation(r.v_horizontal, gv), r.steps, r.seconds);
  writeProfiles(argv[3], r);
  return 0;
}
