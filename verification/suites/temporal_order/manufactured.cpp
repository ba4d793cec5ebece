#include "verification/suites/temporal_order/manufactured.hpp"

#include <algorithm>
#include <cmath>

#include "solver/particles.hpp"
#include "solver/rigid_body.hpp"
#include "solver/scene.hpp"
#include "solver/time_integration.hpp"
#include "solver/wedge_geometry.hpp"

namespace slamsph::verification::temporal_order {

namespace {

// One undamped oscillator coordinate: q(t) = c + A cos(w t) + (V / w) sin(w t).
struct Oscillation {
  double centre, amplitude, speed, omega;
  double q(double t) const {
    return centre + amplitude * std::cos(omega * t) + speed / omega * std::sin(omega * t);
  }
  double dq(double t) const {
    return -amplitude * omega * std::sin(omega * t) + speed * std::cos(omega * t);
  }
};

// The fluid particles: x and y of each, with different amplitudes and phases (one coordinate
// starts displaced, the other moving, so that the phase error never vanishes in both at once).
struct FluidParticle {
  Oscillation x, y;
  double rho_start;
};

std::vector<FluidParticle> fluid_particles() {
  const double w = kFluidOmega;
  return {{{0.0, 0.10, 0.00, w}, {0.0, 0.00, 0.30, w}, 1010.0},
          {{0.5, 0.05, 0.20, w}, {0.2, -0.08, 0.00, w}, 995.0},
          {{1.0, 0.00, -0.4, w}, {0.4, 0.12, 0.10, w}, 1003.0},
          {{1.5, -0.1, 0.10, w}, {0.6, 0.03, -0.25, w}, 1020.0}};
}

// The manufactured rates of the particles' current state (what Scheme::evaluate does in a run).
void fluid_rates(Particles& P, const std::vector<FluidParticle>& f) {
  const double w2 = kFluidOmega * kFluidOmega;
  for (std::size_t i = 0; i < P.size(); ++i) {
    P.ax[i] = -w2 * (P.x[i] - f[i].x.centre);
    P.ay[i] = -w2 * (P.y[i] - f[i].y.centre);
    P.drho[i] = -kDensityRate * (P.rho[i] - kRho0);
  }
}

// A free wedge with rotation, its particles alone (the body's mass properties come from them).
Scene free_wedge() {
  Scene s;
  s.name = "temporal_order_body";
  s.wedge.emplace();
  s.dx = 0.02;
  s.gravity = -9.81;
  s.wedge->geometry.deadrise_deg = 30.0;
  s.wedge->geometry.breadth = 0.4;
  s.wedge->geometry.height = 0.2;
  s.wedge->motion.kind = MotionKind::FreeFall;
  s.wedge->motion.velocity = 0.0;
  s.wedge->motion.rotation = true;
  return s;
}

// The manufactured load of the body's current state about the spring centre c.
BodyLoad body_load(const RigidBody& b, const Point2& c, double gravity) {
  const double M = b.mass.mass, I = b.mass.inertia;
  return {-M * kBodyOmegaX * kBodyOmegaX * (b.state.x - c.x),
          -M * (kBodyOmegaY * kBodyOmegaY * (b.state.y - c.y) + gravity),
          -I * kBodyOmegaR * kBodyOmegaR * b.state.theta};
}

std::vector<ErrorSample> runs(ErrorSample (*run)(int)) {
  std::vector<ErrorSample> out;
  for (int m = 1; m <= 4; m *= 2) out.push_back(run(m * kCoarseSteps));
  return out;
}

}  // namespace

ErrorSample fluid_run(int steps) {
  const std::vector<FluidParticle> f = fluid_particles();
  Particles P;
  for (const FluidParticle& p : f) P.add(p.x.q(0.0), p.y.q(0.0), p.rho_start, Phase::Fluid);
  P.allocate_scratch(FieldSet{});
  for (std::size_t i = 0; i < P.size(); ++i) P.vx[i] = f[i].x.dq(0.0), P.vy[i] = f[i].y.dq(0.0);
  const CorrectionWeights off;  // no free-surface correction (epsilon 0), no shifting
  const double dt = kEndTime / steps;
  // Simulation::step(): the rates at t^n, predict (store_step_start, predictor_half_step), the
  // rates at the half step, correct (corrector_full_step).
  for (int n = 0; n < steps; ++n) {
    fluid_rates(P, f);
    store_step_start(P);
    predictor_half_step(P, dt, off);
    fluid_rates(P, f);
    corrector_full_step(P, dt, off);
  }
  ErrorSample e;
  e.steps = steps;
  e.dt = dt;
  const double T = steps * dt;
  for (std::size_t i = 0; i < P.size(); ++i) {
    e.position = std::max(e.position, std::hypot(P.x[i] - f[i].x.q(T), P.y[i] - f[i].y.q(T)));
    e.velocity = std::max(e.velocity, std::hypot(P.vx[i] - f[i].x.dq(T), P.vy[i] - f[i].y.dq(T)));
    const double rho = kRho0 + (f[i].rho_start - kRho0) * std::exp(-kDensityRate * T);
    e.density = std::max(e.density, std::abs(P.rho[i] - rho));
  }
  return e;
}

ErrorSample body_run(int steps) {
  const Scene s = free_wedge();
  Particles P;
  for (const Point2& b : wedge_particles(wedge_outline(s.wedge->geometry), s.dx, s.wedge->geometry.layers))
    P.add_body(1.0 + b.x, 1.0 + b.y, b.x, b.y, s.fluid.rho0);
  RigidBody body(s, P, 0.0, 0.0);
  const Point2 c{body.state.x, body.state.y};  // the springs' centre: the centroid at rest
  const Oscillation x{c.x, 0.05, 0.0, kBodyOmegaX}, y{c.y, 0.0, 0.3, kBodyOmegaY};
  const Oscillation theta{0.0, 0.1, 0.5, kBodyOmegaR};
  body.state = {x.q(0.0), y.q(0.0), x.dq(0.0), y.dq(0.0), theta.q(0.0), theta.dq(0.0)};
  const double dt = kEndTime / steps;
  // Simulation::step() for a free body: the load at t^n, predict, the load at the half step,
  // correct.
  for (int n = 0; n < steps; ++n) {
    const double t = n * dt;
    body.set_load(body_load(body, c, s.gravity));
    body.predict(t, dt);
    body.set_load(body_load(body, c, s.gravity));
    body.correct(t, dt);
  }
  ErrorSample e;
  e.steps = steps;
  e.dt = dt;
  const double T = steps * dt;
  const BodyState& b = body.state;
  e.position = std::hypot(b.x - x.q(T), b.y - y.q(T));
  e.velocity = std::hypot(b.vx - x.dq(T), b.vy - y.dq(T));
  e.angle = std::abs(b.theta - theta.q(T));
  e.angular_rate = std::abs(b.omega - theta.dq(T));
  return e;
}

std::vector<ErrorSample> fluid_runs() { return runs(&fluid_run); }
std::vector<ErrorSample> body_runs() { return runs(&body_run); }

}  // namespace slamsph::verification::temporal_order
