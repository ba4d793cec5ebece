#include "verification/suites/rigid_body/measure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "solver/simulation.hpp"
#include "verification/suites/common/observed_run.hpp"
#include "verification/suites/rigid_body/plan.hpp"

namespace slamsph::verification::rigid_body {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr auto kSolid = static_cast<std::uint8_t>(Phase::Solid);
constexpr auto kFluid = static_cast<std::uint8_t>(Phase::Fluid);
constexpr double kG = 9.81;

RunResult run(const CheckPlan& plan, const std::filesystem::path& run_dir,
              suites::Observer observe) {
  return suites::run_observed(plan.scene, run_dir, std::move(observe), plan.prepared);
}

// Distances between a sample of the body's particle pairs (every 7th against every 5th after
// it, in id order).
std::vector<double> body_distances(const Particles& P) {
  std::vector<std::pair<std::uint32_t, std::pair<double, double>>> pts;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.phase[i] == kSolid) pts.push_back({P.id[i], {P.x[i], P.y[i]}});
  std::sort(pts.begin(), pts.end());
  std::vector<double> d;
  for (std::size_t a = 0; a < pts.size(); a += 7)
    for (std::size_t b = a + 1; b < pts.size(); b += 5)
      d.push_back(std::hypot(pts[a].second.first - pts[b].second.first,
                             pts[a].second.second - pts[b].second.second));
  return d;
}

}  // namespace

FreeFallMeasure measure_free_fall(const std::filesystem::path& run_dir) {
  const CheckPlan plan = free_fall_in_empty_tank();
  const double dx = plan.scene.dx;
  FreeFallMeasure m;
  double t0 = 0.0, t = 0.0, vy = 0.0;
  const RunResult r = run(plan, run_dir, [&](const Simulation& sim) {
    if (sim.steps() == 0) {
      t0 = sim.time();
      return true;
    }
    t = sim.time() - t0;
    vy = sim.body()->keel_vy();
    const double exact = kFreeFallStartY - 0.5 * kG * t * t;
    const double e = std::abs(sim.body()->keel().y - exact) / dx;
    m.worst_position_error_dx = std::max(m.worst_position_error_dx, e);
    if ((sim.steps() - 1) % 15 == 0) {
      m.t.push_back(t);
      m.error_dx.push_back(std::max(e, 1e-18));
    }
    return suites::steps_remain(sim, kFreeFallSteps);
  });
  m.velocity_error = std::abs(vy + kG * t) / (kG * t);
  if (r.steps != kFreeFallSteps) m.worst_position_error_dx = m.velocity_error = kNaN;
  return m;
}

SpinMeasure measure_spin(const std::filesystem::path& run_dir) {
  const CheckPlan plan = spinning_body();
  SpinMeasure m{kNaN, kNaN};
  std::vector<double> d0;
  double t0 = 0.0;
  run(plan, run_dir, [&](const Simulation& sim) {
    if (sim.steps() == 0) {
      d0 = body_distances(sim.particles());
      t0 = sim.time();
    }
    if (suites::steps_remain(sim, kSpinSteps)) return true;
    const std::vector<double> d1 = body_distances(sim.particles());
    double worst = 0.0;
    for (std::size_t k = 0; k < d0.size(); ++k) worst = std::max(worst, std::abs(d1[k] - d0[k]));
    m.distance_error_dx = worst / plan.scene.dx;
    const double t = sim.time() - t0;
    m.angle_error = std::abs(sim.body()->state.theta - kSpinRate * t) / (kSpinRate * t);
    return false;
  });
  return m;
}

ForceBalanceMeasure measure_force_balance(const std::filesystem::path& run_dir) {
  ForceBalanceMeasure m;
  run(force_balance(), run_dir, [&](const Simulation& sim) {
    const Particles& Q = sim.particles();
    double fx = 0.0, fy = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < Q.size(); ++i) {
      if (Q.phase[i] != kFluid) continue;
      const double mass = Q.rho[i] / Q.psi[i];
      fx += mass * Q.ax[i];
      fy += mass * Q.ay[i];
      scale += mass * std::hypot(Q.ax[i], Q.ay[i]);
    }
    const RigidBody& body = *sim.body();
    m.imbalance = std::hypot(fx + body.force_x, fy + body.force_y) / scale;
    m.body_share = std::hypot(body.force_x, body.force_y) / scale;
    return false;  // the first evaluation is what is judged: no step
  });
  return m;
}

FloatingMeasure measure_floating(const std::filesystem::path& run_dir) {
  const CheckPlan plan = floating_wedge();
  FloatingMeasure m;
  m.end_time = plan.scene.run.end_time;
  m.dx = plan.scene.dx;
  double H0 = 0.0;
  run(plan, run_dir, [&](const Simulation& sim) {
    const RigidBody& body = *sim.body();
    if (sim.steps() == 0) {
      const double tb = std::tan(body.outline.deadrise), rho0 = plan.scene.fluid.rho0;
      m.draft = std::sqrt(body.mass.mass * tb / rho0);
      // The water displaced spreads over the tank: the level rises by A_sub / W
      // (incompressible), so the keel settles d - A_sub / W below the initial still level.
      m.settled = m.draft - body.mass.mass / rho0 / plan.scene.tank.width;
      H0 = sim.surface();
    } else if (sim.steps() % 20 == 0) {
      m.t.push_back(sim.time());
      m.depth.push_back(H0 - body.keel().y);
    }
    return true;
  });
  return m;
}

}  // namespace slamsph::verification::rigid_body
