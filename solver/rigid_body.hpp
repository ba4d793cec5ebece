#pragma once
// The wedge as a rigid body. Its state is that of its centroid (position, velocity, rotation angle
// and rate); every body particle sits at centroid + R(theta) (b - c) for its body-frame position b
// (c the body-frame centroid) and moves with the rigid velocity u + omega x r (no slip).
//  - Prescribed motion (thesis chapter 4): the keel follows a closed-form vertical path.
//  - Free fall (chapter 5): the centroid integrates M du/dt = F + M g and I domega/dt = T with the
//    fluid's force F and moment T, by the same predictor-corrector as the particles.
// Both are a MotionLaw behind RigidBody, through which alone the Simulation moves the body.
// Time is measured from the keel's first contact with the still surface, negative before it.
//
// The thesis's rigidity constraint (5.1)-(5.3) (each solid particle moved by its own share of the
// load, then the rigid motion closest to those velocities) is not used: with every body particle
// carrying the same dx^2 of area, as the mass properties (5.4)-(5.5) below take it, it changes the
// translation and rotation rates by exactly F / M and T / I, which is what the free motion
// integrates from the total load in one sum, without per-particle accelerations of the solid.
#include <memory>
#include <vector>

#include "solver/particles.hpp"
#include "solver/scene.hpp"
#include "solver/terms/body_load.hpp"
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

// How the centroid moves over one predictor-corrector step from the state n at time t: to the half
// step with the load at t^n (predict), to the full step with the load at the half step (correct).
class MotionLaw {
 public:
  virtual ~MotionLaw() = default;
  virtual BodyState predict(const BodyState& n, double t, double dt, const BodyLoad& load) const = 0;
  virtual BodyState correct(const BodyState& n, double t, double dt, const BodyLoad& load) const = 0;
  // The centroid's acceleration under `load` (the wall pressure's inertial term).
  virtual Point2 acceleration(const BodyLoad& load) const = 0;
  // Whether the motion follows from the load (else it is prescribed).
  virtual bool free() const = 0;
};

// The wedge: its outline, mass properties and face sensors, its state, the fluid's latest load, and
// its motion. The Simulation gives it out read-only.
class RigidBody {
 public:
  // The scene's wedge made of the solid particles of P (body_x, body_y), at time t.
  RigidBody(const Scene& scene, const Particles& P, double surface_y, double t);

  WedgeOutline outline;
  MassProperties mass;
  std::vector<FaceSensor> sensors;  // in the wedge frame
  BodyState state;                  // of the centroid
  double force_x = 0.0, force_y = 0.0;  // fluid force on the body per unit depth [N/m]
  double torque = 0.0;                  // the fluid's moment about the centroid [N m/m]

  bool free() const { return motion_->free(); }
  Point2 keel() const;
  double keel_vy() const { return state.vy + state.omega * (keel().x - state.x); }
  // The centroid's acceleration: prescribed, or from the latest load and gravity.
  Point2 acceleration() const { return motion_->acceleration(load()); }
  BodyLoad load() const { return {force_x, force_y, torque}; }
  void set_load(const BodyLoad& l);

  // A step of dt from time t: to the half step (from the state at t), then to the full step.
  void predict(double t, double dt);
  void correct(double t, double dt);
  // Moves the body particles of P to the current state (positions and rigid velocities).
  void place(Particles& P) const;

 private:
  std::shared_ptr<const MotionLaw> motion_;  // immutable: shared by copies of the body
  BodyState step_start_;
};

// Moves the body particles to the state `s` (positions and velocities); `c` is the body-frame
// centroid.
void place_body(Particles& P, const BodyState& s, const Point2& c);

// The keel (body-frame origin) of a body in state s.
Point2 keel_position(const BodyState& s, const Point2& c);

}  // namespace slamsph
