#include "postproc/PostOutput.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace riser::postproc {
namespace h5 = core::h5;

namespace {

std::string jsonNumber(double v) {
  if (!std::isfinite(v)) return "null";  // JSON has no NaN/inf
  std::ostringstream s;
  s << std::setprecision(12) << v;
  return s.str();
}

std::string jsonString(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') { out += '\\'; out += c; }
    else if (c == '\n') out += "\\n";
    else if (static_cast<unsigned char>(c) < 0x20) out += ' ';
    else out += c;
  }
  return out + "\"";
}

std::string csvName(std::string path) {
  for (char& c : path) if (c == '/') c = '_';
  return path + ".csv";
}

std::string prepare(const std::string& dir) {
  std::filesystem::create_directories(dir);
  return (std::filesystem::path(dir) / "post.h5").string();
}

}  // namespace

PostOutput::PostOutput(const std::string& dir) : m_dir(dir), m_file(prepare(dir), h5::Mode::Create) {
  m_files.push_back(m_file.path());
}

void PostOutput::array(const std::string& path, std::span<const double> data, const std::vector<hsize_t>& dims,
                       const std::string& units) {
  h5::writeArray(m_file.id(), path, data, dims, units);
}

void PostOutput::table(const std::string& path, const std::vector<Column>& columns) {
  std::size_t rows = columns.empty() ? 0 : columns.front().values.size();
  for (const Column& c : columns) {
    if (c.values.size() != rows) throw std::logic_error("table '" + path + "': columns of unequal length");
    h5::writeArray(m_file.id(), path + "/" + c.name, c.values, {c.values.size()}, c.units);
  }
  const std::string file = (std::filesystem::path(m_dir) / csvName(path)).string();
  std::ofstream csv(file);
  for (std::size_t k = 0; k < columns.size(); ++k) {
    csv << (k ? "," : "") << columns[k].name << " [" << columns[k].units << "]";
  }
  csv << "\n" << std::setprecision(10);
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t k = 0; k < columns.size(); ++k) csv << (k ? "," : "") << columns[k].values[r];
    csv << "\n";
  }
  if (!csv) throw std::runtime_error("cannot write '" + file + "'");
  m_files.push_back(file);
}

void PostOutput::summary(const std::string& section, const std::string& key, double value) {
  m_summary.push_back({section, key, jsonNumber(value)});
}

void PostOutput::summary(const std::string& section, const std::string& key, const std::string& text) {
  m_summary.push_back({section, key, jsonString(text)});
}

void PostOutput::attribute(const std::string& path, const std::string& name, const std::string& value) {
  h5::Handle g = h5::group(m_file.id(), path);
  h5::setAttribute(g.id(), name, std::string_view(value));
}

void PostOutput::attribute(const std::string& path, const std::string& name, double value) {
  h5::Handle g = h5::group(m_file.id(), path);
  h5::setAttribute(g.id(), name, value);
}

std::vector<std::string> PostOutput::close() {
  // Sections in first-use order, keys in insertion order.
  std::vector<std::string> sections;
  for (const Entry& e : m_summary) {
    if (std::find(sections.begin(), sections.end(), e.section) == sections.end()) sections.push_back(e.section);
  }
  const std::string file = (std::filesystem::path(m_dir) / "summary.json").string();
  std::ofstream json(file);
  json << "{\n";
  for (std::size_t s = 0; s < sections.size(); ++s) {
    json << "  " << jsonString(sections[s]) << ": {";
    bool first = true;
    for (const Entry& e : m_summary) {
      if (e.section != sections[s]) continue;
      json << (first ? "\n" : ",\n") << "    " << jsonString(e.key) << ": " << e.json;
      first = false;
    }
    json << "\n  }" << (s + 1 < sections.size() ? "," : "") << "\n";
  }
  json << "}\n";
  m_files.push_back(file);
  m_file.close();
  return m_files;
}

}  // namespace riser::postproc
