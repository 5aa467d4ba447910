#pragma once
/// \file Validated YAML configuration with line-numbered errors.
///
/// A Config owns the parsed document. Modules read their own section through Node
/// accessors that name the key, its SI unit, its default and its allowed range; every
/// read is recorded, so that afterwards
///   - checkAllKeysUsed() reports any key nobody asked for (a typo) with its line, column
///     and the closest valid names, and
///   - resolvedYaml() prints the whole configuration as the run will use it, defaults
///     included, and reference() documents every key that was read.
/// Errors are ConfigError with the message "FILE:LINE:COL: key.path: what is wrong".

#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace riser::core {

/// Bad input: the message names the file, line, column and key.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The one message for a name that is not among `allowed` (a model, an option, a case):
/// "unknown name 'x'; allowed: a, b".
std::string unknownName(std::string_view name, const std::vector<std::string>& allowed);

/// Allowed interval of a numeric key.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;  ///< true: min itself is not allowed
  bool max_open = false;
  bool contains(double v) const;
  std::string describe() const;  ///< e.g. "(0, 1]", "any"

  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range nonNegative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static Range atLeast(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, false}; }
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  /// (0, 1]: restitution coefficients.
  static Range restitution() { return {0.0, 1.0, true, false}; }
};

class Node;

/// The parsed document, its command-line overrides, and the record of what was read.
class Config {
 public:
  /// Reads and parses a YAML file; a syntax error is a ConfigError with line and column.
  static Config fromFile(const std::string& path);
  /// Parses YAML text; `source` names it in messages.
  static Config fromString(const std::string& text, const std::string& source = "<input>");

  /// Applies "path.to.key=value" (the value is parsed as YAML). Throws ConfigError on a
  /// malformed assignment. The key is validated like any other when it is read.
  void set(std::string_view assignment);

  /// The top-level section.
  Node root() const;

  /// Throws ConfigError for the first key in the document that no accessor read.
  void checkAllKeysUsed() const;

  /// Every key that was read, with its value as used (SI), as a YAML document.
  std::string resolvedYaml() const;

  /// A Markdown table of every key that was read: key, unit, default, allowed, meaning.
  std::string reference() const;

  /// The original text (for provenance in the output).
  const std::string& sourceText() const;
  const std::string& sourceName() const;

  struct State;  ///< shared with every Node; defined in Config.cpp

 private:
  explicit Config(std::shared_ptr<State> state);
  std::shared_ptr<State> m_state;
};

/// A map section of the configuration (possibly absent, in which case defaults apply).
/// Cheap to copy. Every accessor records the key as read.
class Node {
 public:
  /// Required quantity in SI `unit` ("m", "kg/m^3", "Pa s"); input may carry any
  /// unit of the same dimension ("1 um"); a bare number is taken as SI.
  double quantity(std::string_view key, std::string_view unit, Range range = {},
                  std::string_view doc = {}) const;
  /// Quantity with a default.
  double quantity(std::string_view key, std::string_view unit, double def, Range range = {},
                  std::string_view doc = {}) const;
  /// Dimensionless number, required / with default.
  double number(std::string_view key, Range range = {}, std::string_view doc = {}) const;
  double number(std::string_view key, double def, Range range = {}, std::string_view doc = {}) const;
  /// Integer, required / with default.
  long integer(std::string_view key, Range range = {}, std::string_view doc = {}) const;
  long integer(std::string_view key, long def, Range range = {}, std::string_view doc = {}) const;
  bool flag(std::string_view key, bool def, std::string_view doc = {}) const;
  std::string text(std::string_view key, std::string_view def, std::string_view doc = {}) const;
  /// One of `allowed`; an unknown name is an error that lists the valid ones.
  std::string choice(std::string_view key, const std::vector<std::string>& allowed,
                     std::string_view def, std::string_view doc = {}) const;
  /// A list of dimensionless numbers (or a single number, read as a list of one).
  std::vector<double> numbers(std::string_view key, const std::vector<double>& def,
                              Range range = {}, std::string_view doc = {}) const;
  /// A list of quantities in SI `unit`.
  std::vector<double> quantities(std::string_view key, std::string_view unit,
                                 const std::vector<double>& def, Range range = {},
                                 std::string_view doc = {}) const;
  /// A required list of quantities: a missing key is an error, and the reference says "required".
  std::vector<double> requiredQuantities(std::string_view key, std::string_view unit, Range range = {},
                                         std::string_view doc = {}) const;

  /// A list of scalars as written (or a single scalar, read as a list of one), unparsed:
  /// for values that are passed on, such as the axes of a sweep.
  std::vector<std::string> scalars(std::string_view key, std::string_view doc = {}) const;

  /// The map items of a list of sections (`cases: [{a: 1}, {a: 2}]`), as nodes with the
  /// paths "cases.0", "cases.1", ...; absent means none.
  std::vector<Node> items(std::string_view key) const;

  /// A sub-section; absent means empty (all defaults). A non-map value is an error.
  Node child(std::string_view key) const;
  /// True when the key is present in the input.
  bool has(std::string_view key) const;
  /// True when the key is present and is a map (e.g. `hamaker: {lifshitz: ...}`).
  bool isMap(std::string_view key) const;
  /// Present keys of this section, in input order.
  std::vector<std::string> keys() const;
  /// Dotted path of this section ("" for the root).
  const std::string& path() const { return m_path; }
  /// "FILE:LINE:COL" of the key (or of this section when key is empty).
  std::string location(std::string_view key = {}) const;
  /// Throws ConfigError "LOCATION: path.key: message" (for checks across keys).
  [[noreturn]] void fail(std::string_view key, const std::string& message) const;

 private:
  friend class Config;
  Node(std::shared_ptr<Config::State> state, std::string path);
  double readNumeric(std::string_view key, std::string_view unit, std::optional<double> def,
                     Range range, std::string_view doc, bool integral) const;
  std::shared_ptr<Config::State> m_state;
  std::string m_path;
};

}  // namespace riser::core
