// Developer helper: runs one verification case from a YAML file with --set overrides.
#include <cstdio>
#include <string>

#include "core/Config.hpp"
#include "dsmc/Verification.hpp"
#include "test_util.hpp"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: dsmc_verify NAME FILE [key=value ...]\n");
    return 2;
  }
  auto cfg = riser::core::Config::fromFile(argv[2]);
  for (int k = 3; k < argc; ++k) cfg.set(argv[k]);
  const auto r = riser::dsmc::verification::runVerification(argv[1], cfg);
  std::printf("%s: measured %.6g theory %.6g error %.4g tol %.4g %s\n  %s\n", r.name.c_str(), r.measured, r.theory,
              r.error, r.tolerance, r.passed ? "PASS" : "FAIL", r.description.c_str());
  for (const auto& row : r.series) std::printf("series %.8g %.8g %.8g\n", row[0], row[1], row[2]);
  return r.passed ? 0 : 1;
}
