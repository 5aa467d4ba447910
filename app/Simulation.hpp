#pragma once
/// \file The coupled run: gas steps, particle sub-steps (collide, push, walls, inject),
/// two-way coupling, sampling into the run output, blow-up detection and interruption.
/// The particle sub-steps are those of the selected ParticlePhase: DSMC (below) or
/// soft-sphere DEM (dem/DemPhase.hpp), with the same coupling and outputs.
///
/// One gas step of length Δt_g holds n = Δt_g/Δt_p particle sub-steps, each
///   sort by DSMC bin → collide (DSMC) → cohesive force → push in the frozen gas (exact
///   exponential drag, seed 000 Eq. 6) → walls/outlet → inlet,
/// after which the porosity (Eqs. 12–13) and the drag exchanged during the step (Eq. 3)
/// are handed to the gas, which then advances one implicit SIMPLEC step (Eqs. 1–5).

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "agglomeration/AgglomerateStatistics.hpp"
#include "app/Case.hpp"
#include "app/ParticlePhases.hpp"
#include "core/Progress.hpp"
#include "core/RunOutput.hpp"
#include "gas/GasPhase.hpp"

namespace riser::app {

/// The run went unphysical (NaN, runaway velocity, solver divergence); the message names
/// the step, the time and the cell or parcel.
class BlowUp : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Wall time of one invocation by part of the gas step, s (the particles' own stages:
/// particles::ParticlePhase::stageTimes()).
struct WallTimes {
  double particles = 0.0;  ///< the particle sub-steps and breaking stretched bonds
  double coupling = 0.0;   ///< porosity and interphase coupling handed to the gas
  double gas = 0.0;        ///< the gas step
  double output = 0.0;     ///< samples, snapshots, checkpoints and the runaway check
};

/// Headline numbers of a finished run (also written to summary.json).
struct RunTotals {
  double simulated_time = 0.0;  ///< s
  double wall_time = 0.0;       ///< s, summed over the run's invocations (restarts included)
  std::uint64_t gas_steps = 0;
  std::uint64_t particle_steps = 0;
  double parcel_steps = 0.0;             ///< Σ parcels over particle steps
  double parcel_steps_per_second = 0.0;  ///< of this invocation: its parcel steps over its wall time
  std::uint64_t collisions = 0;          ///< what they did: particles().counters()
  double mean_solids_fraction = 0.0;  ///< domain and time average over the second half of the samples
  WallTimes times;                    ///< of this invocation
};

class Simulation {
 public:
  explicit Simulation(Case& c);

  /// Runs until run.end_time or until `stop` becomes true; samples into `out`.
  /// Throws BlowUp (after the output got the last good sample).
  /// With `checkpoint` non-empty, a checkpoint is written there every
  /// run.checkpoint_interval, at the end, and when `stop` ends the run.
  RunTotals run(core::RunOutput& out, core::Progress* progress, const std::atomic<bool>& stop,
                const std::string& checkpoint = {});

  /// The parts of run(), for a driver that times its steps (bench/app/bench_coupled_step):
  /// beginRun() declares the outputs and writes the t = 0 sample (of a fresh output), then
  /// each runStep() advances one gas step and writes what the schedule says (samples, parcel
  /// snapshots, checkpoints to `checkpoint` when non-empty), as run() does.
  void beginRun(core::RunOutput& out, const std::string& checkpoint = {});
  void runStep(core::RunOutput& out);
  /// Wall time of this invocation by part, since beginRun().
  const WallTimes& wallTimes() const { return m_times; }

  /// Writes everything needed to continue bit-identically to `path` (atomically: a
  /// temporary file renamed), with the output's sample counts (app/Checkpoint.cpp). If it
  /// cannot be written (disk full), throws core::WriteError and leaves the previous one.
  void saveCheckpoint(const std::string& path, const core::ResumePoint& written) const;
  /// Restores a checkpoint written by saveCheckpoint() into this freshly built simulation
  /// of the same case; returns the sample counts to truncate the output to. A checkpoint
  /// that is truncated, damaged (a checksum fails) or of another version is core::BadFile.
  core::ResumePoint loadCheckpoint(const std::string& path);

  const particles::Parcels& parcels() const { return m_particles->parcels(); }
  const particles::ParcelBalance& balance() const { return m_particles->balance(); }
  /// The particle path (DSMC or DEM) the case selected.
  const particles::ParticlePhase& particles() const { return *m_particles; }
  double time() const { return m_time; }
  /// SIMPLEC convergence of the run's gas steps (restarts included).
  const gas::ConvergenceMonitor& gasConvergence() const { return m_gas->convergence(); }
  /// What the gas phase chose from the case (pressure solver, obstacles), for run.log.
  std::string gasSetupNote() const { return m_gas->setupNote(); }

 private:
  void gasStep();
  /// Writes the samples that gas step `step` is due (m_schedule) and flushes them.
  void sample(core::RunOutput& out, long step);
  /// Output intervals in gas steps, fixed by beginRun().
  struct RunSchedule {
    long end_step = 0, series_every = 1, fields_every = 1, parcels_every = 0, checkpoint_every = 0;
    std::string checkpoint;  ///< path of the checkpoint file, empty for none
  } m_schedule;
  double m_parcel_steps_at_start = 0.0;  ///< m_parcel_steps at beginRun()
  core::ResumePoint restoreCheckpoint(const std::string& path);
  void declareOutputs(core::RunOutput& out) const;
  void writeSeries(core::RunOutput& out);
  void writeFields(core::RunOutput& out);
  void writeParcels(core::RunOutput& out) const;
  void checkParcels() const;
  /// Name of the time series of the force on obstacle k along x or y (docs/output-format.md).
  static std::string obstacleSeries(std::size_t k, char component);
  /// Agglomerate statistics (eta, count, largest, mean size, P(A)) of the parcels in the
  /// domain, from their labels (particles::ParticlePhase::agglomerateLabels()).
  agglomeration::AgglomerateStatistics agglomerateStatistics(std::span<const std::int64_t> labels) const;
  mutable std::vector<std::size_t>
      m_label_count;  ///< scratch of agglomerateStatistics(), all zero between calls

  Case& m_case;
  const core::Grid& m_grid;
  std::unique_ptr<gas::GasPhase> m_gas;
  std::unique_ptr<particles::ParticlePhase> m_particles;  ///< collision.model dsmc | none | dem
  std::vector<double> m_porosity, m_beta, m_sx, m_sy;
  std::vector<double> m_obstacle_mask;  ///< per cell, 1 inside an obstacle (output field)
  gas::StepReport m_last_gas;
  double m_time = 0.0;
  std::uint64_t m_gas_steps = 0;
  double m_parcel_steps = 0.0;
  double m_wall_before = 0.0;  ///< wall seconds of the invocations before the last restart
  std::chrono::steady_clock::time_point m_wall_start = std::chrono::steady_clock::now();
  double wallTime() const {
    return m_wall_before +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - m_wall_start).count();
  }
  WallTimes m_times;         ///< of this invocation
  double m_max_speed = 0.0;  ///< runaway threshold, m/s
  std::vector<double> m_solids_fraction_samples;
};

}  // namespace riser::app
