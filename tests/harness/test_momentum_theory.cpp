// Von Kármán / Wagner momentum theory of a falling wedge against its closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "verification/theory/momentum_theory.hpp"

using namespace slamsph::verification;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

TEST(HarnessMomentumTheory, WithoutGravityMomentumIsShared) {
  // g = 0: (M + m_a) V = M V0 at every instant, with m_a = rho pi c^2 / 2 and c = pi zeta / (2 tan b).
  FreeFallParameters p;
  p.mass = 100.0;
  p.deadrise = 30.0 * kPi / 180.0;
  p.entry_speed = 2.5;
  p.gravity = 0.0;
  const auto s = momentum_theory_free_fall(p, 0.05, 0.001);
  ASSERT_EQ(s.size(), 51u);
  for (const auto& x : s) {
    const double c = kPi * x.penetration / (2.0 * std::tan(p.deadrise));
    const double ma = 1000.0 * kPi * c * c / 2.0;
    // ODE tolerance 1e-10 relative.
    EXPECT_NEAR((p.mass + ma) * x.velocity, p.mass * p.entry_speed, 1e-7 * p.mass * p.entry_speed);
  }
  // Early on the added mass is small: at 1 ms, c = 6.8 mm and m_a = 0.073 kg/m = 7e-4 M, so zeta
  // falls short of V0 t by a few parts in 1e4 (it must fall short, not exceed).
  EXPECT_NEAR(s[1].penetration, 2.5e-3, 1e-3 * 2.5e-3);
  EXPECT_LT(s[1].penetration, 2.5e-3);
  EXPECT_LT(s.back().velocity, p.entry_speed);
}

TEST(HarnessMomentumTheory, ImpulseOfGravityAddsToTheMomentum) {
  // With gravity: (M + m_a) V = M (V0 + g t).
  FreeFallParameters p;
  p.mass = 150.0;
  p.deadrise = 37.3 * kPi / 180.0;
  p.entry_speed = 2.52;
  p.half_breadth = 0.05;  // the added mass stops growing once c reaches 5 cm
  const auto s = momentum_theory_free_fall(p, 0.1, 0.005);
  for (const auto& x : s) {
    const double c = std::min(kPi * x.penetration / (2.0 * std::tan(p.deadrise)), 0.05);
    const double ma = 1000.0 * kPi * c * c / 2.0;
    EXPECT_NEAR((p.mass + ma) * x.velocity, p.mass * (2.52 + 9.81 * x.t), 1e-7 * p.mass * 3.5);
  }
}

TEST(HarnessMomentumTheory, VonKarmanDeceleratesLessThanWagner) {
  // The same body with von Kármán's narrower wetted width (2/pi of Wagner's) gains less added
  // mass: at equal penetration m_a is (2/pi)^2 of Wagner's, so it keeps more of its speed.
  FreeFallParameters w;
  w.mass = 80.0;
  w.deadrise = 35.0 * kPi / 180.0;
  w.entry_speed = 3.0;
  w.gravity = 0.0;
  FreeFallParameters k = w;
  k.width = WettedWidth::VonKarman;
  const auto a = momentum_theory_free_fall(w, 0.03, 0.03);
  const auto b = momentum_theory_free_fall(k, 0.03, 0.03);
  EXPECT_GT(b.back().velocity, a.back().velocity);
  const double c = b.back().penetration / std::tan(w.deadrise);
  EXPECT_NEAR((80.0 + 1000.0 * kPi * c * c / 2.0) * b.back().velocity, 240.0, 1e-7 * 240.0);
}
