#include "dsmc/drag/DiFelice.hpp"

#include <cmath>

#include "core/Constants.hpp"

namespace riser::dsmc {

double DiFelice::coefficient(const DragInput& in) const {
  const double eps = in.porosity;
  const double re = eps * in.reynolds();  // superficial Reynolds number
  // Re -> 0: c_d0 |U| -> 23.04 mu / (rho d eps) and delta -> 3.7, so D -> 0.96 (3 pi mu d)
  // eps^(1 - 3.7); use that limit at zero slip, where Eq. (8) is 0 * infinity.
  if (re < 1e-300) return 0.96 * stokesCoefficient(in) * std::exp((1.0 - 3.7) * in.log_porosity);
  const double sqrt_cd = 0.63 + 4.8 / std::sqrt(re);                       // seed 000 Eq. (8)
  const double cd = sqrt_cd * sqrt_cd;
  const double lg = 1.5 - std::log(re) * 0.43429448190325182;             // 1.5 - log10(Re)
  const double delta = 3.7 - 0.65 * std::exp(-0.5 * lg * lg);              // seed 000 Eq. (10)
  // seed 000 Eq. (7) with prefactor pi/8 (errata): F = (pi/8) cd rho d^2 |U| U eps^-delta,
  // U = eps (u_g - v)  =>  D = (pi/8) cd rho d^2 eps^2 |u_g - v| eps^-delta.
  // eps^(2 - delta) as exp((2 - delta) ln eps): one exp/log instead of pow, exact at eps = 1.
  const double voidage = in.log_porosity < 0.0 ? std::exp((2.0 - delta) * in.log_porosity) : 1.0;
  return core::PI / 8.0 * cd * in.gas_density * in.diameter * in.diameter * in.slip * voidage;
}

std::unique_ptr<DragLaw> DiFelice::make(const core::Node&) { return std::make_unique<DiFelice>(); }

}  // namespace riser::dsmc
