#pragma once
// The prescribed smooth fields and their exact derivatives:
//   f = sin 2 pi x sin 2 pi y,  p = P0 f,
//   u = U (sin 2 pi x cos 2 pi y, cos 2 pi x sin 2 pi y),  div u = 4 pi U cos 2 pi x cos 2 pi y,
//   lap u = -8 pi^2 u, grad div u = -8 pi^2 u, so the viscous term of (3.35) in its limit
//   nu (lap u + 2 grad div u) (verification/cases/convergence/README.md) is -24 pi^2 nu u;
//   and the linear field 1 + 2x - 5y (gradient (2, -5)).
#include <cmath>

#include "verification/suites/convergence/plan.hpp"

namespace slamsph::verification::suites::convergence {

inline constexpr double kTwoPi = 2.0 * 3.14159265358979323846;

inline double field(double x, double y) { return std::sin(kTwoPi * x) * std::sin(kTwoPi * y); }
inline double field_dx(double x, double y) {
  return kTwoPi * std::cos(kTwoPi * x) * std::sin(kTwoPi * y);
}
inline double field_dy(double x, double y) {
  return kTwoPi * std::sin(kTwoPi * x) * std::cos(kTwoPi * y);
}
inline double velocity_divergence(double x, double y) {
  return 2.0 * kTwoPi * kU * std::cos(kTwoPi * x) * std::cos(kTwoPi * y);
}

// nu (lap u + 2 grad div u) = viscous_rate_factor() * u.
inline constexpr double viscous_rate_factor() { return -6.0 * kTwoPi * kTwoPi * kNu; }

inline double linear_field(double x, double y) { return 1.0 + 2.0 * x - 5.0 * y; }
inline constexpr double kLinearDx = 2.0, kLinearDy = -5.0;

}  // namespace slamsph::verification::suites::convergence
