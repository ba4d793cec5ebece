#pragma once
// Particle shifting, thesis (3.41-3.43):
//   delta r_i = C sum_j (r_ij / |r_ij|^3) r0^2 u_cff dt,  r0 = (1/N) sum_j |r_ij|,  u_cff = |delta u_i|
// with r_ij = r_i - r_j (the shift pushes a particle away from crowded neighbours) and delta u_i of
// (3.40). C = 1 is the thesis' literal form; the default is 0.01 (see SchemeOptions). This term stores delta r_i / dt; the integrator multiplies by
// the step. Only fluid particles shift. It must follow VelocityAverage in a pass, whose store()
// writes the delta u it reads.
#include <cmath>
#include <cstdint>

#include "solver/pair_loops.hpp"
#include "solver/terms/scheme_params.hpp"

namespace slamsph {

struct ParticleShifting {
  double sx = 0.0, sy = 0.0, r_sum = 0.0, n = 0.0, coefficient;
  ParticleShifting(const Particles&, std::uint32_t, const SchemeParams& s)
      : coefficient(s.shifting_coefficient) {}
  static constexpr bool kUsesInvR3 = true;
  static constexpr FieldSet kFields{Field::Shifting, Field::VelocityAverage};  // reads delta u
  void pair(const Particles&, const KernelPair& q) {
    // Self and coincident particles have no direction and list entries beyond the support add
    // none: inv_r3 is zero for them, and they are not counted in r0.
    // The count and r0's sum go by the pass's 0/1 factor: GCC compiles a select here as a branch,
    // which the skin's entries (about 8 %, scattered) mispredict in a moving flow. Same sums.
    sx += q.rx * q.inv_r3;
    sy += q.ry * q.inv_r3;
    r_sum += q.inside * q.r;
    n += q.inside;
  }
  void store(Particles& P, std::uint32_t i) const {
    if (P.phase[i] != static_cast<std::uint8_t>(Phase::Fluid) || n == 0.0) {
      P.shift_x[i] = P.shift_y[i] = 0.0;
      return;
    }
    const double r0 = r_sum / n;
    // |delta u| by sqrt, not std::hypot: a velocity difference cannot overflow its square, and
    // glibc's hypot was 11 % of the kernel-sum pass (reports/performance.md).
    const double u_cff = std::sqrt(P.du_x[i] * P.du_x[i] + P.du_y[i] * P.du_y[i]);
    const double s = coefficient * r0 * r0 * u_cff;
    P.shift_x[i] = s * sx;
    P.shift_y[i] = s * sy;
  }
};

}  // namespace slamsph
