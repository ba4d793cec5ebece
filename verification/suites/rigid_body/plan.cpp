#include "verification/suites/rigid_body/plan.hpp"

#include <cmath>
#include <random>
#include <string>

#include "solver/wedge_geometry.hpp"

namespace slamsph::verification::rigid_body {

namespace {

// A free-falling wedge scene; the body-alone checks bring their own particles, so no tank is
// built for them.
Scene free_wedge(const std::string& check, double dx) {
  Scene s;
  s.name = "rigid_body_" + check;
  s.wedge.emplace();
  s.dx = dx;
  s.tank.width = 2.0;
  s.tank.height = 2.0;
  s.tank.water_depth = 1.0;
  s.wedge->geometry.deadrise_deg = 30.0;
  s.wedge->geometry.breadth = 0.4;
  s.wedge->geometry.height = 0.2;
  s.wedge->motion.kind = MotionKind::FreeFall;
  s.wedge->motion.velocity = 0.0;
  s.fluid.c0 = 20.0;
  s.output.snapshot_interval = 0.0;
  return s;
}

// The wedge's particles alone, keel at (keel_x, keel_y).
Particles body_only(const Scene& s, double keel_x, double keel_y) {
  Particles P;
  for (const Point2& b : wedge_particles(wedge_outline(s.wedge->geometry), s.dx, s.wedge->geometry.layers))
    P.add_body(keel_x + b.x, keel_y + b.y, b.x, b.y, s.fluid.rho0);
  return P;
}

}  // namespace

// The step-counted runs end by their observer, long before run.end_time (1 s of the scene's
// default: 1500 steps of 1.3e-4 s reach 0.2 s).
CheckPlan free_fall_in_empty_tank() {
  Scene s = free_wedge("free_fall", 0.02);
  s.gravity = -9.81;
  s.wedge->geometry.drop_height = 0.5;  // contact at sqrt(2 a / g); the run stays well above it
  Particles body = body_only(s, 1.0, kFreeFallStartY);
  return {s, PreparedStart{std::move(body), Box{-1, -3, 3, 3}}};
}

CheckPlan spinning_body() {
  Scene s = free_wedge("spin", 0.02);
  s.gravity = 0.0;
  s.wedge->motion.rotation = true;
  s.wedge->motion.angular_velocity = kSpinRate;
  Particles body = body_only(s, 1.0, 1.0);
  return {s, PreparedStart{std::move(body), Box{-1, -1, 3, 3}}};
}

CheckPlan force_balance() {
  Scene s = free_wedge("force_balance", 0.01);
  s.gravity = 0.0;
  s.scheme.gradient_correction = false;
  s.scheme.viscosity = false;
  s.scheme.shifting = false;
  s.scheme.free_surface_correction = false;
  const WedgeOutline outline = wedge_outline(s.wedge->geometry);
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
  return {s, PreparedStart{std::move(P), Box{-0.5, -0.5, 1.1, 0.9}}};
}

CheckPlan floating_wedge() {
  Scene s = free_wedge("floating", 0.02);
  s.gravity = -9.81;
  s.tank.width = 1.0;
  s.tank.height = 0.8;
  s.tank.water_depth = 0.4;
  s.wedge->motion.body_density = 300.0;
  s.wedge->geometry.drop_height = 0.0;
  s.run.end_time = 3.0;
  return {s, std::nullopt};
}

}  // namespace slamsph::verification::rigid_body
