#include "core/Config.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/Units.hpp"

namespace riser::core {

// What one accessor read: enough to print the resolved configuration and the reference.
struct Record {
  std::string value;   // as used, YAML flow text, SI
  std::string unit;    // SI unit, "" when dimensionless or not numeric
  std::string def;     // default as text, "" when required
  std::string allowed;
  std::string doc;
};

struct Config::State {
  std::string source;        // file name for messages
  std::string text;          // original text
  YAML::Node doc;
  std::set<std::string> overridden;               // paths set from the command line
  std::map<std::string, Record> records;          // path -> what was read
  std::vector<std::string> order;                 // paths in the order first read
  std::set<std::string> sections;                 // section paths that were opened

  void record(const std::string& path, Record r) {
    if (records.emplace(path, r).second) order.push_back(path);
    else records[path] = std::move(r);
  }
  /// A required key read through an accessor with a default: no default in the reference.
  void markRequired(const std::string& path) { records[path].def.clear(); }
};

namespace {

// Paths are dotted ("particles.drag.model"); a key that itself contains dots (the axes of
// a sweep: "cohesion.hamaker") keeps them as ESCAPED_DOT inside a path.
constexpr char ESCAPED_DOT = '\x1f';

std::string join(const std::string& path, std::string_view key) {
  std::string k(key);
  std::replace(k.begin(), k.end(), '.', ESCAPED_DOT);
  return path.empty() ? k : path + "." + k;
}

/// The path as a user writes it.
std::string shown(std::string path) {
  std::replace(path.begin(), path.end(), ESCAPED_DOT, '.');
  return path;
}

std::string shownOrTop(const std::string& path) { return path.empty() ? "(top level)" : shown(path); }

std::vector<std::string> split(std::string_view path) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= path.size()) {
    const auto dot = path.find('.', start);
    out.push_back(shown(std::string(path.substr(start, dot == std::string_view::npos ? dot : dot - start))));
    if (dot == std::string_view::npos) break;
    start = dot + 1;
  }
  return out;
}

// The YAML node at a dotted path, or an undefined node. Never inserts.
YAML::Node lookup(const YAML::Node& root, const std::string& path) {
  if (path.empty()) return root;
  YAML::Node current = root;
  for (const auto& part : split(path)) {
    if (current.IsSequence() && !part.empty() && part.find_first_not_of("0123456789") == std::string::npos) {
      const std::size_t index = std::stoul(part);
      if (index >= current.size()) return YAML::Node(YAML::NodeType::Undefined);
      YAML::Node item = current[index];
      current.reset(item);
      continue;
    }
    if (!current.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node& const_current = current;
    YAML::Node next = const_current[part];
    if (!next.IsDefined()) return YAML::Node(YAML::NodeType::Undefined);
    current.reset(next);  // rebind; operator= would assign into the document
  }
  return current;
}

std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// Shortest text that reads back to the same double, in %g style ("3e+15", "0.46").
std::string formatNumber(double v) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general);
  return std::string(buffer, result.ptr);
}

std::string nodeKind(const YAML::Node& n) {
  if (n.IsMap()) return "a section (map)";
  if (n.IsSequence()) return "a list";
  if (n.IsNull()) return "nothing (null)";
  return "'" + n.Scalar() + "'";
}

// Limits of a document's shape. A configuration nests a few levels and holds a few hundred
// nodes; an alias may point back at its own anchor (`a: &x [*x]`, a cycle yaml-cpp builds) or
// fan out exponentially ("billion laughs"), so the walk below stops at these bounds.
constexpr int MAX_DEPTH = 32;
constexpr std::size_t MAX_NODES = 100000;

// Where a document came from, for the messages of checkShape: a file (positions from the
// marks) or a --set value (the option's path).
struct Origin {
  std::string source;  // file name, or "--set PATH"
  bool from_file = true;
  std::string at(const YAML::Mark& mark) const {
    return from_file ? fmt::format("{}:{}:{}", source, mark.line + 1, mark.column + 1) : source;
  }
};

void checkShape(const YAML::Node& n, const std::string& path, const Origin& origin, int depth,
                std::size_t& nodes);

// One map: every key a plain name, none given twice. yaml-cpp keeps both entries of a
// duplicated key and lookups return the first, so `nx: 20` then `nx: 30` would silently
// mean 20; duplicates are found here, once, at load.
void checkMap(const YAML::Node& map, const std::string& path, const Origin& origin, int depth,
              std::size_t& nodes) {
  std::map<std::string, YAML::Mark> seen;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const YAML::Node key = it->first;  // a copy: it-> returns a proxy that dies with the statement
    if (!key.IsScalar()) {
      throw ConfigError(fmt::format("{}: {}: a key must be a plain name, got {}", origin.at(key.Mark()),
                                    shownOrTop(path), nodeKind(key)));
    }
    const std::string full = join(path, key.Scalar());
    if (const auto [first, fresh] = seen.emplace(key.Scalar(), key.Mark()); !fresh) {
      throw ConfigError(fmt::format("{}: {}: duplicated key (first given at line {}); give each key once",
                                    origin.at(key.Mark()), shown(full), first->second.line + 1));
    }
    checkShape(it->second, full, origin, depth + 1, nodes);
  }
}

// The whole tree under `n`: map keys (checkMap), depth and size bounds.
void checkShape(const YAML::Node& n, const std::string& path, const Origin& origin, int depth,
                std::size_t& nodes) {
  if (depth > MAX_DEPTH) {
    throw ConfigError(fmt::format("{}: {}: nested deeper than {} levels (an alias that contains itself?)",
                                  origin.at(n.Mark()), shownOrTop(path), MAX_DEPTH));
  }
  if (++nodes > MAX_NODES) {
    throw ConfigError(fmt::format("{}: {}: the document expands to more than {} values (aliases of aliases?)",
                                  origin.at(n.Mark()), shownOrTop(path), MAX_NODES));
  }
  if (n.IsMap()) checkMap(n, path, origin, depth, nodes);
  if (!n.IsSequence()) return;
  std::size_t k = 0;
  for (const auto& item : n) checkShape(item, join(path, std::to_string(k++)), origin, depth + 1, nodes);
}

void checkShape(const YAML::Node& doc, const std::string& path, const Origin& origin) {
  std::size_t nodes = 0;
  checkShape(doc, path, origin, 0, nodes);
}

}  // namespace

// ---- Range ------------------------------------------------------------------------

bool Range::contains(double v) const {
  if (std::isnan(v)) return false;
  const bool above = min_open ? v > min : v >= min;
  const bool below = max_open ? v < max : v <= max;
  return above && below;
}

std::string Range::describe() const {
  const bool no_min = std::isinf(min), no_max = std::isinf(max);
  if (no_min && no_max) return "any";
  if (no_max) return fmt::format("{} {}", min_open ? ">" : ">=", formatNumber(min));
  if (no_min) return fmt::format("{} {}", max_open ? "<" : "<=", formatNumber(max));
  return fmt::format("{}{}, {}{}", min_open ? '(' : '[', formatNumber(min), formatNumber(max),
                     max_open ? ')' : ']');
}

// ---- Config -----------------------------------------------------------------------

Config::Config(std::shared_ptr<State> state) : m_state(std::move(state)) {}

Config Config::fromString(const std::string& text, const std::string& source) {
  auto state = std::make_shared<State>();
  state->source = source;
  state->text = text;
  try {
    state->doc = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(fmt::format("{}:{}:{}: YAML syntax error: {}", source, e.mark.line + 1,
                                  e.mark.column + 1, e.msg));
  }
  if (state->doc.IsNull()) state->doc = YAML::Node(YAML::NodeType::Map);
  if (!state->doc.IsMap()) {
    throw ConfigError(fmt::format("{}:1:1: the configuration must be a map of sections", source));
  }
  checkShape(state->doc, "", Origin{source});
  return Config(std::move(state));
}

Config Config::fromFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(fmt::format("{}: cannot open the configuration file", path));
  std::stringstream buffer;
  buffer << in.rdbuf();
  return fromString(buffer.str(), path);
}

void Config::set(std::string_view assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw ConfigError(fmt::format("--set {}: expected path.to.key=value", assignment));
  }
  const std::string path(assignment.substr(0, eq));
  const std::string value(assignment.substr(eq + 1));
  YAML::Node parsed;
  try {
    parsed = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    throw ConfigError(fmt::format("--set {}: cannot parse value '{}': {}", path, value, e.msg));
  }
  checkShape(parsed, path, Origin{"--set " + path, false});
  const auto parts = split(path);
  YAML::Node current = m_state->doc;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next = current[parts[i]];
    if (!next.IsDefined() || next.IsNull()) {
      current[parts[i]] = YAML::Node(YAML::NodeType::Map);
      next.reset(current[parts[i]]);
    } else if (!next.IsMap()) {
      throw ConfigError(fmt::format("--set {}: '{}' is not a section", path, parts[i]));
    }
    current.reset(next);  // rebind (operator= on YAML::Node assigns into the document)
  }
  current[parts.back()] = parsed;
  m_state->overridden.insert(path);
}

Node Config::root() const { return Node(m_state, ""); }

const std::string& Config::sourceText() const { return m_state->text; }
const std::string& Config::sourceName() const { return m_state->source; }

void Config::checkAllKeysUsed() const {
  const State& s = *m_state;
  // Valid names under a section: whatever the code asked for there.
  auto validUnder = [&](const std::string& parent) {
    std::set<std::string> names;
    auto add = [&](const std::string& full) {
      if (parent.empty() ? true : full.rfind(parent + ".", 0) == 0) {
        const std::string rest = parent.empty() ? full : full.substr(parent.size() + 1);
        names.insert(shown(rest.substr(0, rest.find('.'))));
      }
    };
    for (const auto& [p, r] : s.records) add(p);
    for (const auto& p : s.sections) if (!p.empty()) add(p);
    return names;
  };
  auto walk = [&](auto&& self, const YAML::Node& map, const std::string& path) -> void {
    for (auto it = map.begin(); it != map.end(); ++it) {
      const std::string key = it->first.as<std::string>();
      const std::string full = join(path, key);
      // A key set to nothing (`key:` or `--set key=`) is absent: its default applies.
      const bool known = s.records.count(full) > 0 || s.sections.count(full) > 0 || it->second.IsNull();
      if (known) {
        if (it->second.IsMap() && s.sections.count(full)) self(self, it->second, full);
        continue;
      }
      const auto valid = validUnder(path);
      std::vector<std::pair<std::size_t, std::string>> ranked;
      for (const auto& v : valid) ranked.emplace_back(editDistance(key, v), v);
      std::sort(ranked.begin(), ranked.end());
      std::string hint;
      if (!ranked.empty() && ranked.front().first <= std::max<std::size_t>(2, key.size() / 3)) {
        hint = fmt::format("; did you mean '{}'?", ranked.front().second);
      }
      std::vector<std::string> names(valid.begin(), valid.end());
      const std::string where = s.overridden.count(full)
                                    ? fmt::format("--set {}", shown(full))
                                    : fmt::format("{}:{}:{}", s.source, it->first.Mark().line + 1,
                                                  it->first.Mark().column + 1);
      throw ConfigError(fmt::format("{}: unknown key '{}'{} Valid keys{}: {}", where, shown(full), hint,
                                    path.empty() ? "" : " in '" + shown(path) + "'",
                                    names.empty() ? "(none)" : fmt::format("{}", fmt::join(names, ", "))));
    }
  };
  walk(walk, s.doc, "");
}

std::string Config::resolvedYaml() const {
  // Build an ordered tree of the recorded paths, then print it as block YAML.
  // Children as two parallel lists: a std::pair<std::string, Tree> member names Tree while it
  // is incomplete, which clang with libstdc++ 12 rejects (vector<Tree> is allowed, C++17).
  struct Tree {
    std::vector<std::string> names;
    std::vector<Tree> children;
    const Record* leaf = nullptr;
    Tree& at(const std::string& name) {
      for (std::size_t k = 0; k < names.size(); ++k)
        if (names[k] == name) return children[k];
      names.push_back(name);
      return children.emplace_back();
    }
  } root;
  for (const auto& path : m_state->order) {
    Tree* t = &root;
    for (const auto& part : split(path)) t = &t->at(part);
    t->leaf = &m_state->records.at(path);
  }
  std::string out;
  // A list of sections (Node::items: paths "key.0", "key.1", ...) is printed as a YAML
  // sequence, so that the resolved configuration reads back as the input did (a restart).
  const auto isList = [](const Tree& t) {
    return !t.leaf && !t.names.empty() && std::all_of(t.names.begin(), t.names.end(), [](const std::string& n) {
      return !n.empty() && std::all_of(n.begin(), n.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
    });
  };
  auto emit = [&](auto&& self, const Tree& t, int depth) -> void {
    for (std::size_t k = 0; k < t.names.size(); ++k) {
      const std::string& name = t.names[k];
      const Tree& child = t.children[k];
      out += std::string(2 * depth, ' ') + name + ":";
      if (isList(child)) {
        out += "\n";
        for (const auto& item : child.children) {
          const std::size_t start = out.size();
          self(self, item, depth + 2);
          // The item's first key carries the dash: "    key:" -> "  - key:" (same width).
          if (out.size() > start) out.replace(start, 2 * (depth + 2), std::string(2 * (depth + 1), ' ') + "- ");
        }
      } else if (child.leaf) {
        out += " " + child.leaf->value;
        std::string note = child.leaf->unit;
        if (child.leaf->def.empty() == false && child.leaf->def == child.leaf->value) {
          note += note.empty() ? "default" : ", default";
        }
        if (!note.empty()) out += "  # " + note;
        out += "\n";
      } else {
        out += "\n";
        self(self, child, depth + 1);
      }
    }
  };
  emit(emit, root, 0);
  return out;
}

std::string Config::reference() const {
  std::string out = "| key | unit | default | allowed | meaning |\n|---|---|---|---|---|\n";
  for (const auto& path : m_state->order) {
    const Record& r = m_state->records.at(path);
    out += fmt::format("| `{}` | {} | {} | {} | {} |\n", shown(path), r.unit.empty() ? "–" : r.unit,
                       r.def.empty() ? "required" : "`" + r.def + "`", r.allowed, r.doc);
  }
  return out;
}

// ---- Node -------------------------------------------------------------------------

Node::Node(std::shared_ptr<Config::State> state, std::string path)
    : m_state(std::move(state)), m_path(std::move(path)) {
  m_state->sections.insert(m_path);
}

std::string Node::location(std::string_view key) const {
  const std::string full = key.empty() ? m_path : join(m_path, key);
  if (m_state->overridden.count(full)) return "--set " + shown(full);
  // The mark of the key itself, found by looking it up in its parent map.
  YAML::Node parent = lookup(m_state->doc, m_path);
  if (!key.empty() && parent.IsMap()) {
    for (auto it = parent.begin(); it != parent.end(); ++it) {
      if (it->first.as<std::string>() == key) {
        return fmt::format("{}:{}:{}", m_state->source, it->first.Mark().line + 1,
                           it->first.Mark().column + 1);
      }
    }
  }
  const YAML::Node self = lookup(m_state->doc, m_path);
  if (self.IsDefined() && self.Mark().line >= 0) {
    return fmt::format("{}:{}:{}", m_state->source, self.Mark().line + 1, self.Mark().column + 1);
  }
  return m_state->source;
}

void Node::fail(std::string_view key, const std::string& message) const {
  const std::string full = key.empty() ? m_path : join(m_path, key);
  throw ConfigError(fmt::format("{}: {}: {}", location(key), shown(full), message));
}

bool Node::has(std::string_view key) const {
  const YAML::Node n = lookup(m_state->doc, join(m_path, key));
  return n.IsDefined() && !n.IsNull();
}

bool Node::isMap(std::string_view key) const {
  return lookup(m_state->doc, join(m_path, key)).IsMap();
}

std::vector<std::string> Node::keys() const {
  std::vector<std::string> out;
  const YAML::Node self = lookup(m_state->doc, m_path);
  if (self.IsMap()) for (auto it = self.begin(); it != self.end(); ++it) out.push_back(it->first.as<std::string>());
  return out;
}

std::vector<Node> Node::items(std::string_view key) const {
  const std::string full = join(m_path, key);
  const YAML::Node n = lookup(m_state->doc, full);
  std::vector<Node> out;
  if (!n.IsDefined() || n.IsNull()) return out;
  if (!n.IsSequence()) fail(key, fmt::format("expected a list of sections, got {}", nodeKind(n)));
  m_state->sections.insert(full);
  for (std::size_t k = 0; k < n.size(); ++k) {
    if (!n[k].IsMap()) fail(key, fmt::format("item {} is {}, expected a section (map)", k, nodeKind(n[k])));
    out.push_back(Node(m_state, full + "." + std::to_string(k)));
  }
  return out;
}

Node Node::child(std::string_view key) const {
  const YAML::Node n = lookup(m_state->doc, join(m_path, key));
  if (n.IsDefined() && !n.IsNull() && !n.IsMap()) {
    fail(key, fmt::format("expected a section (map of keys), got {}", nodeKind(n)));
  }
  return Node(m_state, join(m_path, key));
}

namespace {

// Reads one scalar as a quantity of the dimension of `unit`.
double scalarQuantity(const Node& node, std::string_view key, const YAML::Node& n, std::string_view unit) {
  if (!n.IsScalar()) node.fail(key, fmt::format("expected a number{}, got {}",
                                                unit.empty() ? "" : " in " + std::string(unit), nodeKind(n)));
  Quantity q;
  try {
    q = parseQuantity(n.Scalar());
  } catch (const std::invalid_argument& e) {
    node.fail(key, fmt::format("expected a number{}: {}", unit.empty() ? "" : " in " + std::string(unit), e.what()));
  }
  // from_chars reads "inf" and "nan", and a unit factor can overflow ("1e300 km"): no key
  // means anything by a value that is not finite.
  if (!std::isfinite(q.value)) node.fail(key, fmt::format("'{}' is not a finite number", n.Scalar()));
  const Dimension want = unit.empty() ? Dimension{} : parseUnit(unit).dimension;
  if (q.dimension == Dimension{}) return q.value;  // a bare number is SI
  if (!(q.dimension == want)) {
    node.fail(key, fmt::format("'{}' has units of {}, expected {} ({})", n.Scalar(), q.dimension.str(),
                               unit.empty() ? "a plain number" : std::string(unit), want.str()));
  }
  return q.value;
}

}  // namespace

// Shared body of the numeric accessors: read (or default), check integrality and range, record.
double Node::readNumeric(std::string_view key, std::string_view unit, std::optional<double> def,
                         Range range, std::string_view doc, bool integral) const {
  const std::string full = join(m_path, key);
  const YAML::Node n = lookup(m_state->doc, full);
  const std::string what = unit.empty() ? "a number" : "in " + std::string(unit);
  double v = 0.0;
  if (n.IsDefined() && !n.IsNull()) {
    v = scalarQuantity(*this, key, n, unit);
  } else if (def) {
    v = *def;
  } else {
    fail(key, fmt::format("required key is missing ({}{})", what, doc.empty() ? "" : ": " + std::string(doc)));
  }
  // Whole numbers beyond 2^53 are not exact in a double, and beyond 2^63 not a long.
  constexpr double MAX_WHOLE = 9007199254740992.0;  // 2^53
  if (integral && (v != std::floor(v) || std::abs(v) > MAX_WHOLE)) {
    fail(key, fmt::format("expected a whole number of magnitude <= 2^53, got {}", formatNumber(v)));
  }
  if (!range.contains(v)) {
    fail(key, fmt::format("value {}{} is out of range; allowed: {}", formatNumber(v),
                          unit.empty() ? "" : " " + std::string(unit), range.describe()));
  }
  m_state->record(full, {formatNumber(v), std::string(unit), def ? formatNumber(*def) : std::string(),
                         range.describe(), std::string(doc)});
  return v;
}

double Node::quantity(std::string_view key, std::string_view unit, Range range, std::string_view doc) const {
  return readNumeric(key, unit, std::nullopt, range, doc, false);
}

double Node::quantity(std::string_view key, std::string_view unit, double def, Range range,
                      std::string_view doc) const {
  return readNumeric(key, unit, def, range, doc, false);
}

double Node::number(std::string_view key, Range range, std::string_view doc) const {
  return readNumeric(key, "", std::nullopt, range, doc, false);
}

double Node::number(std::string_view key, double def, Range range, std::string_view doc) const {
  return readNumeric(key, "", def, range, doc, false);
}

long Node::integer(std::string_view key, Range range, std::string_view doc) const {
  return static_cast<long>(readNumeric(key, "", std::nullopt, range, doc, true));
}

long Node::integer(std::string_view key, long def, Range range, std::string_view doc) const {
  return static_cast<long>(readNumeric(key, "", static_cast<double>(def), range, doc, true));
}

bool Node::flag(std::string_view key, bool def, std::string_view doc) const {
  const std::string full = join(m_path, key);
  const YAML::Node n = lookup(m_state->doc, full);
  bool v = def;
  if (n.IsDefined() && !n.IsNull()) {
    if (!n.IsScalar()) fail(key, fmt::format("expected true or false, got {}", nodeKind(n)));
    const std::string s = n.Scalar();
    if (s == "true" || s == "yes" || s == "on") v = true;
    else if (s == "false" || s == "no" || s == "off") v = false;
    else fail(key, fmt::format("expected true or false, got '{}'", s));
  }
  m_state->record(full, {v ? "true" : "false", "", def ? "true" : "false", "true, false", std::string(doc)});
  return v;
}

std::string Node::text(std::string_view key, std::string_view def, std::string_view doc) const {
  const std::string full = join(m_path, key);
  const YAML::Node n = lookup(m_state->doc, full);
  std::string v(def);
  if (n.IsDefined() && !n.IsNull()) {
    if (!n.IsScalar()) fail(key, fmt::format("expected text, got {}", nodeKind(n)));
    v = n.Scalar();
  }
  m_state->record(full, {fmt::format("\"{}\"", v), "", fmt::format("\"{}\"", def), "text", std::string(doc)});
  return v;
}

std::string unknownName(std::string_view name, const std::vector<std::string>& allowed) {
  return fmt::format("unknown name '{}'; allowed: {}", name, fmt::join(allowed, ", "));
}

std::string Node::choice(std::string_view key, const std::vector<std::string>& allowed,
                         std::string_view def, std::string_view doc) const {
  const std::string full = join(m_path, key);
  const YAML::Node n = lookup(m_state->doc, full);
  std::string v(def);
  if (n.IsDefined() && !n.IsNull()) {
    if (!n.IsScalar()) fail(key, fmt::format("expected one of {}, got {}", fmt::join(allowed, ", "), nodeKind(n)));
    v = n.Scalar();
  }
  if (std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
    fail(key, unknownName(v, allowed));
  }
  m_state->record(full, {v, "", std::string(def), fmt::format("{}", fmt::join(allowed, ", ")), std::string(doc)});
  return v;
}

std::vector<double> Node::quantities(std::string_view key, std::string_view unit,
                                     const std::vector<double>& def, Range range,
                                     std::string_view doc) const {
  const std::string full = join(m_path, key);
  const YAML::Node n = lookup(m_state->doc, full);
  std::vector<double> v = def;
  if (n.IsDefined() && !n.IsNull()) {
    v.clear();
    if (n.IsScalar()) v.push_back(scalarQuantity(*this, key, n, unit));
    else if (n.IsSequence()) for (const auto& item : n) v.push_back(scalarQuantity(*this, key, item, unit));
    else fail(key, fmt::format("expected a list of numbers, got {}", nodeKind(n)));
  }
  for (double x : v) {
    if (!range.contains(x)) {
      fail(key, fmt::format("value {} is out of range; allowed: {}", formatNumber(x), range.describe()));
    }
  }
  auto listText = [](const std::vector<double>& xs) {
    std::vector<std::string> parts;
    for (double x : xs) parts.push_back(formatNumber(x));
    return fmt::format("[{}]", fmt::join(parts, ", "));
  };
  m_state->record(full, {listText(v), std::string(unit), listText(def), range.describe(), std::string(doc)});
  return v;
}

std::vector<double> Node::requiredQuantities(std::string_view key, std::string_view unit, Range range,
                                             std::string_view doc) const {
  const YAML::Node n = lookup(m_state->doc, join(m_path, key));
  if (!n.IsDefined() || n.IsNull()) {
    fail(key, fmt::format("required key is missing (a list in {}{})", unit.empty() ? "1" : std::string(unit),
                          doc.empty() ? "" : ": " + std::string(doc)));
  }
  std::vector<double> v = quantities(key, unit, {}, range, doc);
  m_state->markRequired(join(m_path, key));  // the reference shows "required", not the empty default
  return v;
}

std::vector<std::string> Node::scalars(std::string_view key, std::string_view doc) const {
  const std::string full = join(m_path, key);
  const YAML::Node n = lookup(m_state->doc, full);
  std::vector<std::string> v;
  if (n.IsScalar()) {
    v.push_back(n.Scalar());
  } else if (n.IsSequence()) {
    for (const auto& item : n) {
      if (!item.IsScalar()) fail(key, fmt::format("expected a list of values, got an item that is {}", nodeKind(item)));
      v.push_back(item.Scalar());
    }
  } else if (n.IsDefined() && !n.IsNull()) {
    fail(key, fmt::format("expected a value or a list of values, got {}", nodeKind(n)));
  }
  m_state->record(full, {fmt::format("[{}]", fmt::join(v, ", ")), "", "", "values", std::string(doc)});
  return v;
}

std::vector<double> Node::numbers(std::string_view key, const std::vector<double>& def, Range range,
                                  std::string_view doc) const {
  return quantities(key, "", def, range, doc);
}

}  // namespace riser::core
