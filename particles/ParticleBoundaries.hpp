#pragma once
/// \file What the sides of the domain do to parcels: periodic wrap, wall rebound (seed 000
/// Eq. 17), removal at the outlet, injection at the inlet, and the exact parcel balance
/// injected + initial = resident + exited.
///
/// Wall rebound: Eq. (17) v2 = -e_w v1 is applied to the wall-normal component; the
/// tangential components are kept (a smooth, frictionless wall). Reversing them too, as a
/// literal reading of Eq. (17) would, makes parcels sliding along a wall turn back at every
/// touch, which no wall does. The overshoot past the wall is mirrored and scaled by e_w.
///
/// The front and back faces of the slab (boundaries.front_back) are walls or periodic. A
/// sphere touches a face wall when its centre is a radius r = d/2 from it, so centres stay
/// in [r, depth - r] and rebound there by Eq. (17) with e_w; periodic faces wrap z into
/// [0, depth). A slab of one layer (depth <= d, oneLayer()) leaves no room across it: every
/// centre sits on the mid-plane z = depth/2, z never moves, and w is left to the collisions
/// and the drag, as in seed 000's pseudo-3D model (docs/dsmc.md, "Slab depth").

#include <hdf5.h>

#include <cstdint>
#include <vector>

#include "core/Boundaries.hpp"
#include "core/Grid.hpp"
#include "core/Random.hpp"
#include "particles/ParticleParams.hpp"
#include "particles/Parcels.hpp"

namespace riser::particles {

/// Cumulative parcel and real-mass balance.
struct ParcelBalance {
  std::uint64_t initial = 0;        ///< parcels placed at t = 0
  std::uint64_t injected = 0;       ///< parcels that entered through the inlet
  std::uint64_t exited_top = 0;     ///< parcels removed at the outlet
  std::uint64_t exited_bottom = 0;  ///< parcels that fell back through the inlet plane
  double mass_in = 0.0;             ///< real mass injected, kg
  double mass_out = 0.0;            ///< real mass removed (top and bottom), kg
  /// initial + injected - exited: must equal the resident count.
  std::uint64_t expectedResident() const { return initial + injected - exited_top - exited_bottom; }
  /// Checkpoint: the counts and masses as attributes of `group`.
  void save(hid_t group) const;
  static ParcelBalance restore(hid_t group);
};

/// True when the slab holds one layer of particles of diameter d (depth <= d): z is the
/// mid-plane and never moves (seed 000's pseudo-3D monolayer).
bool oneLayer(const core::Grid& grid, double diameter);

class ParticleBoundaries {
 public:
  ParticleBoundaries(const core::Grid& grid, const core::Boundaries& sides, const ParticleParams& particles);

  /// Wraps periodic sides, rebounds from walls, removes parcels that left through an open
  /// side. Parcels may have crossed at most one period per step (checked).
  void apply(Parcels& parcels);
  /// Adds the parcels entering through the bottom inlet during dt (random rounding of the
  /// expected number, Stream::Injection keyed by step).
  void inject(Parcels& parcels, double dt, std::uint64_t seed, std::uint64_t step);
  /// Places the `particles.initial` state uniformly (Stream::InitialParcels).
  void placeInitial(Parcels& parcels, std::uint64_t seed);

  const ParcelBalance& balance() const { return m_balance; }
  /// Ids of the parcels the last apply() removed.
  const std::vector<std::uint64_t>& removedIds() const { return m_removed_ids; }
  /// Continues a checkpointed run with its balance.
  void restoreBalance(const ParcelBalance& balance) { m_balance = balance; }
  /// Parcels entering per second through the inlet's cross-section width x depth (0 without
  /// an inlet): with a mass flux it grows with the depth, a number flux is the whole inlet's.
  double parcelRate() const;
  /// True when z is held on the mid-plane (oneLayer).
  bool planar() const { return m_planar; }
  /// Rebounds from the front and back walls since construction (a diagnostic, not saved).
  std::uint64_t faceWallHits() const { return m_face_hits; }

 private:
  core::Grid m_grid;
  core::Boundaries m_sides;
  ParticleParams m_particles;
  ParcelBalance m_balance;
  bool m_planar = true;
  double m_z_low = 0.0, m_z_high = 0.0;  ///< the centres' range across the depth (walls: [r, depth - r])
  std::uint64_t m_face_hits = 0;
  /// z of a parcel entering or placed at t = 0: the mid-plane, or uniform across the centres' range.
  double drawZ(core::RandomStream& rng) const;
  std::vector<std::uint8_t> m_leaving;
  std::vector<std::uint64_t> m_removed_ids;
};

}  // namespace riser::particles
