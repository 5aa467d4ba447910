#pragma once
/// \file Equation of motion of the parcels, seed 000 Eq. (6), integrated exactly over a
/// step with the drag coefficient frozen, and the drag momentum they exchange with the gas.
///
///   m dv/dt = D (u_g - v) + m g - V_p grad p + F_v,   D from the drag law (F = D (u_g - v)).
/// With k = D/m and a = g - V_p grad p / m + F_v / m frozen over dt, the exact solution is
///   v(dt) = v + [k (u_g - v) + a] dt phi1(k dt),  x(dt) = x + v dt + [k (u_g - v) + a] dt^2 phi2(k dt),
///   phi1(z) = (1 - e^-z)/z,  phi2(z) = (z - 1 + e^-z)/z^2,
/// stable and accurate for dt >> tau_p = m/D (tau_p ~ 5 us at 1 um; the seed's particle step
/// is 1e-7 s, its gas step 1e-5 s). The out-of-plane component w feels no gas velocity and
/// no body force, only drag towards 0 (the gas is depth-averaged and has no w), so
/// z(dt) = z + w dt phi1(k dt) exactly. In a slab of one layer z is the mid-plane and is not
/// moved (DepthMotion::Pinned); w still relaxes and takes part in the collisions.

#include <Eigen/Core>

#include <memory>
#include <span>
#include <vector>

#include "particles/GasSampler.hpp"
#include "particles/Parcels.hpp"
#include "particles/drag/DragLaw.hpp"
#include "gas/GasField.hpp"

namespace riser::particles {

/// Drag exchanged with the gas per gas cell, summed over real particles and sub-steps.
/// The gas receives exactly minus the parcels' drag impulse (seed 000 Eq. 3, Newton's third law).
struct DragExchange {
  std::vector<double> impulse_x, impulse_y;    ///< sum of W J_drag received by the parcels, N s
  std::vector<double> pressure_x, pressure_y;  ///< sum of W (-V_p grad p) dt on the parcels, N s (diagnostic)
  double time = 0.0;                         ///< accumulated particle time, s
  void resize(std::size_t cells);
  void reset();
  /// Total x and y drag impulse over the domain, N s.
  Eigen::Vector2d total() const;
  /// Total impulse of the pressure-gradient force on the parcels, N s.
  Eigen::Vector2d totalPressure() const;
  /// Force per unit volume on the gas, f = s - beta u_g, per cell of volume cell_volume
  /// (seed 000 Eq. 3): beta = 0, s = -sum W J / (V t), exactly minus what the particles
  /// received. (A form implicit in u_g, beta = sum W D / V with s = sum W D v / V, was removed:
  /// linearised about the sub-step start while the parcels relax exactly, it did not conserve
  /// momentum; issue #18, item 12.)
  void gasCoupling(double cell_volume, std::span<double> beta, std::span<double> s_x,
                   std::span<double> s_y) const;
};

/// phi1(z) = (1 - e^-z)/z and phi2(z) = (z - 1 + e^-z)/z^2, accurate for all z >= 0.
double phi1(double z);
double phi2(double z);

/// Whether the step moves z (a slab deeper than one layer) or holds it (one layer, oneLayer()).
enum class DepthMotion { Pinned, Free };

class ParticleMotion {
 public:
  /// gravity: acceleration vector in the plane, m/s^2 (riser: (0, -9.80665)).
  ParticleMotion(std::unique_ptr<DragLaw> drag, Eigen::Vector2d gravity, DepthMotion depth = DepthMotion::Pinned);

  /// Advances every parcel over dt in the frozen gas and adds the exchanged drag to `exchange`
  /// (per gas cell of the parcel at the start of the step). `parcels` must be sorted (the
  /// loop runs over cells so that each cell's sum has one owner and a fixed order).
  /// `extra_force` (optional, size 2 * parcels, N per real particle, x then y interleaved)
  /// is added to the frozen force (the cohesive F_v).
  void advance(Parcels& parcels, const gas::GasFieldView& gas, double dt, DragExchange& exchange,
               std::span<const double> extra_force = {});

  const DragLaw& drag() const { return *m_drag; }
  Eigen::Vector2d gravity() const { return m_gravity; }

 private:
  /// Per-thread work arrays for one cell's parcels (gas samples, slip, D, and each
  /// parcel's share of the exchange before the cell's in-order sum).
  struct CellScratch {
    std::vector<double> ug_x, ug_y, grad_x, grad_y, slip, drag, c_jx, c_jy;
    std::vector<double> inv_m;  ///< 1 / m of each parcel
    /// A monodisperse phase's diameter, density and weight repeated n times: the loops read
    /// them from L1 instead of streaming three parcel arrays from memory.
    std::vector<double> same_d, same_rho, same_weight;
    void fit(std::size_t n);
  };
  /// What one cell gives the gas (DragExchange's fields for that cell).
  struct CellTotals {
    double jx, jy, px, py;
  };
  /// No drag and no pressure gradient: free flight under gravity, x += v dt + g dt^2/2,
  /// v += g dt, which is advanceCell at D = 0 (phi1 = 1, phi2 = 1/2) without its gas
  /// samples and drag call. Nothing is exchanged with the gas.
  void advanceBallistic(Parcels& parcels, double dt) const;
  /// Advances the n parcels from begin (one gas cell) in three vectorisable passes:
  /// gas samples and slip, one batch drag call, the exponential update with the sums.
  CellTotals advanceCell(Parcels& parcels, std::size_t begin, std::size_t n, const GasCellStencil& gas,
                         double porosity, double dt, std::span<const double> extra_force,
                         CellScratch& scratch) const;

  std::unique_ptr<DragLaw> m_drag;
  bool m_no_drag = false;  ///< the law exerts no force: with a uniform pressure, advanceBallistic
  Eigen::Vector2d m_gravity;
  DepthMotion m_depth;
  GasSampler m_sampler;  ///< the frozen gas of the current step
  std::vector<CellScratch> m_scratch;  ///< one per OpenMP thread; grows, never shrinks
};

}  // namespace riser::particles
