#pragma once
/// \file Run-time selection of models by name (CONVENTIONS.md, pattern 2).
///
/// Each module keeps one explicit list, one line per model:
///   const Registry<DragLaw>& dragLaws() {
///     static const Registry<DragLaw> r{{"stokes", &makeStokes}, {"di_felice", &makeDiFelice}};
///     return r; }
/// and creates the configured one with `dragLaws().create(node, "model", "di_felice")`;
/// an unknown name is a ConfigError listing the valid names.

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/Config.hpp"

namespace riser::core {

template <class Base, class... Args>
class Registry {
 public:
  using Factory = std::function<std::unique_ptr<Base>(const Node&, Args...)>;

  Registry(std::initializer_list<std::pair<std::string, Factory>> entries) : m_entries(entries) {}

  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& [name, factory] : m_entries) out.push_back(name);
    return out;
  }

  /// Reads the name from `node[key]` (default `def`) and builds that model from `node`.
  std::unique_ptr<Base> create(const Node& node, std::string_view key, std::string_view def,
                               Args... args) const {
    const std::string name = node.choice(key, names(), def, "model name");
    for (const auto& [n, factory] : m_entries) {
      if (n == name) return factory(node, args...);
    }
    return nullptr;  // unreachable: choice() validated the name
  }

 private:
  std::vector<std::pair<std::string, Factory>> m_entries;
};

}  // namespace riser::core
