#include "verification/suites/rigid_body_suite.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "solver/rigid_body.hpp"
#include "solver/scene.hpp"
#include "solver/simulation.hpp"
#include "solver/tank_geometry.hpp"
#include "solver/version.hpp"
#include "solver/wedge_geometry.hpp"
#include "verification/suites/common/suite_support.hpp"

namespace slamsph::verification {

namespace {

constexpr auto kSolid = static_cast<std::uint8_t>(Phase::Solid);
constexpr auto kFluid = static_cast<std::uint8_t>(Phase::Fluid);

// A free-falling wedge scene (no tank walls are built by the suites that supply their own
// particles).
Scene free_wedge(double dx) {
  Scene s;
  s.name = "rigid_body";
  s.kind = SceneKind::Wedge;
  s.dx = dx;
  s.tank.width = 2.0;
  s.tank.height = 2.0;
  s.tank.water_depth = 1.0;
  s.wedge.deadrise_deg = 30.0;
  s.wedge.breadth = 0.4;
  s.wedge.height = 0.2;
  s.motion.kind = MotionKind::FreeFall;
  s.motion.velocity = 0.0;
  s.fluid.c0 = 20.0;
  s.output.snapshot_interval = 0.0;
  return s;
}

// The wedge's particles alone, keel at (keel_x, keel_y).
Particles body_only(const Scene& s, double keel_x, double keel_y) {
  Particles P;
  for (const Point2& b : wedge_particles(wedge_outline(s.wedge), s.dx, s.wedge.layers))
    P.add_body(keel_x + b.x, keel_y + b.y, b.x, b.y, s.fluid.rho0);
  return P;
}

// Free fall in an empty tank: with no fluid the only load is gravity, and the predictor-corrector
// is exact for a constant acceleration, so y_keel(t) = y0 - g t^2 / 2 to round-off.
void free_fall_in_empty_tank(suites::MetricBook& book, SuiteResults& r) {
  Scene s = free_wedge(0.02);
  s.gravity = -9.81;
  s.wedge.drop_height = 0.5;  // contact at sqrt(2 a / g); the run stays well above it
  const double y0 = 1.5;
  Simulation sim(s, body_only(s, 1.0, y0), Box{-1, -3, 3, 3});
  const double t0 = sim.time();
  double worst = 0.0;
  Series err{"|y - (y0 - g t^2/2)| / dx", {}, {}, "lines"};
  for (int k = 0; k < 1500; ++k) {
    sim.step();
    const double t = sim.time() - t0;
    const double exact = y0 - 0.5 * 9.81 * t * t;
    const double e = std::abs(sim.body()->keel().y - exact) / s.dx;
    worst = std::max(worst, e);
    if (k % 15 == 0) {
      err.x.push_back(t);
      err.y.push_back(std::max(e, 1e-18));
    }
  }
  book.record("free fall, empty tank", "free_fall_position_error", worst);
  const double t = sim.time() - t0;
  book.record("free fall, empty tank", "free_fall_velocity_error",
              std::abs(sim.body()->keel_vy() + 9.81 * t) / (9.81 * t));
  Figure f;
  f.name = "free_fall_error";
  f.title = "Free fall in an empty tank: keel position against g t^2 / 2";
  f.xlabel = "t [s]";
  f.ylabel = "error / dx";
  f.logy = true;
  f.series.push_back(err);
  f.caption = "The body's position error stays at round-off: the predictor-corrector integrates "
              "a constant acceleration exactly.";
  r.figures.push_back(f);
}

// A spinning body keeps its particle distances: rigid placement R(theta) (b - c) at every step.
void spinning_body_keeps_its_shape(suites::MetricBook& book) {
  Scene s = free_wedge(0.02);
  s.gravity = 0.0;
  s.motion.rotation = true;
  s.motion.angular_velocity = 3.0;
  Simulation sim(s, body_only(s, 1.0, 1.0), Box{-1, -1, 3, 3});
  auto distances = [&] {
    const Particles& P = sim.particles();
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
  };
  const std::vector<double> d0 = distances();
  const double t0 = sim.time();
  for (int k = 0; k < 1000; ++k) sim.step();
  const std::vector<double> d1 = distances();
  double worst = 0.0;
  for (std::size_t k = 0; k < d0.size(); ++k) worst = std::max(worst, std::abs(d1[k] - d0[k]));
  book.record("spinning body", "rotation_distance_error", worst / s.dx);
  const double t = sim.time() - t0;
  book.record("spinning body", "rotation_angle_error",
              std::abs(sim.body()->state.theta - 3.0 * t) / (3.0 * t));
}

// Newton's third law between fluid and body: without gravity, walls, viscosity or gradient
// correction the fluid-fluid pressure pairs of (3.35) cancel exactly in the fluid's total force,
// so sum_i m_i a_i over the fluid must equal minus the force on the body, to round-off.
void fluid_body_force_balance(suites::MetricBook& book) {
  Scene s = free_wedge(0.01);
  s.gravity = 0.0;
  s.scheme.gradient_correction = false;
  s.scheme.viscosity = false;
  s.scheme.shifting = false;
  s.scheme.free_surface_correction = false;
  const WedgeOutline outline = wedge_outline(s.wedge);
  Particles P;
  std::mt19937 rng(1993);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  // A block of water 0.6 m x 0.2 m with a disturbed density (so every pressure differs), and the
  // wedge's keel dipped 3 cm into it; water particles inside the wedge are left out.
  const double keel_x = 0.3, keel_y = 0.17, b = outline.deadrise;
  s.tank.water_depth = 0.2;
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 60; ++i) {
      const double x = (i + 0.5) * s.dx, y = (j + 0.5) * s.dx;
      const double lx = x - keel_x, ly = y - keel_y;
      const bool inside = ly * std::cos(b) - std::abs(lx) * std::sin(b) > -0.5 * s.dx;
      if (!inside) P.add(x, y, 1000.0 * (1.0 + 0.002 * u(rng)), Phase::Fluid);
    }
  for (const Point2& q : wedge_particles(outline, s.dx, 0))
    P.add_body(keel_x + q.x, keel_y + q.y, q.x, q.y, 1000.0 * (1.0 + 0.002 * u(rng)));
  Simulation sim(s, P, Box{-0.5, -0.5, 1.1, 0.9});
  const Particles& Q = sim.particles();
  double fx = 0.0, fy = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < Q.size(); ++i) {
    if (Q.phase[i] != kFluid) continue;
    const double m = Q.rho[i] / Q.psi[i];
    fx += m * Q.ax[i];
    fy += m * Q.ay[i];
    scale += m * std::hypot(Q.ax[i], Q.ay[i]);
  }
  const Body& body = *sim.body();
  const double imbalance = std::hypot(fx + body.force_x, fy + body.force_y);
  book.record("fluid-body force balance", "momentum_exchange_imbalance", imbalance / scale);
  // The test is not vacuous: the body does feel a force comparable with the fluid's forces.
  book.record("fluid-body force balance", "momentum_exchange_body_share",
              std::hypot(body.force_x, body.force_y) / scale);
}

// A body lighter than water, released at rest with its keel at the surface, settles where its
// weight equals the weight of the water it displaces: submerged area d^2 / tan(b) = M / rho.
void floating_body_settles_at_archimedes_draft(suites::MetricBook& book, SuiteResults& r) {
  Scene s = free_wedge(0.02);
  s.gravity = -9.81;
  s.tank.width = 1.0;
  s.tank.height = 0.8;
  s.tank.water_depth = 0.4;
  s.motion.body_density = 300.0;
  s.wedge.drop_height = 0.0;
  s.run.end_time = 3.0;
  Simulation sim(s);
  const Body& body = *sim.body();
  const double tb = std::tan(body.outline.deadrise);
  const double draft = std::sqrt(body.mass.mass * tb / s.fluid.rho0);
  // The water displaced spreads over the tank: the level rises by A_sub / W (incompressible), so
  // the keel settles d - A_sub / W below the initial still level.
  const double settled = draft - body.mass.mass / s.fluid.rho0 / s.tank.width;
  const double H0 = sim.surface();
  Series z{"SPH keel depth below the initial level", {}, {}, "lines"};
  Series zt{"Archimedes: d - A_sub / W", {}, {}, "lines"};
  std::vector<double> t, depth;
  while (sim.time() < s.run.end_time) {
    const Health h = sim.step();
    if (!h.ok()) break;
    if (sim.steps() % 20 != 0) continue;
    t.push_back(sim.time());
    depth.push_back(H0 - body.keel().y);
  }
  for (std::size_t k = 0; k < t.size(); k += 3) {
    z.x.push_back(t[k]);
    z.y.push_back(depth[k]);
    zt.x.push_back(t[k]);
    zt.y.push_back(settled);
  }
  // Mean over the last 1.5 s (one and a half heave periods), and the decay of the oscillation:
  // rms deviation from that mean over the last second against the first second.
  auto window = [&](double a, double b, double centre, double& mean_out) {
    double sum = 0.0, sum2 = 0.0;
    int n = 0;
    for (std::size_t k = 0; k < t.size(); ++k)
      if (t[k] >= a && t[k] <= b) sum += depth[k], ++n;
    mean_out = n > 0 ? sum / n : std::nan("");
    const double c = std::isnan(centre) ? mean_out : centre;
    for (std::size_t k = 0; k < t.size(); ++k)
      if (t[k] >= a && t[k] <= b) sum2 += (depth[k] - c) * (depth[k] - c);
    return n > 0 ? std::sqrt(sum2 / n) : std::nan("");
  };
  double mean = 0.0, unused = 0.0;
  window(s.run.end_time - 1.5, s.run.end_time, std::nan(""), mean);
  const double first = window(0.0, 1.0, settled, unused);
  const double last = window(s.run.end_time - 1.0, s.run.end_time, settled, unused);
  book.record("floating wedge", "archimedes_draft_error_dx", std::abs(mean - settled) / s.dx);
  book.record("floating wedge", "archimedes_heave_decay", last / first);
  Figure f;
  f.name = "archimedes_draft";
  f.title = "A wedge of 300 kg/m^3 released at the surface: draft against Archimedes";
  f.xlabel = "t [s]";
  f.ylabel = "draft [m]";
  f.series = {z, zt};
  f.caption = "The keel's depth below the initial still level; it should oscillate about, and "
              "settle at, the depth where the displaced water weighs as much as the body.";
  r.figures.push_back(f);
  r.notes.push_back("Floating wedge: deadrise 30°, breadth 0.4 m, 300 kg/m^3, tank 1.0 m x 0.4 m "
                    "deep at dx = 20 mm, released at rest with the keel at the surface. Archimedes: "
                    "draft " + format_significant(draft) + " m below the risen level, keel " +
                    format_significant(settled) + " m below the initial level; SPH mean over the "
                    "last 1.5 s " + format_significant(mean) + " m; heave rms about it, last second "
                    "against first: " + format_significant(last / first) + ".");
}

}  // namespace

SuiteResults run_rigid_body_suite(const std::filesystem::path& metrics_file) {
  suites::WallClock clock;
  suites::MetricBook book(metrics_file);
  SuiteResults r;
  r.suite = "rigid_body";
  r.title = "The body on its own: free fall, rigid rotation, force balance, floating";
  r.code_version = code_version();
  r.notes.push_back(
      "Checks of the fluid-solid coupling that need no reference data: a free fall in an empty "
      "tank (exact for a constant acceleration), a spinning body (rigid placement), Newton's third "
      "law between water and body, and a light wedge floating at the draft Archimedes predicts.");
  free_fall_in_empty_tank(book, r);
  spinning_body_keeps_its_shape(book);
  fluid_body_force_balance(book);
  floating_body_settles_at_archimedes_draft(book, r);
  r.verdicts = book.finish();
  r.wall_seconds = clock.seconds();
  return r;
}

}  // namespace slamsph::verification
