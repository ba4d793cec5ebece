#pragma once
// The wedge as a rigid body with prescribed vertical motion (thesis chapter 4): its keel follows
// a closed-form path, and every body particle is placed at keel + its body-frame offset and given
// the body's velocity (no slip). Time is measured from the keel's first contact with the still
// surface, negative before it.
#include "solver/particles.hpp"
#include "solver/scene.hpp"

namespace slamsph {

struct BodyState {
  double x = 0.0, y = 0.0;    // keel position [m]
  double vx = 0.0, vy = 0.0;  // keel velocity [m/s]
};

class PrescribedMotion {
 public:
  // The scene's motion; surface_y is the still surface, where the keel is at t = 0.
  PrescribedMotion(const Scene& scene, double surface_y);
  BodyState at(double t) const;
  double contact_speed() const { return v_contact_; }

 private:
  MotionKind kind_;
  double keel_x_, surface_y_, v_contact_, acceleration_;
};

// Moves the body particles to the state `s` (positions and velocities).
void place_body(Particles& P, const BodyState& s);

}  // namespace slamsph
