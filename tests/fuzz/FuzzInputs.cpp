#include "FuzzInputs.hpp"

#include <stdexcept>
#include <utility>

#include "app/Case.hpp"
#include "app/CaseEstimates.hpp"
#include "core/Config.hpp"
#include "core/Units.hpp"

namespace riser::fuzz {

ConfigInput splitConfigInput(std::string_view data) {
  constexpr std::string_view MARKER = "#--set\n";
  ConfigInput in;
  const std::size_t at = data.rfind(MARKER, 0) == 0 ? 0 : data.find("\n" + std::string(MARKER));
  if (at == std::string_view::npos) {
    in.yaml = std::string(data);
    return in;
  }
  const std::size_t start = at == 0 ? MARKER.size() : at + 1 + MARKER.size();
  in.yaml = std::string(data.substr(0, at));
  std::string_view rest = data.substr(start);
  while (!rest.empty()) {
    const std::size_t end = rest.find('\n');
    const std::string_view line = rest.substr(0, end);
    if (!line.empty()) in.overrides.emplace_back(line);
    rest = end == std::string_view::npos ? std::string_view() : rest.substr(end + 1);
  }
  return in;
}

void loadConfig(std::string_view data) {
  const ConfigInput in = splitConfigInput(data);
  try {
    core::Config config = core::Config::fromString(in.yaml, "fuzz.yaml");
    for (const std::string& o : in.overrides) config.set(o);
    const app::Case c = app::Case::fromConfig(std::move(config), "fuzz.yaml");
    static_cast<void>(c.config.resolvedYaml());
    static_cast<void>(c.config.reference());
    static_cast<void>(app::CaseEstimates::of(c).lines());
  } catch (const core::ConfigError&) {
    // The documented answer to a bad configuration.
  }
}

void parseUnits(std::string_view data) {
  try {
    static_cast<void>(core::parseQuantity(data).dimension.str());
  } catch (const std::invalid_argument&) {
    // The documented answer to text that is not a quantity.
  }
  try {
    static_cast<void>(core::parseUnit(data).dimension.str());
  } catch (const std::invalid_argument&) {
  }
}

}  // namespace riser::fuzz
