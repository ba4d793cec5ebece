#pragma once
// Tait equation of state, thesis (3.33): p = (rho0 c0^2 / gamma) [ (rho / rho0)^gamma - 1 ].
#include <cmath>

namespace slamsph {

struct TaitEquationOfState {
  double rho0, c0, gamma;
  double B;  // rho0 c0^2 / gamma
  TaitEquationOfState(double rho0_, double c0_, double gamma_)
      : rho0(rho0_), c0(c0_), gamma(gamma_), B(rho0_ * c0_ * c0_ / gamma_) {}

  double pressure(double rho) const {
    const double s = rho / rho0;
    if (gamma == 7.0) {  // the thesis' exponent, without pow() on the hot path
      const double s2 = s * s, s4 = s2 * s2;
      return B * (s4 * s2 * s - 1.0);
    }
    return B * (std::pow(s, gamma) - 1.0);
  }
  // Inverse of (3.33), for setting up a hydrostatic initial state.
  double density(double p) const { return rho0 * std::pow(1.0 + p / B, 1.0 / gamma); }
};

}  // namespace slamsph
