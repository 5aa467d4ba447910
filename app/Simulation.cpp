#include "app/Simulation.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/Lap.hpp"
#include "particles/CellStatistics.hpp"

namespace riser::app {
namespace {

long stepsIn(double interval, double dt) { return std::max(1L, std::lround(interval / dt)); }

/// Times of the parcel snapshots of gas steps first..last (every `every` steps), computed as
/// the run computes its clock, so that each equals the time of the sample that fills it.
std::vector<double> snapshotTimes(long first, long last, long every, double dt) {
  std::vector<double> times;
  for (long step = (first + every - 1) / every * every; step <= last; step += every) {
    times.push_back(static_cast<double>(step) * dt);
  }
  return times;
}

/// The outputs that split the sticking collisions (agglomerating_collisions, its name before
/// issue #18 item 6) into new bonds and re-collisions of bonded pairs, where the path counts
/// them (particles::CollisionCounts::bonds_counted).
constexpr const char* NEW_BONDS = "new_bond_collisions";
constexpr const char* RECOLLISIONS = "bonded_recollisions";
constexpr const char* OBSTACLE_CONTACTS = "obstacle_contacts";  // particle contacts with geometry.obstacles

/// The columns of a parcel snapshot (docs/output-format.md), as writeParcels() fills them.
const std::vector<core::ColumnSpec> PARCEL_COLUMNS{
    {"x", "m"},   {"y", "m"},           {"z", "m"},        {"u", "m/s"},
    {"v", "m/s"}, {"w", "m/s"},         {"diameter", "m"},
    {"id", "1"},  {"agglomerate", "1"}, {"size_distribution", "1", false}};

}  // namespace

Simulation::Simulation(Case& c)
    : m_case(c),
      m_grid(c.grid),
      m_gas(gas::makeGasPhase(c.gas_model, c.grid, c.boundaries, c.gas)),
      m_particles(makeParticlePhase(c)) {
  const std::size_t cells = m_grid.cells();
  m_porosity.assign(cells, 1.0);
  m_beta.assign(cells, 0.0);
  m_sx.assign(cells, 0.0);
  m_sy.assign(cells, 0.0);
  // A parcel faster than this is a blow-up, not physics (risers run at a few m/s).
  m_max_speed = std::max(50.0, 50.0 * c.boundaries.bottom.gas_velocity);
  m_particles->porosity(m_porosity);
  m_gas->setPorosity(m_porosity);
  m_obstacle_mask.assign(cells, 0.0);  // 1 where the cell centre lies inside an obstacle
  for (int j = 0; j < m_grid.ny; ++j)
    for (int i = 0; i < m_grid.nx; ++i)
      if (core::obstacleDistance(m_grid.obstacles, m_grid.xCentre(i), m_grid.yCentre(j)) < 0.0)
        m_obstacle_mask[m_grid.index(i, j)] = 1.0;
}

std::string Simulation::obstacleSeries(std::size_t k, char component) {
  return fmt::format("obstacle_{}_force_{}", k, component);
}

void Simulation::gasStep() {
  const double dt = m_case.gas.time_step;
  const std::uint64_t steps_before = m_particles->stepIndex();
  const double parcels_before = static_cast<double>(m_particles->parcels().size());
  core::Lap lap;
  m_particles->advance(m_gas->view(), dt);
  lap(m_times.particles);
  // Parcel-steps for the throughput figure: parcels at the start of the gas step times its sub-steps.
  m_parcel_steps += parcels_before * static_cast<double>(m_particles->stepIndex() - steps_before);
  m_particles->porosity(m_porosity);
  m_gas->setPorosity(m_porosity);
  // seed 000 Eq. (3): the gas receives minus the drag the parcels received.
  m_particles->interphaseCoupling(m_beta, m_sx, m_sy);
  m_gas->setInterphaseCoupling(m_beta, m_sx, m_sy);
  lap(m_times.coupling);
  try {
    m_last_gas = m_gas->advance(dt);
  } catch (const std::runtime_error& e) {
    throw BlowUp(fmt::format("gas solver failed in step {} (from t = {:.6g} s): {}", m_gas_steps + 1, m_time,
                             e.what()));
  }
  lap(m_times.gas);
  ++m_gas_steps;
  m_time = static_cast<double>(m_gas_steps) * dt;
}

void Simulation::checkParcels() const {
  const particles::Parcels& parcels = m_particles->parcels();
  const auto u = parcels.u(), v = parcels.v(), w = parcels.w();
  for (std::size_t k = 0; k < parcels.size(); ++k) {
    const double speed2 = u[k] * u[k] + v[k] * v[k] + w[k] * w[k];
    if (!(speed2 <= m_max_speed * m_max_speed)) {
      const double x = parcels.x()[k], y = parcels.y()[k];
      throw BlowUp(
          fmt::format("parcel {} at (x = {:.4g} m, y = {:.4g} m, cell i = {}, j = {}) has velocity "
                      "({:.4g}, {:.4g}, {:.4g}) m/s (limit {:.3g} m/s) at gas step {} (t = {:.6g} s)",
                      parcels.id()[k], x, y, m_grid.column(x), m_grid.row(y), u[k], v[k], w[k], m_max_speed,
                      m_gas_steps, m_time));
    }
  }
}

agglomeration::AgglomerateStatistics Simulation::agglomerateStatistics(
    std::span<const std::int64_t> labels) const {
  return agglomeration::agglomerateStatistics(agglomeration::sizeHistogram(labels, m_label_count));
}

void Simulation::declareOutputs(core::RunOutput& out) const {
  for (const auto& [name, units] :
       std::vector<std::pair<std::string, std::string>>{{"parcels", "count"},
                                                        {"injected", "count"},
                                                        {"exited", "count"},
                                                        {"mass_in", "kg"},
                                                        {"mass_out", "kg"},
                                                        {"collisions", "count"},
                                                        {"agglomerating_collisions", "count"},
                                                        {"kinetic_energy", "J"},
                                                        {"gas_iterations", "count"},
                                                        {"gas_residual", "1"},
                                                        {"gas_iterations_max", "count"},
                                                        {"gas_residual_max", "1"},
                                                        {"gas_nonconverged_steps", "count"},
                                                        {"agglomerated_fraction", "1"},
                                                        {"agglomerates", "count"},
                                                        {"largest_agglomerate", "count"},
                                                        {"mean_agglomerate_size", "count"}}) {
    out.addSeries(name, units);
  }
  for (std::size_t k = 0; k < m_grid.obstacles.size(); ++k) {  // force of the gas on each obstacle
    out.addSeries(obstacleSeries(k, 'x'), "N");
    out.addSeries(obstacleSeries(k, 'y'), "N");
  }
  // Particle contacts with the bodies since the start (seed 002 counts them on its cylinder).
  if (!m_grid.obstacles.empty()) out.addSeries(OBSTACLE_CONTACTS, "count");
  for (const auto& [name, units] :
       std::vector<std::pair<std::string, std::string>>{{"solids_fraction", "1"},
                                                        {"gas_velocity_x", "m/s"},
                                                        {"gas_velocity_y", "m/s"},
                                                        {"pressure", "Pa"},
                                                        {"parcel_count", "count"},
                                                        {"solids_velocity_x", "m/s"},
                                                        {"solids_velocity_y", "m/s"},
                                                        {"solids_velocity_z", "m/s"},
                                                        {"solids_velocity_var_x", "m^2/s^2"},
                                                        {"solids_velocity_var_y", "m^2/s^2"},
                                                        {"solids_velocity_var_z", "m^2/s^2"},
                                                        {"granular_temperature", "m^2/s^2"},
                                                        {"collisions", "count"},
                                                        {"agglomerating_collisions", "count"},
                                                        {"parcel_steps", "count"},
                                                        {"granular_temperature_subcell", "m^2/s^2"},
                                                        {"gas_vorticity", "1/s"},
                                                        {"obstacle_mask", "1"}}) {
    out.addField(name, units);
  }
  if (m_particles->counters().bonds_counted) {
    for (const char* name : {NEW_BONDS, RECOLLISIONS}) {
      out.addSeries(name, "count");
      out.addField(name, "count");
    }
  }
}

void Simulation::writeSeries(core::RunOutput& out) {
  const auto& b = m_particles->balance();
  const auto& c = m_particles->counters();
  const agglomeration::AgglomerateStatistics a = agglomerateStatistics(m_particles->agglomerateLabels());
  // Every gas step since the last sample, not only the sampled one (gas::ConvergenceMonitor).
  const gas::ConvergenceInterval gas_steps = m_gas->convergence().takeInterval();
  std::map<std::string, double> values{
      {"parcels", static_cast<double>(m_particles->parcels().size())},
      {"injected", static_cast<double>(b.injected)},
      {"exited", static_cast<double>(b.exited_top + b.exited_bottom)},
      {"mass_in", b.mass_in},
      {"mass_out", b.mass_out},
      {"collisions", static_cast<double>(c.total_collisions)},
      {"agglomerating_collisions", static_cast<double>(c.total_sticking)},
      {"kinetic_energy", m_particles->kineticEnergy()},
      {"gas_iterations", static_cast<double>(m_last_gas.iterations)},
      {"gas_residual", m_last_gas.residual},
      {"gas_iterations_max", static_cast<double>(gas_steps.max_iterations)},
      {"gas_residual_max", gas_steps.max_residual},
      {"gas_nonconverged_steps", static_cast<double>(gas_steps.nonconverged)},
      {"agglomerated_fraction", a.fraction},
      {"agglomerates", a.count},
      {"largest_agglomerate", a.largest},
      {"mean_agglomerate_size", a.mean_size}};
  if (c.bonds_counted) {
    values[NEW_BONDS] = static_cast<double>(c.total_new_bonds);
    values[RECOLLISIONS] = static_cast<double>(c.total_bonded_recollisions);
  }
  if (!m_grid.obstacles.empty()) values[OBSTACLE_CONTACTS] = static_cast<double>(c.total_obstacle_contacts);
  const std::vector<Eigen::Vector2d> forces = m_gas->obstacleForces();
  for (std::size_t k = 0; k < forces.size(); ++k) {
    values[obstacleSeries(k, 'x')] = forces[k].x();
    values[obstacleSeries(k, 'y')] = forces[k].y();
  }
  out.appendSeries(m_time, values);
}

void Simulation::writeFields(core::RunOutput& out) {
  const std::size_t cells = m_grid.cells();
  const particles::CellMoments moments = particles::cellMoments(m_particles->parcels(), m_grid);
  const std::vector<double> theta_sub =
      particles::subcellTemperature(m_particles->parcels(), m_particles->binning());
  std::vector<double> solids(cells), gx(cells), gy(cells), vorticity(cells);
  for (std::size_t c = 0; c < cells; ++c) solids[c] = 1.0 - m_porosity[c];
  m_gas->cellVelocity(gx, gy);
  m_gas->cellVorticity(vorticity);
  const particles::CollisionCounts counters = m_particles->counters();
  const auto asDouble = [](std::span<const std::uint64_t> counts) {
    return std::vector<double>(counts.begin(), counts.end());
  };
  const std::vector<double> coll = asDouble(counters.collisions), sticking = asDouble(counters.sticking),
                            steps = asDouble(counters.parcel_steps), new_bonds = asDouble(counters.new_bonds),
                            recollisions = asDouble(counters.bonded_recollisions);
  std::map<std::string, std::span<const double>> fields{{"solids_fraction", solids},
                                                        {"gas_velocity_x", gx},
                                                        {"gas_velocity_y", gy},
                                                        {"pressure", m_gas->view().pressure},
                                                        {"parcel_count", moments.count},
                                                        {"solids_velocity_x", moments.mean[0]},
                                                        {"solids_velocity_y", moments.mean[1]},
                                                        {"solids_velocity_z", moments.mean[2]},
                                                        {"solids_velocity_var_x", moments.variance[0]},
                                                        {"solids_velocity_var_y", moments.variance[1]},
                                                        {"solids_velocity_var_z", moments.variance[2]},
                                                        {"granular_temperature", moments.temperature},
                                                        {"collisions", coll},
                                                        {"agglomerating_collisions", sticking},
                                                        {"parcel_steps", steps},
                                                        {"granular_temperature_subcell", theta_sub},
                                                        {"gas_vorticity", vorticity},
                                                        {"obstacle_mask", m_obstacle_mask}};
  if (counters.bonds_counted) {
    fields[NEW_BONDS] = new_bonds;
    fields[RECOLLISIONS] = recollisions;
  }
  out.appendFields(m_time, fields);
  m_particles->resetCounters();
  double mean_solids = 0.0;
  for (double s : solids) mean_solids += s;
  m_solids_fraction_samples.push_back(mean_solids / static_cast<double>(cells));
}

void Simulation::writeParcels(core::RunOutput& out) const {
  const particles::Parcels& parcels = m_particles->parcels();
  const std::size_t n = parcels.size();
  const std::vector<std::int64_t> labels = m_particles->agglomerateLabels();
  std::vector<double> ids(n), agglomerate(n, -1.0);
  for (std::size_t k = 0; k < n; ++k) {
    ids[k] = static_cast<double>(parcels.id()[k]);
    agglomerate[k] = static_cast<double>(labels[k]);
  }
  const agglomeration::AgglomerateStatistics stats = agglomerateStatistics(labels);
  out.appendParcels(m_time, {{"x", "m", parcels.x()},
                             {"y", "m", parcels.y()},
                             {"z", "m", parcels.z()},
                             {"u", "m/s", parcels.u()},
                             {"v", "m/s", parcels.v()},
                             {"w", "m/s", parcels.w()},
                             {"diameter", "m", parcels.diameter()},
                             {"id", "1", ids},
                             {"agglomerate", "1", agglomerate},
                             {"size_distribution", "1", stats.size_distribution}});
}

void Simulation::beginRun(core::RunOutput& out, const std::string& checkpoint) {
  const RunSettings& rs = m_case.run;
  const double dt = m_case.gas.time_step;
  m_schedule.end_step = std::lround(rs.end_time / dt);
  m_schedule.series_every = stepsIn(rs.series_interval, dt);
  m_schedule.fields_every = stepsIn(rs.sample_interval, dt);
  m_schedule.parcels_every = rs.parcel_snapshot_interval > 0 ? stepsIn(rs.parcel_snapshot_interval, dt) : 0;
  m_schedule.checkpoint_every = rs.checkpoint_interval > 0 ? stepsIn(rs.checkpoint_interval, dt) : 0;
  m_schedule.checkpoint = checkpoint;
  if (!out.resumed()) declareOutputs(out);
  if (m_schedule.parcels_every > 0) {
    // Every snapshot still to come is declared now: readers may watch the file from the first sample.
    const long first = out.resumed() ? static_cast<long>(m_gas_steps) + 1 : 0;
    out.planParcelSnapshots(snapshotTimes(first, m_schedule.end_step, m_schedule.parcels_every, dt),
                            PARCEL_COLUMNS);
  }
  m_wall_start = std::chrono::steady_clock::now();
  m_parcel_steps_at_start = m_parcel_steps;
  if (!out.resumed()) sample(out, 0);
  m_times = {};
}

void Simulation::sample(core::RunOutput& out, long step) {
  const RunSchedule& s = m_schedule;
  if (step % s.series_every == 0) writeSeries(out);
  if (step % s.fields_every == 0) writeFields(out);
  if (s.parcels_every > 0 && step % s.parcels_every == 0) writeParcels(out);
  if (step % s.series_every == 0 || step % s.fields_every == 0) out.flush();
}

void Simulation::runStep(core::RunOutput& out) {
  gasStep();
  core::Lap lap;
  const long step = static_cast<long>(m_gas_steps);
  if (step % m_schedule.series_every == 0) checkParcels();
  sample(out, step);
  if (!m_schedule.checkpoint.empty() && m_schedule.checkpoint_every > 0 && step % m_schedule.checkpoint_every == 0) {
    saveCheckpoint(m_schedule.checkpoint, out.written());
  }
  lap(m_times.output);
}

RunTotals Simulation::run(core::RunOutput& out, core::Progress* progress, const std::atomic<bool>& stop,
                          const std::string& checkpoint) {
  beginRun(out, checkpoint);
  while (static_cast<long>(m_gas_steps) < m_schedule.end_step && !stop.load()) {
    runStep(out);
    if (progress) progress->update(m_time, static_cast<long>(m_gas_steps), static_cast<long>(m_particles->parcels().size()));
  }
  if (progress) progress->done();
  core::Lap lap;
  if (!checkpoint.empty()) saveCheckpoint(checkpoint, out.written());
  lap(m_times.output);
  RunTotals t;
  t.simulated_time = m_time;
  t.wall_time = wallTime();
  const double elapsed = t.wall_time - m_wall_before;
  t.parcel_steps_per_second = elapsed > 0.0 ? (m_parcel_steps - m_parcel_steps_at_start) / elapsed : 0.0;
  t.times = m_times;
  t.gas_steps = m_gas_steps;
  t.particle_steps = m_particles->stepIndex();
  t.parcel_steps = m_parcel_steps;
  t.collisions = m_particles->counters().total_collisions;
  const std::size_t half = m_solids_fraction_samples.size() / 2;
  double sum = 0.0;
  for (std::size_t k = half; k < m_solids_fraction_samples.size(); ++k) sum += m_solids_fraction_samples[k];
  t.mean_solids_fraction =
      m_solids_fraction_samples.size() > half ? sum / (m_solids_fraction_samples.size() - half) : 0.0;
  return t;
}

}  // namespace riser::app
