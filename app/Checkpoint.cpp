// Checkpoints of a run (Simulation::saveCheckpoint / loadCheckpoint): the gas fields, every
// parcel field in storage order, the step counters, the parcel balance and the collision
// counters. Random numbers are counter-based (keyed by step), so nothing else is needed
// for a restarted run to be bit-identical to an uninterrupted one (tested).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "app/Simulation.hpp"
#include "dsmc/ParticlePhase.hpp"
#include "core/Hdf5.hpp"

namespace riser::app {
namespace h5 = core::h5;
namespace fs = std::filesystem;

namespace {

constexpr std::int64_t CHECKPOINT_VERSION = 1;

void writeCounts(hid_t loc, const std::string& name, const std::vector<std::uint64_t>& values) {
  std::vector<std::int64_t> v(values.begin(), values.end());
  h5::writeArray(loc, name, std::span<const std::int64_t>(v), {v.size()}, "count");
}

std::vector<std::uint64_t> readCounts(hid_t loc, const std::string& name) {
  const auto a = h5::readArray(loc, name);
  return std::vector<std::uint64_t>(a.data.begin(), a.data.end());
}

std::int64_t attr(hid_t loc, const char* name) { return static_cast<std::int64_t>(h5::numberAttribute(loc, ".", name)); }

/// Only the DSMC path has checkpoints (DEM would also need its contact list and springs).
template <class Solver>
auto& dsmcOf(Solver& particles) {
  auto* phase = particles.dsmcPhase();
  if (phase == nullptr)
    throw std::runtime_error("checkpoints are not supported with collision.model: dem (docs/dem.md)");
  return *phase;
}

}  // namespace

void Simulation::saveCheckpoint(const std::string& path, const core::ResumePoint& written) const {
  const dsmc::ParticlePhase& particles = dsmcOf(*m_particles);
  const agglomeration::AgglomerateTracker* tracker = m_particles->tracker();
  const std::string tmp = path + ".tmp";
  {
    h5::File f(tmp, h5::Mode::Create);
    const hid_t root = f.id();
    h5::setAttribute(root, "checkpoint_version", CHECKPOINT_VERSION);
    h5::setAttribute(root, "time", m_time);
    h5::setAttribute(root, "gas_steps", static_cast<std::int64_t>(m_gas_steps));
    h5::setAttribute(root, "particle_steps", static_cast<std::int64_t>(particles.stepIndex()));
    h5::setAttribute(root, "parcel_steps", m_parcel_steps);
    h5::setAttribute(root, "wall_time", wallTime());
    h5::setAttribute(root, "series_frames", static_cast<std::int64_t>(written.series));
    h5::setAttribute(root, "field_frames", static_cast<std::int64_t>(written.fields));
    h5::setAttribute(root, "parcel_frames", static_cast<std::int64_t>(written.parcels));
    const auto& p = particles.parcels();
    h5::setAttribute(root, "next_id", static_cast<std::int64_t>(p.nextId()));
    const auto& b = particles.balance();
    for (auto [name, value] : {std::pair{"initial", b.initial}, {"injected", b.injected},
                               {"exited_top", b.exited_top}, {"exited_bottom", b.exited_bottom}}) {
      h5::setAttribute(root, std::string("balance_") + name, static_cast<std::int64_t>(value));
    }
    h5::setAttribute(root, "balance_mass_in", b.mass_in);
    h5::setAttribute(root, "balance_mass_out", b.mass_out);
    const auto& c = particles.collisions().counters();
    h5::setAttribute(root, "total_collisions", static_cast<std::int64_t>(c.total_collisions));
    h5::setAttribute(root, "total_agglomerating", static_cast<std::int64_t>(c.total_agglomerating));
    writeCounts(root, "counters/collisions", c.collisions);
    writeCounts(root, "counters/agglomerating", c.agglomerating);
    writeCounts(root, "counters/parcel_steps", c.parcel_steps);
    const std::vector<std::pair<const char*, std::span<const double>>> fields = {
        {"x", p.x()}, {"y", p.y()}, {"u", p.u()}, {"v", p.v()}, {"w", p.w()},
        {"diameter", p.diameter()}, {"density", p.density()}, {"weight", p.weight()}};
    for (const auto& [name, values] : fields) {
      h5::writeArray(root, std::string("parcels/") + name, values, {values.size()}, "SI");
    }
    std::vector<std::int64_t> ids(p.id().begin(), p.id().end());
    h5::writeArray(root, "parcels/id", std::span<const std::int64_t>(ids), {ids.size()}, "1");
    if (tracker) {
      std::vector<std::int64_t> a, b;
      for (const auto& [i, j] : tracker->bonds()) {
        a.push_back(i);
        b.push_back(j);
      }
      h5::writeArray(root, "bonds/a", std::span<const std::int64_t>(a), {a.size()}, "1");
      h5::writeArray(root, "bonds/b", std::span<const std::int64_t>(b), {b.size()}, "1");
    }
    h5::writeArray(root, "solids_fraction_samples", m_solids_fraction_samples, {m_solids_fraction_samples.size()}, "1");
    if (const gas::GasSolver* solver = m_gas->solver()) {
      h5::writeArray(root, "gas/u", solver->u(), {solver->u().size()}, "m/s");
      h5::writeArray(root, "gas/v", solver->v(), {solver->v().size()}, "m/s");
      h5::writeArray(root, "gas/p", solver->pressure(), {solver->pressure().size()}, "Pa");
    }
    f.flush();
  }
  fs::rename(tmp, path);
}

core::ResumePoint Simulation::loadCheckpoint(const std::string& path) {
  dsmc::ParticlePhase& particles = dsmcOf(*m_particles);
  agglomeration::AgglomerateTracker* tracker = m_particles->tracker();
  h5::File f(path, h5::Mode::Read);
  const hid_t root = f.id();
  if (attr(root, "checkpoint_version") != CHECKPOINT_VERSION) throw std::runtime_error(path + ": unknown checkpoint version");
  dsmc::Parcels& p = particles.parcels();
  p.clear();
  const auto read = [&](const char* name) { return h5::readArray(root, std::string("parcels/") + name).data; };
  const auto x = read("x"), y = read("y"), u = read("u"), v = read("v"), w = read("w");
  const auto d = read("diameter"), rho = read("density"), weight = read("weight"), id = read("id");
  p.reserve(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    p.addWithId({x[k], y[k], u[k], v[k], w[k], d[k], rho[k], weight[k]}, static_cast<std::uint64_t>(id[k]));
  }
  p.setNextId(static_cast<std::uint64_t>(attr(root, "next_id")));
  dsmc::ParcelBalance b;
  b.initial = static_cast<std::uint64_t>(attr(root, "balance_initial"));
  b.injected = static_cast<std::uint64_t>(attr(root, "balance_injected"));
  b.exited_top = static_cast<std::uint64_t>(attr(root, "balance_exited_top"));
  b.exited_bottom = static_cast<std::uint64_t>(attr(root, "balance_exited_bottom"));
  b.mass_in = h5::numberAttribute(root, ".", "balance_mass_in");
  b.mass_out = h5::numberAttribute(root, ".", "balance_mass_out");
  dsmc::CollisionCounters c;
  c.collisions = readCounts(root, "counters/collisions");
  c.agglomerating = readCounts(root, "counters/agglomerating");
  c.parcel_steps = readCounts(root, "counters/parcel_steps");
  c.total_collisions = static_cast<std::uint64_t>(attr(root, "total_collisions"));
  c.total_agglomerating = static_cast<std::uint64_t>(attr(root, "total_agglomerating"));
  if (c.collisions.size() != m_grid.cells()) throw std::runtime_error(path + ": checkpoint of another grid");
  particles.restore(static_cast<std::uint64_t>(attr(root, "particle_steps")), b, c);
  m_gas_steps = static_cast<std::uint64_t>(attr(root, "gas_steps"));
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
  // Older checkpoints have no wall time: the total then counts from this restart.
  m_wall_before = h5::hasAttribute(root, ".", "wall_time") ? h5::numberAttribute(root, ".", "wall_time") : 0.0;
  m_solids_fraction_samples = h5::readArray(root, "solids_fraction_samples").data;
  if (tracker && h5::exists(root, "bonds/a")) {
    const auto a = h5::readArray(root, "bonds/a").data, b = h5::readArray(root, "bonds/b").data;
    for (std::size_t k = 0; k < a.size(); ++k) {
      tracker->bond(static_cast<agglomeration::ParcelId>(a[k]), static_cast<agglomeration::ParcelId>(b[k]));
    }
  }
  // Porosity from the restored parcels equals the gas's porosity at the checkpoint.
  particles.porosity(m_porosity);
  if (gas::GasSolver* solver = m_gas->solver()) {
    // Porosity first: the boundary values and fluxes setState() derives depend on it.
    solver->setPorosity(m_porosity);
    solver->setState(h5::readArray(root, "gas/u").data, h5::readArray(root, "gas/v").data,
                     h5::readArray(root, "gas/p").data);
    solver->setClock(m_time, static_cast<long>(m_gas_steps));
  } else {
    m_gas->setPorosity(m_porosity);
  }
  return {static_cast<hsize_t>(attr(root, "series_frames")), static_cast<hsize_t>(attr(root, "field_frames")),
          static_cast<hsize_t>(attr(root, "parcel_frames"))};
}

}  // namespace riser::app
