#pragma once
// The wedge of chapter 4 in its own frame: keel at the origin, y up. Its outline is a convex
// polygon (keel, right knuckle, right top, left top, left knuckle); particles sit on copies of the
// outline offset inwards by (k + 1/2) dx, k = 0, 1, ..., spaced about dx along each copy, so the
// faces are smooth lines of particles rather than a staircase cut from a lattice.
#include <array>
#include <vector>

#include "solver/scene.hpp"

namespace slamsph {

struct Point2 {
  double x = 0.0, y = 0.0;
};

struct WedgeOutline {
  std::vector<Point2> vertices;  // counter-clockwise, starting at the keel
  double deadrise = 0.0;         // radians
  double face_length = 0.0;      // keel to knuckle along one face [m]
  Point2 right_knuckle;
};

WedgeOutline wedge_outline(const WedgeGeometry& w);
// The area the outline encloses [m^2 per m].
double outline_area(const WedgeOutline& outline);

// Particle positions in the wedge frame: `layers` offset copies (0 = until the body is full).
std::vector<Point2> wedge_particles(const WedgeOutline& outline, double dx, int layers);

// Sensor k of n on the right face at arc length (k + 1/2) / n of the face from the keel, moved
// `offset` metres outwards along the face normal; and the arc length itself.
struct FaceSensor {
  Point2 position;   // wedge frame
  double arc = 0.0;  // distance from the keel along the face [m]
};
std::vector<FaceSensor> face_sensors(const WedgeOutline& outline, int count, double offset);

}  // namespace slamsph
