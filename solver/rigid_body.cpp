#include "solver/rigid_body.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "solver/scene_physics.hpp"

namespace slamsph {

PrescribedMotion::PrescribedMotion(const Scene& scene, double surface_y)
    : kind_(scene.wedge->motion.kind), keel_x_(resolve(scene).keel_x), surface_y_(surface_y),
      v_contact_(scene.wedge->motion.velocity), acceleration_(0.0) {
  if (kind_ != MotionKind::ConstantVelocity) {
    // Constant acceleration, or a free fall in air before contact at g.
    acceleration_ = kind_ == MotionKind::FreeFall ? std::abs(scene.gravity) : scene.wedge->motion.acceleration;
    // Speed after falling the drop height a from v0: v^2 = v0^2 + 2 acc a.
    const double v0 = scene.wedge->motion.velocity;
    v_contact_ = std::sqrt(std::max(0.0, v0 * v0 + 2.0 * acceleration_ * scene.wedge->geometry.drop_height));
  }
}

BodyState PrescribedMotion::at(double t) const {
  BodyState s;
  s.x = keel_x_;
  if (kind_ == MotionKind::ConstantVelocity) {
    s.y = surface_y_ - v_contact_ * t;
    s.vy = -v_contact_;
    return s;
  }
  // Constant acceleration from speed v_c at contact (t is negative before contact).
  s.y = surface_y_ - v_contact_ * t - 0.5 * acceleration_ * t * t;
  s.vy = -(v_contact_ + acceleration_ * t);
  return s;
}

MassProperties mass_properties(const std::vector<Point2>& b, double dx, double density,
                               double mass_override) {
  MassProperties m;
  for (const Point2& p : b) m.centroid.x += p.x, m.centroid.y += p.y;
  const double n = static_cast<double>(b.size());
  m.centroid.x /= n;
  m.centroid.y /= n;
  m.area = n * dx * dx;
  m.mass = mass_override > 0.0 ? mass_override : density * m.area;
  double r2 = 0.0;
  for (const Point2& p : b) {
    const double rx = p.x - m.centroid.x, ry = p.y - m.centroid.y;
    r2 += rx * rx + ry * ry;
  }
  m.inertia = m.mass / n * r2;
  return m;
}

void place_body(Particles& P, const BodyState& s, const Point2& c) {
  const auto n = static_cast<std::int64_t>(P.size());
  constexpr auto solid = static_cast<std::uint8_t>(Phase::Solid);
  const double cs = std::cos(s.theta), sn = std::sin(s.theta);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    if (P.phase[i] != solid) continue;
    const double bx = P.body_x[i] - c.x, by = P.body_y[i] - c.y;
    const double rx = cs * bx - sn * by, ry = sn * bx + cs * by;
    P.x[i] = s.x + rx;
    P.y[i] = s.y + ry;
    P.vx[i] = s.vx - s.omega * ry;
    P.vy[i] = s.vy + s.omega * rx;
  }
}

Point2 keel_position(const BodyState& s, const Point2& c) {
  const double cs = std::cos(s.theta), sn = std::sin(s.theta);
  return {s.x - (cs * c.x - sn * c.y), s.y - (sn * c.x + cs * c.y)};
}

namespace {

// The keel's path, expressed for the centroid (no rotation).
class PrescribedPath final : public MotionLaw {
 public:
  PrescribedPath(const PrescribedMotion& path, const Point2& centroid)
      : path_(path), centroid_(centroid) {}
  BodyState at(double t) const {
    BodyState s = path_.at(t);
    s.x += centroid_.x;
    s.y += centroid_.y;
    return s;
  }
  BodyState predict(const BodyState&, double t, double dt, const BodyLoad&) const override {
    return at(t + 0.5 * dt);
  }
  BodyState correct(const BodyState&, double t, double dt, const BodyLoad&) const override {
    return at(t + dt);
  }
  Point2 acceleration(const BodyLoad&) const override {
    return {0.0, path_.vertical_acceleration()};
  }
  bool free() const override { return false; }

 private:
  PrescribedMotion path_;
  Point2 centroid_;
};

// Free fall: M du/dt = F + M g, I domega/dt = T, by the particles' predictor-corrector: the half
// step from the load at t^n, the full step (midpoint rule) from the load at the half step.
// Vertical only unless the body may turn.
class FreeMotion final : public MotionLaw {
 public:
  FreeMotion(const MassProperties& m, double gravity, bool rotation)
      : mass_(m.mass), inertia_(m.inertia), gravity_(gravity), rotation_(rotation) {}
  BodyState predict(const BodyState& n, double, double dt, const BodyLoad& load) const override {
    return advance(n, dt, 0.5, load);
  }
  BodyState correct(const BodyState& n, double, double dt, const BodyLoad& load) const override {
    return advance(n, dt, 1.0, load);
  }
  Point2 acceleration(const BodyLoad& load) const override {
    return {rotation_ ? load.fx / mass_ : 0.0, load.fy / mass_ + gravity_};
  }
  bool free() const override { return true; }

 private:
  BodyState advance(const BodyState& n, double dt, double fraction, const BodyLoad& load) const {
    const Point2 a = acceleration(load);
    const double alpha = rotation_ ? load.torque / inertia_ : 0.0;
    const double h = fraction * dt;
    BodyState s = n;
    s.vx = n.vx + h * a.x;
    s.vy = n.vy + h * a.y;
    s.omega = n.omega + h * alpha;
    // Half step: r* = r^n + (dt/2) u*; full step: r^{n+1} = r^n + (dt/2)(u^n + u^{n+1}).
    const double wn = fraction < 1.0 ? 0.0 : 0.5, ws = fraction < 1.0 ? 1.0 : 0.5;
    s.x = n.x + h * (wn * n.vx + ws * s.vx);
    s.y = n.y + h * (wn * n.vy + ws * s.vy);
    s.theta = n.theta + h * (wn * n.omega + ws * s.omega);
    return s;
  }
  double mass_, inertia_, gravity_;
  bool rotation_;
};

constexpr auto kSolid = static_cast<std::uint8_t>(Phase::Solid);

}  // namespace

RigidBody::RigidBody(const Scene& scene, const Particles& P, double surface_y, double t)
    : outline(wedge_outline(scene.wedge->geometry)) {
  std::vector<Point2> body_points;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.phase[i] == kSolid) body_points.push_back({P.body_x[i], P.body_y[i]});
  const double density =
      scene.wedge->motion.body_density > 0.0 ? scene.wedge->motion.body_density : scene.fluid.rho0;
  mass = mass_properties(body_points, scene.dx, density, scene.wedge->motion.body_mass);
  sensors = face_sensors(outline, scene.wedge->sensors.count, scene.wedge->sensors.offset * scene.dx);
  const PrescribedPath path(PrescribedMotion(scene, surface_y), mass.centroid);
  state = path.at(t);
  if (scene.wedge->motion.kind != MotionKind::FreeFall) {
    motion_ = std::make_shared<PrescribedPath>(path);
    return;
  }
  motion_ = std::make_shared<FreeMotion>(mass, scene.gravity, scene.wedge->motion.rotation);
  // A free body starts where its particles are (a prepared set may put it anywhere), at rest
  // or with the start speed, turning at the start rate if it may turn.
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.phase[i] == kSolid) {
      state.x = P.x[i] - P.body_x[i] + mass.centroid.x;
      state.y = P.y[i] - P.body_y[i] + mass.centroid.y;
      break;
    }
  state.vx = 0.0;
  state.vy = -scene.wedge->motion.velocity;
  if (scene.wedge->motion.rotation) state.omega = scene.wedge->motion.angular_velocity;
}

Point2 RigidBody::keel() const { return keel_position(state, mass.centroid); }

void RigidBody::set_load(const BodyLoad& l) {
  force_x = l.fx;
  force_y = l.fy;
  torque = l.torque;
}

void RigidBody::predict(double t, double dt) {
  step_start_ = state;
  state = motion_->predict(step_start_, t, dt, load());
}

void RigidBody::correct(double t, double dt) {
  state = motion_->correct(step_start_, t, dt, load());
}

void RigidBody::place(Particles& P) const { place_body(P, state, mass.centroid); }

}  // namespace slamsph
