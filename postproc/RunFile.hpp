#pragma once
/// \file Read-only access to a run's `run.h5` (docs/output-format.md), the only input of
/// postproc/. Works on a finished run and on `run.h5.partial` of a running or killed run:
/// the file is opened as an HDF5 SWMR reader without a file lock, which never disturbs the
/// writer, and the view is fixed when the file is opened: the samples, frames and snapshots
/// complete in every dataset at that moment, whatever the writer adds afterwards.

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "core/Grid.hpp"
#include "core/Hdf5.hpp"

namespace riser::postproc {

/// Cell fields of `/fields` (docs/output-format.md), addressed by name, never by number.
enum class Field {
  SolidsFraction,
  GasVelocityX,
  GasVelocityY,
  Pressure,
  ParcelCount,
  SolidsVelocityX,
  SolidsVelocityY,
  SolidsVelocityZ,
  SolidsVelocityVarX,
  SolidsVelocityVarY,
  SolidsVelocityVarZ,
  GranularTemperature,
  Collisions,
  AgglomeratingCollisions,
  ParcelSteps,
  GranularTemperatureSubcell,
};
inline constexpr std::size_t FIELD_COUNT = 16;
/// Dataset name below /fields, e.g. "solids_fraction".
const char* fieldName(Field f);

/// Particle properties from `/particles` attributes (SI).
struct ParticleProperties {
  double diameter = 0.0;         ///< m
  double density = 0.0;          ///< kg/m³
  double real_per_parcel = 1.0;  ///< real particles per parcel
  double restitution = 1.0;
  double wall_restitution = 1.0;
  /// Particle time step Δt_p in s (from `/particles` attribute `time_step` if present,
  /// else `particles.time_step` of the resolved configuration); NaN when unknown.
  double time_step = 0.0;
};

/// g0 at contact that the run's collision rate contains (docs/output-format.md, `/collision`).
enum class RadialDistribution {
  CarnahanStarling,  ///< (1 − ε/2)/(1 − ε)³ (DSMC with collision.enskog: true; DEM)
  One,               ///< g0 = 1 (DSMC with collision.enskog: false, the default)
};

/// How the run collided, as far as post-processing needs to know.
struct CollisionProperties {
  RadialDistribution radial_distribution = RadialDistribution::CarnahanStarling;
  /// Where radial_distribution was read: the `/collision` attribute, `collision.enskog` of
  /// `/config` `resolved`, or neither (then Carnahan–Starling is assumed).
  std::string source;
};

/// One parcel snapshot (`/parcels/frame_<k>`), SoA.
struct ParcelFrame {
  double time = 0.0;
  std::vector<double> x, y, u, v, w, diameter, agglomerate;
  std::size_t size() const { return x.size(); }
};

class RunFile {
 public:
  /// RUN_DIR/run.h5 if it exists, else RUN_DIR/run.h5.partial; throws std::runtime_error if neither.
  static std::string locate(const std::string& run_dir);

  /// Opens the file read-only as an SWMR reader (the writer may still hold it). A file that
  /// HDF5 cannot read (truncated, a metadata checksum fails), that is not a riser run, or
  /// whose format_version is newer than core::RUN_FORMAT_VERSION is core::BadFile; so is a
  /// read that fails later.
  explicit RunFile(const std::string& path);
  /// Opens the run in `run_dir` (locate()). A live writer keeps readers out for a moment as
  /// the run starts, every 32 parcel snapshots and as it ends, so while it holds the run's
  /// lock a refused open is retried for up to 10 s before the error is thrown.
  static RunFile openRun(const std::string& run_dir);

  const std::string& path() const { return m_path; }
  const core::Grid& grid() const { return m_grid; }
  /// Throws h5::Error if the file has no `/particles` diameter and density (a run written by
  /// the library without them: `riser status` still reads it, analyses that need them fail).
  const ParticleProperties& particles() const;
  const CollisionProperties& collision() const { return m_collision; }
  /// Root attribute `status` ("running", "completed", ...; "unknown" if absent).
  const std::string& status() const { return m_status; }
  /// Root attribute `status_message` (why a run failed or stopped; "" if absent).
  const std::string& statusMessage() const { return m_status_message; }
  /// True when the file is a `.partial` or its status is not "completed".
  bool incomplete() const { return m_incomplete; }
  /// `run.end_time` of the resolved configuration in s; NaN when it does not say.
  double endTime() const { return m_end_time; }

  /// Cell-centre coordinates (m).
  const std::vector<double>& x() const { return m_x; }
  const std::vector<double>& y() const { return m_y; }

  /// Times of the field frames that are complete in every field dataset.
  const std::vector<double>& fieldTimes() const { return m_field_times; }
  bool hasField(Field f) const { return m_has_field[static_cast<std::size_t>(f)]; }
  /// Frames [first, first + count) of a field, [count, ny, nx] row-major.
  std::vector<double> readField(Field f, std::size_t first, std::size_t count) const;

  /// Times of the parcel snapshots that are complete.
  const std::vector<double>& parcelTimes() const { return m_parcel_times; }
  /// Snapshot k (0 <= k < parcelTimes().size()).
  ParcelFrame readParcels(std::size_t k) const;

  /// A `/time_series/<name>` dataset: the seriesSamples() complete ones; empty if absent.
  std::vector<double> readSeries(const std::string& name) const;
  /// Time-series samples present in every series when the file was opened.
  std::size_t seriesSamples() const { return m_series_samples; }

 private:
  /// Refuses a file of another format, or of a newer format version.
  void checkFormat() const;
  /// Runs `read`; an h5::Error in it becomes core::BadFile naming the file.
  template <class Read>
  auto reading(Read&& read) const;
  ParcelFrame readSnapshot(std::size_t k) const;
  void readGrid();
  void readParticles();
  void readConfig();
  void readCollision();
  void scanSeries();
  void scanFields();
  void scanParcels();

  std::string m_path;
  core::h5::Handle m_file;
  core::Grid m_grid;
  ParticleProperties m_particles;
  CollisionProperties m_collision;
  bool m_has_particles = false;
  std::string m_status = "unknown";
  std::string m_status_message;
  bool m_incomplete = false;
  double m_end_time = 0.0;
  std::size_t m_series_samples = 0;
  std::vector<double> m_x, m_y;
  std::vector<double> m_field_times;
  std::array<bool, FIELD_COUNT> m_has_field{};
  std::vector<double> m_parcel_times;
  std::vector<std::string> m_parcel_groups;
};

}  // namespace riser::postproc
