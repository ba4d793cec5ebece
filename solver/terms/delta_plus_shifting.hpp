#pragma once
// The particle shifting of delta+-SPH (Sun, Colagrossi, Marrone & Zhang 2017, Comput. Methods
// Appl. Mech. Engrg. 315, 25-49), applied to the positions once per step (in the corrector):
//   delta r_i = -CFL Ma (2h)^2 sum_j [1 + R (W_ij / W(dx))^n] grad_i W_ij V_j,  R = 0.2, n = 4,
// with CFL Ma = U dt / h (dt = CFL h / c0, Ma = U / c0). This term stores delta r_i / dt =
// -U (2h)^2 / h sum_j [...] grad W V_j (SchemeParams::delta_plus_shift = -U (2h)^2 / h, U = c0 / 10,
// the speed the WCSPH rule c0 = 10 U sizes c0 for); the integrator multiplies by the step.
// The sum is over every neighbour (walls and the body push the fluid off as its own particles do).
// Free surface (Sun et al. 2017, after Marrone et al. 2010): lambda_i, the smaller eigenvalue of
// M_i = sum_j V_j grad_i W_ij (x) r_ji (1 in the bulk), sorts the fluid particles: lambda < 0.4 on
// the surface, no shift; 0.4 <= lambda <= 0.75 near it, only the part tangent to the surface,
// (I - n n) delta r; the full shift beyond. The normal is n = -sum grad W V_j / |...| (pointing out
// of the fluid), where Sun et al. take the renormalised gradient of lambda: a departure that
// needs no further pass and gives the same direction on a flat or gently curved surface.
#include <cmath>
#include <cstdint>

#include "solver/pair_loops.hpp"
#include "solver/terms/scheme_params.hpp"

namespace slamsph {

struct DeltaPlusShifting {
  static constexpr bool kUsesKernelValue = true;
  static constexpr FieldSet kFields{Field::Shifting};
  static constexpr double kR = 0.2;               // Sun et al. (2017)
  static constexpr double kSurface = 0.4;         // lambda below: on the free surface
  static constexpr double kNearSurface = 0.75;    // lambda below: near it
  double inv_w_dx, coefficient;
  double sx = 0.0, sy = 0.0, nx = 0.0, ny = 0.0, m00 = 0.0, m01 = 0.0, m10 = 0.0, m11 = 0.0;
  DeltaPlusShifting(const Particles&, std::uint32_t, const SchemeParams& s)
      : inv_w_dx(1.0 / s.kernel_at_dx), coefficient(s.delta_plus_shift) {}
  void pair(const Particles&, const GradientPair& q) {
    const double v = q.vj;
    const double ratio = q.w * inv_w_dx, ratio2 = ratio * ratio;
    const double f = (1.0 + kR * ratio2 * ratio2) * v;  // n = 4
    sx += f * q.wx;
    sy += f * q.wy;
    nx += v * q.wx;
    ny += v * q.wy;
    m00 -= v * q.wx * q.rx;
    m01 -= v * q.wx * q.ry;
    m10 -= v * q.wy * q.rx;
    m11 -= v * q.wy * q.ry;
  }
  // The smaller eigenvalue of the symmetric part of M.
  double lambda() const {
    const double a = m00, d = m11, b = 0.5 * (m01 + m10);
    return 0.5 * (a + d) - std::sqrt(0.25 * (a - d) * (a - d) + b * b);
  }
  void store(Particles& P, std::uint32_t i) const {
    double dx = coefficient * sx, dy = coefficient * sy;
    const double l = lambda();
    if (P.phase[i] != static_cast<std::uint8_t>(Phase::Fluid) || !(l >= kSurface)) {
      dx = dy = 0.0;
    } else if (l <= kNearSurface) {
      const double norm = std::hypot(nx, ny);
      if (norm > 0.0) {
        const double ex = -nx / norm, ey = -ny / norm, dn = dx * ex + dy * ey;
        dx -= dn * ex;
        dy -= dn * ey;
      }
    }
    P.shift_x[i] = dx;
    P.shift_y[i] = dy;
  }
};

}  // namespace slamsph
