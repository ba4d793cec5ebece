#pragma once
// The manufactured problems of the temporal-order suite: the solver's own predictor-corrector steps
// (solver/time_integration.hpp for the fluid, RigidBody with a free MotionLaw for the body), called
// in the order Simulation::step() calls them, with rates from closed-form laws that depend on the
// state, so that every step sees the rates of the state it reached, and the exact solution is known.
//  - Fluid: every particle a harmonic oscillator a = -w^2 (r - c_i) about its own centre, and its
//    density relaxing, drho/dt = -k (rho - rho0). Shifting and the free-surface correction are off.
//  - Body: a spring on each coordinate of the centroid, F = -M w_x^2 (x - x_c), and
//    F = -M (w_y^2 (y - y_c) + g) (gravity cancelled), and a torsional spring T = -I w_r^2 theta.
// The method and the constants: verification/cases/temporal_order/README.md.
#include <vector>

namespace slamsph::verification::temporal_order {

inline constexpr double kEndTime = 1.0;          // T [s]
inline constexpr int kCoarseSteps = 100;         // N: the runs take N, 2N and 4N steps, dt = T / steps
inline constexpr double kPi = 3.14159265358979323846;
// Fluid.
inline constexpr double kFluidOmega = 2.0 * kPi;  // [rad/s]: one period in T
inline constexpr double kDensityRate = 3.0;       // k [1/s]
inline constexpr double kRho0 = 1000.0;           // [kg/m^3]
// Body.
inline constexpr double kBodyOmegaX = 2.0 * kPi, kBodyOmegaY = 3.0 * kPi, kBodyOmegaR = 1.5 * kPi;

// The errors at t = T of one run of `steps` steps: the largest over particles (fluid) of the
// distance |r - r_exact| and of |u - u_exact| and |rho - rho_exact|; for the body, the centroid's
// distance and speed errors, and the angle's and its rate's.
struct ErrorSample {
  int steps = 0;
  double dt = 0.0;
  double position = 0.0, velocity = 0.0;
  double density = 0.0;  // fluid only
  double angle = 0.0, angular_rate = 0.0;  // body only
};

ErrorSample fluid_run(int steps);
ErrorSample body_run(int steps);

// The runs at N, 2N, 4N steps.
std::vector<ErrorSample> fluid_runs();
std::vector<ErrorSample> body_runs();

}  // namespace slamsph::verification::temporal_order
