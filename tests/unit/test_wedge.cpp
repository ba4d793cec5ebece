// The wedge's particle outline, its prescribed motion and its sensors, against closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/scene_physics.hpp"
#include "solver/rigid_body.hpp"
#include "solver/scene.hpp"
#include "solver/simulation.hpp"
#include "solver/wedge_geometry.hpp"
#include "lattice.hpp"

using namespace slamsph;

namespace {
constexpr double kPi = 3.14159265358979323846;

Scene wedge_scene() {
  Scene s;
  s.name = "wedge";
  s.wedge.emplace();
  s.dx = 0.02;
  s.gravity = 0.0;
  s.fluid.c0 = 20.0;
  s.tank.width = 1.2;
  s.tank.height = 0.8;
  s.tank.water_depth = 0.4;
  s.wedge->geometry.breadth = 0.5;
  s.wedge->geometry.height = 0.2;
  s.wedge->geometry.deadrise_deg = 30.0;
  s.wedge->motion.velocity = 1.0;
  return s;
}
}  // namespace

TEST(Wedge, OutlineFollowsDeadriseAndBreadth) {
  WedgeGeometry w;
  w.deadrise_deg = 30.0;
  w.breadth = 0.718;
  w.height = 0.267;
  const WedgeOutline o = wedge_outline(w);
  ASSERT_EQ(o.vertices.size(), 5u);  // knuckles below the top: vertical sides
  EXPECT_NEAR(o.right_knuckle.x, 0.359, 1e-15);
  EXPECT_NEAR(o.right_knuckle.y, 0.359 * std::tan(kPi / 6), 1e-15);
  EXPECT_NEAR(o.face_length, 0.359 / std::cos(kPi / 6), 1e-14);
  // A steep wedge whose faces reach the top before half the breadth: a triangle.
  w.deadrise_deg = 60.0;
  const WedgeOutline t = wedge_outline(w);
  EXPECT_EQ(t.vertices.size(), 3u);
  EXPECT_NEAR(t.right_knuckle.y, 0.267, 1e-15);
}

TEST(Wedge, ParticlesLieInsideOnLayersParallelToTheFace) {
  WedgeGeometry w;
  w.deadrise_deg = 30.0;
  w.breadth = 0.5;
  w.height = 0.2;
  const double dx = 0.01;
  const WedgeOutline o = wedge_outline(w);
  const auto pts = wedge_particles(o, dx, 0);
  const double b = o.deadrise;
  int first_layer = 0;
  double area_estimate = 0.0;
  for (const Point2& p : pts) {
    // Inside: above both faces, below the top, within the breadth.
    const double d_right = p.y * std::cos(b) - p.x * std::sin(b);  // distance above the right face
    const double d_left = p.y * std::cos(b) + p.x * std::sin(b);
    EXPECT_GT(d_right, 0.0);
    EXPECT_GT(d_left, 0.0);
    EXPECT_LT(p.y, 0.2);
    EXPECT_LT(std::abs(p.x), 0.25);
    // The first layer of the right face sits half a spacing inside it.
    if (p.x > 0.05 && p.x < 0.2 && std::abs(d_right - 0.5 * dx) < 1e-9) ++first_layer;
    area_estimate += dx * dx;
  }
  // Face particles between x = 0.05 and 0.2: the arc 0.15 / cos b at spacing ~dx.
  EXPECT_NEAR(first_layer, 0.15 / std::cos(b) / dx, 2.0);
  // Filled body: one particle per dx^2 of area, to within the rounding of the layers (3 %).
  const double area = 0.25 * 0.25 * std::tan(b) + 0.5 * (0.2 - 0.25 * std::tan(b));
  EXPECT_NEAR(area_estimate, area, 0.03 * area);
}

TEST(Wedge, SensorsOnTheFace) {
  WedgeGeometry w;
  const WedgeOutline o = wedge_outline(w);
  const auto s = face_sensors(o, 25, 0.0);
  ASSERT_EQ(s.size(), 25u);
  for (const FaceSensor& f : s) EXPECT_NEAR(f.position.y, f.position.x * std::tan(o.deadrise), 1e-14);
  EXPECT_NEAR(s.front().arc, 0.5 / 25 * o.face_length, 1e-15);
  // An offset moves a sensor along the outward normal, down and away from the face.
  const auto off = face_sensors(o, 25, 0.01);
  EXPECT_NEAR(std::hypot(off[3].position.x - s[3].position.x, off[3].position.y - s[3].position.y),
              0.01, 1e-15);
  EXPECT_LT(off[3].position.y, s[3].position.y);
}

TEST(Wedge, PrescribedMotionMeetsTheSurfaceAtTimeZero) {
  Scene s = wedge_scene();
  s.wedge->geometry.drop_height = 0.3;
  s.wedge->motion.velocity = 2.0;
  EXPECT_NEAR(resolve(s).contact_delay, 0.15, 1e-15);
  const PrescribedMotion m(s, 0.4);
  EXPECT_NEAR(m.at(-0.15).y, 0.7, 1e-15);
  EXPECT_NEAR(m.at(0.0).y, 0.4, 1e-15);
  EXPECT_EQ(m.at(0.1).vy, -2.0);
  // Constant acceleration from rest: the drop a is covered in sqrt(2 a / g), arriving at sqrt(2 g a).
  s.wedge->motion.kind = MotionKind::ConstantAcceleration;
  s.wedge->motion.velocity = 0.0;
  s.wedge->motion.acceleration = 9.81;
  EXPECT_NEAR(resolve(s).contact_delay, std::sqrt(2 * 0.3 / 9.81), 1e-15);
  const PrescribedMotion a(s, 0.4);
  EXPECT_NEAR(a.contact_speed(), std::sqrt(2 * 9.81 * 0.3), 1e-14);
  EXPECT_NEAR(a.at(-resolve(s).contact_delay).y, 0.7, 1e-14);
  EXPECT_NEAR(a.at(-resolve(s).contact_delay).vy, 0.0, 1e-14);
}

TEST(Wedge, BodyParticlesMoveRigidlyWithThePrescribedVelocity) {
  Scene s = wedge_scene();
  s.wedge->geometry.drop_height = 0.2;  // beyond the kernel support (3 h = 0.08 m) of the water
  Simulation sim(s);
  const RigidBody* b = sim.body();
  ASSERT_NE(b, nullptr);
  EXPECT_NEAR(sim.time(), -0.2, 1e-15);
  for (int k = 0; k < 20; ++k) ASSERT_TRUE(sim.step().ok());
  const Particles& P = sim.particles();
  const double keel_y = sim.surface() - 1.0 * sim.time();
  std::size_t solids = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.phase[i] != static_cast<std::uint8_t>(Phase::Solid)) continue;
    ++solids;
    EXPECT_NEAR(P.y[i], keel_y + P.body_y[i], 1e-12);
    EXPECT_NEAR(P.x[i], resolve(s).keel_x + P.body_x[i], 1e-12);
    EXPECT_EQ(P.vy[i], -1.0);
  }
  EXPECT_GT(solids, 100u);
  // Still out of reach of the water: no fluid force at all.
  EXPECT_EQ(b->force_y, 0.0);
}

TEST(Wedge, TankScenesCarryNoBody) {
  // A scene without a solid allocates no body fields and runs no body pass: no body-frame
  // offsets, no Body, no solid particles, and the scheme's fields are those of the tank alone.
  Simulation sim(slamsph::testing::still_tank_scene("tank", 0.05));
  EXPECT_EQ(sim.body(), nullptr);
  EXPECT_TRUE(sim.particles().body_x.empty());
  EXPECT_TRUE(sim.particles().body_y.empty());
  EXPECT_EQ(sim.particles().count(Phase::Solid), 0u);
  EXPECT_TRUE(sim.sensor_readings().empty());
  // Nor the viscous penalty's per-particle viscosity.
  EXPECT_FALSE(sim.particles().fields.has(Field::ViscousPenalty));
  EXPECT_TRUE(sim.particles().nu.empty());
}

TEST(NeighbourListReuse, EveryPairWithinTheSupportIsListedWhileTheListsAreKept) {
  // The lists are kept over several steps while no particle has moved half the skin (0.05 h):
  // a wedge entering at 1 m/s moves about 0.005 h per step, so the lists last several steps.
  // After every step each pair closer than the support (brute force) must be in the list.
  Scene s = wedge_scene();
  s.dx = 0.04;
  Simulation sim(s);
  const double support = sim.scheme().support();
  const std::int64_t builds0 = sim.list_builds();
  int checked = 0;
  for (int step = 0; step < 60; ++step) {
    ASSERT_TRUE(sim.step().ok());
    // The next evaluation uses these lists as they are unless a particle has moved half the skin
    // (then the next step rebuilds them first): check them wherever they will be used.
    if (sim.displacement_since_build() > 0.5 * Scheme::kSkinOverH * sim.smoothing_length()) continue;
    ++checked;
    const Particles& P = sim.particles();
    const NeighbourList& list = sim.neighbours();
    std::size_t missing = 0;
    for (std::uint32_t i = 0; i < P.size(); ++i) {
      std::vector<std::uint32_t> listed(list.begin(i), list.end(i));
      std::sort(listed.begin(), listed.end());
      for (std::uint32_t j = 0; j < P.size(); ++j) {
        if (j == i || std::hypot(P.x[i] - P.x[j], P.y[i] - P.y[j]) >= support) continue;
        missing += std::binary_search(listed.begin(), listed.end(), j) ? 0 : 1;
      }
    }
    EXPECT_EQ(missing, 0u) << "after step " << step + 1;
  }
  EXPECT_GT(checked, 30);
  // Fewer builds than steps: the lists were kept in between.
  EXPECT_LT(sim.list_builds() - builds0, 30);
  EXPECT_GT(sim.list_builds() - builds0, 1);
}

// Any wedge entry in range runs from the case file and --set alone: deadrise, wedge size, speed,
// tank, depth, dx, gravity and c0 changed together, a few dozen steps each, and the keel follows
// its prescribed path z = -V t exactly (t from contact), with the fluid still healthy.
struct WedgeCombination {
  const char* name;
  std::vector<std::string> overrides;
};

class WedgeFromCaseFile : public ::testing::TestWithParam<WedgeCombination> {};

TEST_P(WedgeFromCaseFile, RunsAndFollowsItsPrescribedPath) {
  std::vector<std::string> ov = {"run.end_time=1.0", "output.snapshot_interval=0"};
  for (const std::string& o : GetParam().overrides) ov.push_back(o);
  const Scene s = load_scene(std::string(SLAMSPH_SOURCE_DIR) + "/cases/wedge_30deg_constant_velocity.toml", ov);
  Simulation sim(s);
  ASSERT_NE(sim.body(), nullptr);
  EXPECT_NEAR(sim.body()->outline.deadrise, s.wedge->geometry.deadrise_deg * kPi / 180.0, 1e-15);
  // The knuckle where the face meets the side, or where the top cuts a steep face.
  const double b = s.wedge->geometry.deadrise_deg * kPi / 180.0;
  EXPECT_NEAR(sim.body()->outline.right_knuckle.x,
              std::min(0.5 * s.wedge->geometry.breadth, s.wedge->geometry.height / std::tan(b)), 1e-12);
  EXPECT_NEAR(sim.time(), -resolve(s).contact_delay, 1e-15);
  for (int k = 0; k < 40; ++k) ASSERT_TRUE(sim.step().ok()) << "step " << k;
  // z = -V t with t from contact (positive before it, for a wedge dropped from above).
  EXPECT_NEAR(sim.body()->keel().y - sim.surface(), -s.wedge->motion.velocity * sim.time(), 1e-12);
  EXPECT_TRUE(sim.diagnostics().finite);
  EXPECT_LT(sim.diagnostics().max_density_deviation, 0.05);
}

INSTANTIATE_TEST_SUITE_P(
    Combinations, WedgeFromCaseFile,
    ::testing::Values(
        WedgeCombination{"steep_fast_gravity",
                         {"wedge.deadrise_deg=60", "wedge.breadth=0.4", "wedge.height=0.3",
                          "motion.velocity=3.0", "geometry.tank_width=1.5",
                          "geometry.tank_height=1.0", "geometry.water_depth=0.6",
                          "geometry.dx=0.025", "physics.gravity=-9.81", "physics.c0=40"}},
        WedgeCombination{"flat_slow_shallow",
                         {"wedge.deadrise_deg=10", "wedge.breadth=0.6", "wedge.height=0.08",
                          "motion.velocity=0.5", "geometry.tank_width=1.2",
                          "geometry.tank_height=0.6", "geometry.water_depth=0.3",
                          "geometry.dx=0.02", "physics.c0=15"}},
        WedgeCombination{"dropped_from_above",
                         {"wedge.deadrise_deg=45", "wedge.drop_height=0.004", "motion.velocity=2.0",
                          "geometry.tank_width=1.0", "geometry.tank_height=0.8",
                          "geometry.water_depth=0.4", "geometry.dx=0.03", "physics.c0=25"}}),
    [](const ::testing::TestParamInfo<WedgeCombination>& i) { return std::string(i.param.name); });

TEST(WedgeFromCaseFile, FreeFallOfAnyDeadriseBreadthMassAndSpeed) {
  // The free-fall case with deadrise, breadth, mass per unit depth, start speed, drop height, tank
  // and depth all set from --set: the body carries the mass asked for and, in the air before
  // contact, falls as y = y0 - v0 t - g t^2 / 2 (the predictor-corrector is exact for constant
  // acceleration; round-off over a few dozen steps).
  const std::vector<std::string> ov = {
      "wedge.deadrise_deg=36.8", "wedge.breadth=0.5",      "wedge.height=0.2",
      "wedge.drop_height=0.2",   "motion.body_mass=57.5",  "motion.velocity=1.2",
      "geometry.dx=0.025",       "geometry.tank_width=1.6", "geometry.tank_height=1.0",
      "geometry.water_depth=0.5", "output.snapshot_interval=0"};
  const Scene s =
      load_scene(std::string(SLAMSPH_SOURCE_DIR) + "/verification/cases/free_fall/wedge_free_fall.toml", ov);
  Simulation sim(s);
  ASSERT_NE(sim.body(), nullptr);
  EXPECT_TRUE(sim.body()->free());
  EXPECT_EQ(sim.body()->mass.mass, 57.5);
  const double y0 = sim.body()->keel().y, t0 = sim.time();
  EXPECT_NEAR(y0 - sim.surface(), 0.2, 1e-12);
  const double g = -s.gravity;
  int steps = 0;
  while (steps < 40) {
    ASSERT_TRUE(sim.step().ok());
    ++steps;
    const double t = sim.time() - t0;
    if (sim.body()->keel().y - sim.surface() < 3.0 * sim.smoothing_length()) break;  // water near
    EXPECT_NEAR(sim.body()->keel().y, y0 - 1.2 * t - 0.5 * g * t * t, 1e-12) << "step " << steps;
    EXPECT_NEAR(sim.body()->state.vy, -1.2 - g * t, 1e-12);
  }
  EXPECT_GT(steps, 20);
}

namespace {
// A still tank whose fluid pressure is overwritten with the linear field p = a + g . x.
struct LinearPressureTank {
  static constexpr double a = 2500.0, gx = 700.0, gy = -9810.0;
  Scene scene;
  Simulation sim;
  LinearPressureTank() : scene(slamsph::testing::still_tank_scene("tank", 0.02, 0.8)), sim(scene) {
    Particles& P = sim.particles();
    for (std::size_t j = 0; j < P.size(); ++j) P.p[j] = a + gx * P.x[j] + gy * P.y[j];
  }
  static double exact(double x, double y) { return a + gx * x + gy * y; }
  // The Shepard mean of a linear field is the field at the weighted centroid of the fluid in reach.
  double at_centroid(double x, double y) const {
    const Particles& P = sim.particles();
    double w = 0.0, cx = 0.0, cy = 0.0;
    with_kernel(scene.scheme.kernel, sim.smoothing_length(), [&](auto kernel) {
      for (std::size_t j = 0; j < P.size(); ++j) {
        if (P.phase[j] != static_cast<std::uint8_t>(Phase::Fluid)) continue;
        const double r = std::hypot(P.x[j] - x, P.y[j] - y);
        if (r >= kernel.support) continue;
        const double wv = kernel.W(r) * P.volume[j];
        w += wv;
        cx += wv * P.x[j];
        cy += wv * P.y[j];
      }
      return 0;
    });
    return exact(cx / w, cy / w);
  }
};
}  // namespace

TEST(SensorReading, LinearReadingIsExactForALinearFieldOnAWall) {
  // On the bottom (half support) the Shepard value is the field at the fluid's weighted centroid,
  // about 0.59 h inside the water; the least-squares plane reproduces the linear field at the wall
  // point itself. In the interior of the symmetric lattice both are exact.
  LinearPressureTank t;
  const double h = t.sim.smoothing_length();
  for (const auto& [x, y] : {std::pair{0.5, 0.0}, std::pair{0.3, 0.0}, std::pair{0.5, 0.25}}) {
    const ProbeReading lin = t.sim.probe(x, y, SensorReading::Linear);
    const ProbeReading she = t.sim.probe(x, y, SensorReading::Shepard);
    EXPECT_NEAR(lin.pressure, t.exact(x, y), 1e-9 * std::abs(t.exact(x, y))) << x << ", " << y;
    EXPECT_NEAR(she.pressure, t.at_centroid(x, y), 1e-9 * std::abs(t.exact(x, y)));
    EXPECT_EQ(lin.shepard, she.pressure);  // both readings carried, whichever is asked for
    EXPECT_EQ(she.linear, lin.pressure);
    EXPECT_EQ(lin.weight, she.weight);
    if (y == 0.0) {  // cut support: the centroid lies at least h/2 into the water
      EXPECT_NEAR(lin.weight, 0.5, 0.01);
      EXPECT_GT(std::abs(she.pressure - t.exact(x, y)), 0.5 * h * std::abs(t.gy));
    } else {
      EXPECT_NEAR(she.pressure, t.exact(x, y), 1e-9 * std::abs(t.exact(x, y)));
    }
  }
}

TEST(SensorReading, LinearReadingFallsBackToShepardWhereTheSupportIsMostlyEmpty) {
  // In the tank's corner a quarter of the support holds fluid (weight about 1/4, below the 0.4
  // that the plane needs): the reading is the Shepard value.
  LinearPressureTank t;
  const ProbeReading corner = t.sim.probe(0.0, 0.0, SensorReading::Linear);
  EXPECT_NEAR(corner.weight, 0.25, 0.01);
  EXPECT_EQ(corner.pressure, corner.shepard);
  EXPECT_NEAR(corner.pressure, t.at_centroid(0.0, 0.0), 1e-9 * t.a);
}

TEST(SensorReading, LinearReadingFallsBackToShepardWhereTheFluidIsALine) {
  // Fluid in reach moved onto one line through the point (a sheet with no thickness): the weight
  // is above 0.4 but the offsets span no plane, so the reading is the Shepard value.
  LinearPressureTank t;
  Particles& P = t.sim.particles();
  const double x0 = 0.5, y0 = 0.25, support = 3.0 * t.sim.smoothing_length();
  for (std::size_t j = 0; j < P.size(); ++j)
    if (std::abs(P.x[j] - x0) < support && std::abs(P.y[j] - y0) < support) P.y[j] = y0;
  const ProbeReading lin = t.sim.probe(x0, y0, SensorReading::Linear);
  EXPECT_GT(lin.weight, 0.4);
  EXPECT_EQ(lin.pressure, lin.shepard);
}
