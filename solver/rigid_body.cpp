#include "solver/rigid_body.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace slamsph {

PrescribedMotion::PrescribedMotion(const Scene& scene, double surface_y)
    : kind_(scene.motion.kind), keel_x_(scene.wedge_keel_x()), surface_y_(surface_y),
      v_contact_(scene.motion.velocity), acceleration_(0.0) {
  if (kind_ == MotionKind::ConstantAcceleration) {
    acceleration_ = scene.motion.acceleration;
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

void place_body(Particles& P, const BodyState& s) {
  const auto n = static_cast<std::int64_t>(P.size());
  constexpr auto solid = static_cast<std::uint8_t>(Phase::Solid);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    if (P.phase[i] != solid) continue;
    P.x[i] = s.x + P.body_x[i];
    P.y[i] = s.y + P.body_y[i];
    P.vx[i] = s.vx;
    P.vy[i] = s.vy;
  }
}

}  // namespace slamsph
