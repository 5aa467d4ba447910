#pragma once
/// \file Counter-based random numbers (Random123 Philox4x64-10).
///
/// A RandomStream is addressed by (seed, stream, step, entity): the numbers it yields
/// depend only on that address, never on which thread asks or in which order, so a run
/// is bit-identical for any number of OpenMP threads. Creating one costs nothing (no
/// state beyond the address and a block of four outputs), so hot loops make one per
/// entity: `RandomStream rng(seed, Stream::CollisionPairs, step, cell);`.

#include <Random123/philox.h>

#include <cmath>
#include <cstdint>

#include "core/Constants.hpp"
#include "core/RandomStreams.hpp"

namespace riser::core {

class RandomStream {
 public:
  RandomStream(std::uint64_t seed, Stream stream, std::uint64_t step, std::uint64_t entity)
      : m_key{{seed, static_cast<std::uint64_t>(stream)}}, m_counter{{step, entity, 0, 0}} {}

  /// Raw 64 random bits.
  std::uint64_t bits() {
    if (m_used == 4) refill();
    return m_block.v[m_used++];
  }
  /// Uniform on the open interval (0, 1): never 0, so log(uniform()) is safe.
  double uniform() { return (static_cast<double>(bits() >> 11) + 0.5) * 0x1.0p-53; }
  /// Uniform on (lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Integer uniform on [0, n), n > 0 (Lemire's multiply-shift; bias < n / 2^64).
  std::uint64_t below(std::uint64_t n) {
    __extension__ using Wide = unsigned __int128;  // GCC/Clang extension, exact 64x64 -> 128
    return static_cast<std::uint64_t>((static_cast<Wide>(bits()) * n) >> 64);
  }
  /// Standard normal deviate (Box–Muller; the second deviate is kept for the next call).
  double normal() {
    if (m_has_spare) { m_has_spare = false; return m_spare; }
    const double r = std::sqrt(-2.0 * std::log(uniform()));
    const double phi = 2.0 * PI * uniform();
    m_spare = r * std::sin(phi);
    m_has_spare = true;
    return r * std::cos(phi);
  }

 private:
  using Philox = r123::Philox4x64;
  void refill() {
    m_block = Philox()(m_counter, m_key);
    ++m_counter.v[2];  // next block of the same address
    m_used = 0;
  }
  Philox::key_type m_key;
  Philox::ctr_type m_counter;
  Philox::ctr_type m_block{};
  int m_used = 4;
  bool m_has_spare = false;
  double m_spare = 0.0;
};

}  // namespace riser::core
