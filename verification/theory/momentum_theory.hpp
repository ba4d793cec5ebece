#pragma once
// Free fall of a wedge into calm water by von Kármán's momentum theory with Wagner's wetted width
// (von Kármán 1929, NACA TN 321; Wagner 1932, ZAMM 12): the body and its added mass share the
// momentum,
//   d/dt [ (M + m_a) V ] = M g,   m_a = rho pi c^2 / 2,   c = pi zeta / (2 tan b),   dzeta/dt = V,
// (or von Kármán's c = zeta / tan b, see WettedWidth)
// per unit depth, with zeta the keel's penetration below the still surface and V its downward
// speed; buoyancy is neglected (it is of order rho g zeta^2 / tan b, small in the first tens of
// milliseconds). Once c reaches the half-breadth (the knuckle), the added mass stops growing.
#include <vector>

namespace slamsph::verification {

struct FreeFallState {
  double t = 0.0;            // since contact [s]
  double penetration = 0.0;  // zeta [m]
  double velocity = 0.0;     // downward [m/s]
};

// How the wetted half-width grows with the penetration: Wagner's, with the water's pile-up
// (c = pi zeta / (2 tan b)), or von Kármán's, the still-water intersection (c = zeta / tan b).
// Their forces bracket the exact similarity solution's: von Kármán's is (2/pi)^2 of Wagner's.
enum class WettedWidth { Wagner, VonKarman };

struct FreeFallParameters {
  WettedWidth width = WettedWidth::Wagner;
  double mass = 0.0;      // per unit depth [kg/m]
  double deadrise = 0.0;  // [rad]
  double rho = 1000.0;    // [kg/m^3]
  double entry_speed = 0.0;  // V at contact [m/s]
  double gravity = 9.81;     // downward [m/s^2]
  double half_breadth = 1e300;  // c stops growing here [m]
};

// The solution sampled every dt_out from contact to t_end (GSL ODE integration, rk8pd with
// relative tolerance 1e-10).
std::vector<FreeFallState> momentum_theory_free_fall(const FreeFallParameters& p, double t_end,
                                                     double dt_out);

}  // namespace slamsph::verification
