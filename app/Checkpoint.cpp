// Checkpoints of a run (Simulation::saveCheckpoint / loadCheckpoint). The run writes its own
// clock and output counts; the gas and the particle phase each write and read their own
// group (gas::GasPhase::save, particles::ParticlePhase::save), so this file lists no
// module's fields. Random numbers are counter-based (keyed by step), so nothing else is
// needed for a restarted run to be bit-identical to an uninterrupted one (tested for the
// DSMC and the DEM path).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "app/Simulation.hpp"
#include "core/Config.hpp"
#include "core/FileErrors.hpp"
#include "core/Hdf5.hpp"

namespace riser::app {
namespace h5 = core::h5;
namespace fs = std::filesystem;

namespace {

/// 2: each module in its own group (gas/, particles/). Version 1 kept every field at the root.
constexpr std::int64_t CHECKPOINT_VERSION = 2;

}  // namespace

void Simulation::saveCheckpoint(const std::string& path, const core::ResumePoint& written) const {
  const std::string tmp = path + ".tmp";
  try {
    h5::File f(tmp, h5::Mode::Create);
    const hid_t root = f.id();
    h5::setAttribute(root, "checkpoint_version", CHECKPOINT_VERSION);
    h5::setAttribute(root, "time", m_time);
    h5::setCount(root, "gas_steps", m_gas_steps);
    h5::setAttribute(root, "parcel_steps", m_parcel_steps);
    h5::setAttribute(root, "wall_time", wallTime());
    h5::setCount(root, "series_frames", written.series);
    h5::setCount(root, "field_frames", written.fields);
    h5::setCount(root, "parcel_frames", written.parcels);
    h5::writeArray(root, "solids_fraction_samples", m_solids_fraction_samples, {m_solids_fraction_samples.size()}, "1");
    m_particles->save(h5::group(root, "particles").id());
    m_gas->save(h5::group(root, "gas").id());
    f.close();
  } catch (const h5::Error& e) {
    // The previous checkpoint is untouched; the partial one goes, and the space it took.
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw core::WriteError(
        fmt::format("cannot write {} ({}); the previous checkpoint is kept", path, e.what()));
  }
  fs::rename(tmp, path);
}

core::ResumePoint Simulation::loadCheckpoint(const std::string& path) {
  try {
    return restoreCheckpoint(path);
  } catch (const core::ConfigError&) {
    throw;  // the configuration does not fit the checkpoint: the configuration's error
  } catch (const core::BadFile&) {
    throw;
  } catch (const std::runtime_error& e) {
    // Truncated, a checksum failed (HDF5 checks every piece of metadata and every array of a
    // checkpoint, core/Hdf5.hpp), or a part is missing: nothing of it is used.
    throw core::BadFile(
        fmt::format("{} is damaged or incomplete, nothing was continued: {}", path, e.what()));
  }
}

core::ResumePoint Simulation::restoreCheckpoint(const std::string& path) {
  h5::File f(path, h5::Mode::Read);
  const hid_t root = f.id();
  const auto version = static_cast<std::int64_t>(h5::numberAttribute(root, ".", "checkpoint_version"));
  if (version != CHECKPOINT_VERSION) {
    throw core::BadFile(fmt::format("{}: checkpoint version {}, this riser reads version {}", path, version,
                                    CHECKPOINT_VERSION));
  }
  m_particles->restore(h5::openGroup(root, "particles").id());
  m_gas_steps = h5::countAttribute(root, "gas_steps");
  m_time = h5::numberAttribute(root, ".", "time");
  // The clock counts gas steps (t = steps dt, no drift), so the gas step cannot change.
  const double dt = m_case.gas.time_step;
  if (std::abs(static_cast<double>(m_gas_steps) * dt - m_time) > 1e-9 * std::max(m_time, dt)) {
    m_case.config.root().child("gas").fail(
        "time_step", fmt::format("a restart must keep the gas time step: the checkpoint reached t = {:.9g} s in {} "
                                 "steps of {:.6g} s, the configuration now says {:.6g} s",
                                 m_time, m_gas_steps, m_time / static_cast<double>(m_gas_steps), dt));
  }
  m_parcel_steps = h5::numberAttribute(root, ".", "parcel_steps");
  m_wall_before = h5::numberAttribute(root, ".", "wall_time");
  m_solids_fraction_samples = h5::readArray(root, "solids_fraction_samples").data;
  // Porosity from the restored particles equals the gas's porosity at the checkpoint; it is
  // set first because the boundary values and fluxes the gas derives on restore depend on it.
  m_particles->porosity(m_porosity);
  m_gas->setPorosity(m_porosity);
  m_gas->restore(h5::openGroup(root, "gas").id(), m_time, static_cast<long>(m_gas_steps));
  return {h5::countAttribute(root, "series_frames"), h5::countAttribute(root, "field_frames"),
          h5::countAttribute(root, "parcel_frames")};
}

}  // namespace riser::app
