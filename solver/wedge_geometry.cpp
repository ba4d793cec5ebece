#include "solver/wedge_geometry.hpp"

#include <cmath>
#include <stdexcept>

namespace slamsph {

namespace {
constexpr double kPi = 3.14159265358979323846;

// Signed area (positive for counter-clockwise).
double area(const std::vector<Point2>& p) {
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point2& u = p[i];
    const Point2& v = p[(i + 1) % p.size()];
    a += u.x * v.y - v.x * u.y;
  }
  return 0.5 * a;
}

// The convex polygon `p` (counter-clockwise) moved inwards by d: the intersection of the half-planes
// left of each edge shifted inwards by d, by clipping (Sutherland-Hodgman). Edges that shrink to
// nothing simply drop out; empty when the polygon has collapsed.
std::vector<Point2> inset(const std::vector<Point2>& p, double d) {
  std::vector<Point2> poly = p;
  const std::size_t n = p.size();
  for (std::size_t e = 0; e < n && !poly.empty(); ++e) {
    const Point2& u = p[e];
    const Point2& v = p[(e + 1) % n];
    const double len = std::hypot(v.x - u.x, v.y - u.y);
    const Point2 inward{-(v.y - u.y) / len, (v.x - u.x) / len};
    // Signed distance inside the shifted edge line.
    auto side = [&](const Point2& q) { return (q.x - u.x) * inward.x + (q.y - u.y) * inward.y - d; };
    std::vector<Point2> out;
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const Point2& a = poly[k];
      const Point2& b = poly[(k + 1) % poly.size()];
      const double sa = side(a), sb = side(b);
      if (sa >= 0.0) out.push_back(a);
      if ((sa >= 0.0) != (sb >= 0.0)) {
        const double f = sa / (sa - sb);
        out.push_back({a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)});
      }
    }
    poly.swap(out);
  }
  // Merge vertices closer than a nanometre (a clipped corner leaves a zero-length edge).
  std::vector<Point2> q;
  for (const Point2& v : poly)
    if (q.empty() || std::hypot(v.x - q.back().x, v.y - q.back().y) > 1e-9) q.push_back(v);
  while (q.size() > 1 && std::hypot(q.front().x - q.back().x, q.front().y - q.back().y) <= 1e-9)
    q.pop_back();
  if (q.size() < 3 || area(q) <= 1e-18) return {};
  return q;
}
}  // namespace

WedgeOutline wedge_outline(const WedgeGeometry& w) {
  WedgeOutline o;
  o.deadrise = w.deadrise_deg * kPi / 180.0;
  const double tb = std::tan(o.deadrise);
  double half = 0.5 * w.breadth;
  double knuckle_y = half * tb;
  const bool vertical_sides = knuckle_y < w.height;
  if (!vertical_sides) {  // the top cuts the faces below the knuckles
    knuckle_y = w.height;
    half = w.height / tb;
  }
  o.right_knuckle = {half, knuckle_y};
  o.face_length = std::hypot(half, knuckle_y);
  o.vertices.push_back({0.0, 0.0});
  o.vertices.push_back({half, knuckle_y});
  if (vertical_sides) o.vertices.push_back({half, w.height});
  if (vertical_sides) o.vertices.push_back({-half, w.height});
  o.vertices.push_back({-half, knuckle_y});
  return o;
}

double outline_area(const WedgeOutline& outline) { return std::abs(area(outline.vertices)); }

std::vector<Point2> wedge_particles(const WedgeOutline& outline, double dx, int layers) {
  std::vector<Point2> out;
  for (int k = 0; layers == 0 || k < layers; ++k) {
    const std::vector<Point2> ring = inset(outline.vertices, (k + 0.5) * dx);
    if (ring.empty()) break;
    double perimeter = 0.0;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Point2& u = ring[i];
      const Point2& v = ring[(i + 1) % ring.size()];
      perimeter += std::hypot(v.x - u.x, v.y - u.y);
    }
    if (perimeter < dx) {  // the last, tiny ring: one particle at its centre
      Point2 c;
      const double inv = 1.0 / static_cast<double>(ring.size());
      for (const Point2& v : ring) c.x += v.x * inv, c.y += v.y * inv;
      out.push_back(c);
      break;
    }
    // Each edge gets round(length / dx) particles at the middles of equal segments, so the
    // spacing along every edge is within a few percent of dx and corners are not doubled.
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Point2& u = ring[i];
      const Point2& v = ring[(i + 1) % ring.size()];
      const double len = std::hypot(v.x - u.x, v.y - u.y);
      // Edges much shorter than dx (near the corners of the inner rings) get none of their own.
      const auto m = static_cast<int>(std::lround(len / dx));
      for (int s = 0; s < m; ++s) {
        const double f = (s + 0.5) / m;
        out.push_back({u.x + f * (v.x - u.x), u.y + f * (v.y - u.y)});
      }
    }
  }
  if (out.empty()) throw std::invalid_argument("wedge too small for the particle spacing");
  return out;
}

std::vector<FaceSensor> face_sensors(const WedgeOutline& outline, int count, double offset) {
  std::vector<FaceSensor> s;
  const double c = std::cos(outline.deadrise), sn = std::sin(outline.deadrise);
  for (int k = 0; k < count; ++k) {
    const double arc = (k + 0.5) / count * outline.face_length;
    // Outward normal of the right face (down and to the right): (sin b, -cos b).
    s.push_back({{arc * c + offset * sn, arc * sn - offset * c}, arc});
  }
  return s;
}

}  // namespace slamsph
