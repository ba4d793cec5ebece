#pragma once
// The wedge as a rigid body. Its state is that of its centroid (position, velocity, rotation angle
// and rate); every body particle sits at centroid + R(theta) (b - c) for its body-frame position b
// (c the body-frame centroid) and moves with the rigid velocity u + omega x r (no slip).
//  - Prescribed motion (thesis chapter 4): the keel follows a closed-form vertical path.
//  - Free fall (chapter 5): the centroid integrates M du/dt = F + M g and I domega/dt = T with the
//    fluid's force F and moment T, by the same predictor-corrector as the particles.
// Time is measured from the keel's first contact with the still surface, negative before it.
#include "solver/particles.hpp"
#include "solver/scene.hpp"
#include "solver/wedge_geometry.hpp"

namespace slamsph {

struct BodyState {
  double x = 0.0, y = 0.0;    // centroid [m]
  double vx = 0.0, vy = 0.0;  // centroid velocity [m/s]
  double theta = 0.0, omega = 0.0;  // rotation [rad] and its rate [rad/s], counter-clockwise
};

// Closed-form keel path of the prescribed motions; also the keel at the start of a free fall.
class PrescribedMotion {
 public:
  // The scene's motion; surface_y is the still surface, where the keel is at t = 0.
  PrescribedMotion(const Scene& scene, double surface_y);
  // The keel's position and velocity at time t (rotation zero).
  BodyState at(double t) const;
  double contact_speed() const { return v_contact_; }
  // d(vy)/dt of the keel (downward acceleration is negative).
  double vertical_acceleration() const {
    return kind_ == MotionKind::ConstantAcceleration ? -acceleration_ : 0.0;
  }

 private:
  MotionKind kind_;
  double keel_x_, surface_y_, v_contact_, acceleration_;
};

// Mass properties from the body particles, each carrying dx^2 of area (the volume sums of thesis
// (5.4)-(5.5)).
struct MassProperties {
  Point2 centroid;       // body frame
  double area = 0.0;     // [m^2 per m]
  double mass = 0.0;     // [kg/m]
  double inertia = 0.0;  // about the centroid [kg m]
};
MassProperties mass_properties(const std::vector<Point2>& body_points, double dx, double density,
                               double mass_override);

// The rigidity constraint of the thesis, (5.1)-(5.5): the rigid motion closest to the solid
// particles' own velocities u_j, with the volumes V_j = 1 / psi_j as weights:
//   centre r_s = sum V_j r_j / M_s,  M_s = sum V_j (5.4),  I_s = sum V_j |r_js|^2 (5.5),
//   u_t = sum V_j u_j / M_s (5.2),  omega = sum V_j (r_js x u_j) / I_s (5.1),
// and (5.3) sets u_i = u_t + omega x r_is. (The thesis writes u_j x r_js in (5.1); with (5.3) as
// written that gives -omega, so the order here is the one that returns omega for a rigid field.)
// With uniform volumes and each particle moved by its own share F_j / (rho V_j) of the fluid's
// load, u_t and omega change by F / M and T / I: the free body's integration in Simulation is this
// constraint applied to the load in one sum (tests/unit/test_wedge.cpp).
struct RigidVelocity {
  Point2 centre;
  double vx = 0.0, vy = 0.0, omega = 0.0;
};
RigidVelocity rigidity_constraint(const Particles& P);
// (5.3) on the solid particles.
void apply_rigid_velocity(Particles& P, const RigidVelocity& v);

// Moves the body particles to the state `s` (positions and velocities); `c` is the body-frame
// centroid.
void place_body(Particles& P, const BodyState& s, const Point2& c);

// The keel (body-frame origin) of a body in state s.
Point2 keel_position(const BodyState& s, const Point2& c);

}  // namespace slamsph
