#include "core/Units.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace riser::core {
namespace {

// Named units: SI factor and dimension (M, L, T, Theta).
const std::unordered_map<std::string_view, Quantity>& unitTable() {
  static const std::unordered_map<std::string_view, Quantity> table = {
      {"m", {1.0, {{0, 1, 0, 0}}}},     {"g", {1e-3, {{1, 0, 0, 0}}}},
      {"s", {1.0, {{0, 0, 1, 0}}}},     {"K", {1.0, {{0, 0, 0, 1}}}},
      {"N", {1.0, {{1, 1, -2, 0}}}},    {"Pa", {1.0, {{1, -1, -2, 0}}}},
      {"J", {1.0, {{1, 2, -2, 0}}}},    {"W", {1.0, {{1, 2, -3, 0}}}},
      {"Hz", {1.0, {{0, 0, -1, 0}}}},   {"min", {60.0, {{0, 0, 1, 0}}}},
      {"h", {3600.0, {{0, 0, 1, 0}}}},  {"L", {1e-3, {{0, 3, 0, 0}}}},
      {"bar", {1e5, {{1, -1, -2, 0}}}}, {"eV", {1.602176634e-19, {{1, 2, -2, 0}}}},
  };
  return table;
}

// SI prefixes that may stand before a named unit ("um", "kPa", "ms"); "u" is micro.
double prefixFactor(char p) {
  switch (p) {
    case 'p': return 1e-12;
    case 'n': return 1e-9;
    case 'u': return 1e-6;
    case 'm': return 1e-3;
    case 'c': return 1e-2;
    case 'k': return 1e3;
    case 'M': return 1e6;
    case 'G': return 1e9;
    default: return 0.0;
  }
}

Quantity namedUnit(std::string_view name) {
  const auto& table = unitTable();
  if (auto it = table.find(name); it != table.end()) return it->second;
  if (name == "1") return {1.0, {}};
  if (name.size() > 1) {
    const double f = prefixFactor(name.front());
    if (f != 0.0) {
      if (auto it = table.find(name.substr(1)); it != table.end()) {
        return {f * it->second.value, it->second.dimension};
      }
    }
  }
  throw std::invalid_argument("unknown unit '" + std::string(name) + "'");
}

constexpr int MAX_EXPONENT = 12;

// One factor "name[^exp]" raised to sign * exp.
void multiplyFactor(Quantity& q, std::string_view token, int sign) {
  int exponent = 1;
  if (auto caret = token.find('^'); caret != std::string_view::npos) {
    const auto digits = token.substr(caret + 1);
    auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), exponent);
    if (ec != std::errc() || ptr != digits.data() + digits.size()) {
      throw std::invalid_argument("bad exponent in unit '" + std::string(token) + "'");
    }
    // No physical unit needs more; the bound keeps the dimension sums far from int overflow.
    if (exponent < -MAX_EXPONENT || exponent > MAX_EXPONENT) {
      throw std::invalid_argument("exponent of '" + std::string(token) + "' is beyond +-" +
                                  std::to_string(MAX_EXPONENT));
    }
    token = token.substr(0, caret);
  }
  const Quantity base = namedUnit(token);
  const int e = sign * exponent;
  q.value *= std::pow(base.value, e);
  for (int k = 0; k < 4; ++k) q.dimension.exponent[k] += e * base.dimension.exponent[k];
}

}  // namespace

std::string Dimension::str() const {
  static constexpr std::array<const char*, 4> names = {"kg", "m", "s", "K"};
  std::string out;
  for (int k = 0; k < 4; ++k) {
    if (exponent[k] == 0) continue;
    if (!out.empty()) out += ' ';
    out += names[k];
    if (exponent[k] != 1) {
      out += '^';
      out += std::to_string(exponent[k]);
    }
  }
  return out.empty() ? "1" : out;
}

Quantity parseUnit(std::string_view unit) {
  // Grammar: factors separated by blanks or '*'; every factor after the first '/' divides,
  // so "kg/m^2/s" and "kg/m^2 s" both mean kg m^-2 s^-1, while "Pa s" multiplies.
  Quantity q{1.0, {}};
  int sign = 1;
  std::size_t i = 0;
  while (i < unit.size()) {
    const char c = unit[i];
    if (c == ' ' || c == '*' || c == '.') { ++i; continue; }
    if (c == '/') { sign = -1; ++i; continue; }
    std::size_t j = i;
    while (j < unit.size() && unit[j] != ' ' && unit[j] != '*' && unit[j] != '/') ++j;
    multiplyFactor(q, unit.substr(i, j - i), sign);
    i = j;
  }
  return q;
}

Quantity parseQuantity(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
  double number = 0.0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), number);
  if (ec != std::errc()) throw std::invalid_argument("'" + std::string(text) + "' is not a number");
  const std::string_view rest(ptr, static_cast<std::size_t>(text.data() + text.size() - ptr));
  Quantity unit = rest.find_first_not_of(' ') == std::string_view::npos ? Quantity{1.0, {}} : parseUnit(rest);
  return {number * unit.value, unit.dimension};
}

}  // namespace riser::core
