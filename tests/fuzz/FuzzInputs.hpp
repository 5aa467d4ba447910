#pragma once
/// \file What the fuzz targets do with one input (tests/fuzz/README.md), shared with the test
/// that replays the committed reproducers and corpus in every build (FuzzRegressionTest.cpp).
///
/// Each function answers bad input the documented way, by an exception it catches here:
/// core::ConfigError from the configuration, std::invalid_argument from the unit parser.
/// Anything else escapes, and is a finding: an uncaught exception, a crash, or a sanitizer
/// report.

#include <string>
#include <string_view>
#include <vector>

namespace riser::fuzz {

/// An input of the configuration target: YAML text, then optionally the line "#--set" and one
/// `--set` assignment per line after it. The marker is a YAML comment, so every input of this
/// target is also a valid file for `riser config`.
struct ConfigInput {
  std::string yaml;
  std::vector<std::string> overrides;
};

ConfigInput splitConfigInput(std::string_view data);

/// What `riser config` does with a file and its --set options: parse, apply the overrides,
/// validate the whole case, and print the resolved configuration, the reference and the
/// derived quantities.
void loadConfig(std::string_view data);

/// Parses `data` as a quantity ("46 cm/s") and as a unit ("kg/m^2/s").
void parseUnits(std::string_view data);

}  // namespace riser::fuzz
