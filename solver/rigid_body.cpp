#include "solver/rigid_body.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace slamsph {

PrescribedMotion::PrescribedMotion(const Scene& scene, double surface_y)
    : kind_(scene.motion.kind), keel_x_(scene.wedge_keel_x()), surface_y_(surface_y),
      v_contact_(scene.motion.velocity), acceleration_(0.0) {
  if (kind_ != MotionKind::ConstantVelocity) {
    // Constant acceleration, or a free fall in air before contact at g.
    acceleration_ = kind_ == MotionKind::FreeFall ? std::abs(scene.gravity) : scene.motion.acceleration;
    // Speed after falling the drop height a from v0: v^2 = v0^2 + 2 acc a.
    const double v0 = scene.motion.velocity;
    v_contact_ = std::sqrt(std::max(0.0, v0 * v0 + 2.0 * acceleration_ * scene.wedge.drop_height));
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

RigidVelocity rigidity_constraint(const Particles& P) {
  constexpr auto solid = static_cast<std::uint8_t>(Phase::Solid);
  double M = 0.0, cx = 0.0, cy = 0.0;
  for (std::size_t j = 0; j < P.size(); ++j)
    if (P.phase[j] == solid) {
      M += P.volume[j];
      cx += P.volume[j] * P.x[j];
      cy += P.volume[j] * P.y[j];
    }
  RigidVelocity v;
  if (M == 0.0) return v;
  v.centre = {cx / M, cy / M};
  double I = 0.0, L = 0.0, ux = 0.0, uy = 0.0;
  for (std::size_t j = 0; j < P.size(); ++j)
    if (P.phase[j] == solid) {
      const double rx = P.x[j] - v.centre.x, ry = P.y[j] - v.centre.y, V = P.volume[j];
      ux += V * P.vx[j];
      uy += V * P.vy[j];
      L += V * (rx * P.vy[j] - ry * P.vx[j]);
      I += V * (rx * rx + ry * ry);
    }
  v.vx = ux / M;
  v.vy = uy / M;
  v.omega = I > 0.0 ? L / I : 0.0;
  return v;
}

void apply_rigid_velocity(Particles& P, const RigidVelocity& v) {
  for (std::size_t j = 0; j < P.size(); ++j)
    if (P.phase[j] == static_cast<std::uint8_t>(Phase::Solid)) {
      P.vx[j] = v.vx - v.omega * (P.y[j] - v.centre.y);
      P.vy[j] = v.vy + v.omega * (P.x[j] - v.centre.x);
    }
}

}  // namespace slamsph
