#pragma once
// Kernel gradient correction, thesis (3.37-3.38):
//   grad^c W_ij = L_i grad_i W_ij,   L_i = [ sum_j V_j grad_i W_ij (x) (r_j - r_i) ]^{-1}
// (row k: the k-th gradient component; column l: the l-th component of r_ji). With it, the SPH
// gradient sum_j V_j (f_j - f_i) grad^c W_ij of a linear field is exact. Near the free surface and
// on isolated particles the matrix loses rank: where det M < kMinDeterminant the uncorrected
// gradient is kept (L = I). M is dimensionless and equals I on a full, regular neighbourhood, so
// the bound 0.1 accepts every particle with at least half a support of neighbours in each direction
// (a flat free surface gives det M ~ 0.5) and refuses splashes of a few particles.
#include <cmath>
#include <cstdint>

#include "solver/pair_loops.hpp"
#include "solver/terms/scheme_params.hpp"

namespace slamsph {

struct GradientCorrection {
  static constexpr double kMinDeterminant = 0.1;
  static constexpr FieldSet kFields{Field::GradientCorrection};
  double m00 = 0.0, m01 = 0.0, m10 = 0.0, m11 = 0.0;
  GradientCorrection(const Particles&, std::uint32_t, const SchemeParams&) {}
  void pair(const Particles&, const GradientPair& q) {
    const double v = q.vj;
    // r_j - r_i = -r_ij
    m00 -= v * q.gx * q.rx;
    m01 -= v * q.gx * q.ry;
    m10 -= v * q.gy * q.rx;
    m11 -= v * q.gy * q.ry;
  }
  void store(Particles& P, std::uint32_t i) const {
    const double det = m00 * m11 - m01 * m10;
    if (!(det >= kMinDeterminant) || !std::isfinite(det)) {
      P.L00[i] = 1.0;
      P.L01[i] = 0.0;
      P.L10[i] = 0.0;
      P.L11[i] = 1.0;
      return;
    }
    const double inv = 1.0 / det;
    P.L00[i] = m11 * inv;
    P.L01[i] = -m01 * inv;
    P.L10[i] = -m10 * inv;
    P.L11[i] = m00 * inv;
  }
};

}  // namespace slamsph
