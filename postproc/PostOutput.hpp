#pragma once
/// \file Where analyses put their results: RUN_DIR/post/post.h5 (arrays with `units`),
/// one CSV per table, and headline numbers for summary.json.

#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/Hdf5.hpp"

namespace riser::postproc {

/// A named column of a table, with its units ("1" dimensionless, "count" for counts).
struct Column {
  std::string name;
  std::string units;
  std::vector<double> values;
};

class PostOutput {
 public:
  /// Creates `dir` and `dir/post.h5` (truncating an older one).
  explicit PostOutput(const std::string& dir);

  /// Dataset `path` (e.g. "agglomerates/fraction_map") of dimensions `dims`.
  void array(const std::string& path, std::span<const double> data, const std::vector<hsize_t>& dims,
             const std::string& units);
  /// Table `path`: one dataset per column below the group `path` in post.h5, and
  /// `dir/<path with '/' -> '_'>.csv` with a header line "name [units]".
  void table(const std::string& path, const std::vector<Column>& columns);
  /// A number or text for summary.json, grouped by `section`.
  void summary(const std::string& section, const std::string& key, double value);
  void summary(const std::string& section, const std::string& key, const std::string& text);
  /// A string attribute on post.h5's group `path`.
  void attribute(const std::string& path, const std::string& name, const std::string& value);
  void attribute(const std::string& path, const std::string& name, double value);

  /// Writes summary.json and closes post.h5; returns the files written.
  std::vector<std::string> close();
  const std::string& dir() const { return m_dir; }
  hid_t h5() const { return m_file.id(); }

 private:
  struct Entry {
    std::string section, key, json;
  };
  std::string m_dir;
  core::h5::File m_file;
  std::vector<Entry> m_summary;
  std::vector<std::string> m_files;
};

}  // namespace riser::postproc
