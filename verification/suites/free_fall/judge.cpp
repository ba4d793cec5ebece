#include "verification/suites/free_fall/judge.hpp"

#include <cmath>

#include "solver/wedge_geometry.hpp"

namespace slamsph::verification::free_fall {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Momentum theory for one mass with the given wetted width: Wagner's (an upper bound on the
// force of the exact similarity solution) or von Kármán's (a lower bound).
std::vector<FreeFallState> theory(const Scene& base, double mass, WettedWidth w) {
  FreeFallParameters p;
  p.width = w;
  p.mass = mass;
  p.deadrise = base.wedge->geometry.deadrise_deg * kPi / 180.0;
  p.rho = base.fluid.rho0;
  p.entry_speed = base.wedge->motion.velocity;
  p.gravity = std::abs(base.gravity);
  p.half_breadth = wedge_outline(base.wedge->geometry).right_knuckle.x;
  return momentum_theory_free_fall(p, base.run.end_time, 2e-4);
}

double theory_loss(const Scene& base, const std::vector<FreeFallState>& s) {
  std::vector<double> tt, vv;
  for (const auto& x : s) tt.push_back(x.t), vv.push_back(x.velocity);
  return fluid_speed_loss(base.wedge->motion.velocity, std::abs(base.gravity), kWindow, at_time(tt, vv, kWindow));
}

}  // namespace

std::vector<TheoryComparison> compare_with_momentum_theory(const Scene& base,
                                                           const std::vector<FallRun>& runs) {
  const double g = std::abs(base.gravity);
  std::vector<TheoryComparison> out;
  for (const FallRun& f : runs) {
    if (!f.has_kinematics()) continue;
    TheoryComparison c;
    c.run = &f;
    c.wagner = theory(base, f.mass, WettedWidth::Wagner);
    c.von_karman = theory(base, f.mass, WettedWidth::VonKarman);
    c.v0 = f.v.front();
    c.loss_sph = fluid_speed_loss(c.v0, g, kWindow, at_time(f.t, f.v, kWindow));
    c.loss_wagner = theory_loss(base, c.wagner);
    c.loss_von_karman = theory_loss(base, c.von_karman);
    c.band = (c.loss_sph - c.loss_von_karman) / (c.loss_wagner - c.loss_von_karman);
    out.push_back(c);
  }
  return out;
}

MassEffect mass_effect(const std::vector<TheoryComparison>& compared) {
  if (compared.size() != 2) return {std::nan(""), std::nan("")};
  return {compared[0].loss_sph / compared[1].loss_sph,
          compared[0].loss_wagner / compared[1].loss_wagner};
}

void judge(suites::MetricBook& book, const FreeFallOptions& o, const std::vector<FallRun>& runs,
           const std::vector<TheoryComparison>& compared) {
  if (o.judge_decay) {
    std::size_t k = 0;
    for (const FallRun& f : runs) {
      const bool has = k < compared.size() && compared[k].run == &f;
      book.record(f.name, "decay_within_momentum_bounds", has ? compared[k].band : std::nan(""));
      if (has) ++k;
    }
  }
  const MassEffect m = mass_effect(compared);
  book.record("thesis density against true mass", "mass_effect_ratio_error",
              compared.size() == 2 ? std::abs(m.sph / m.theory - 1.0) : std::nan(""));
}

}  // namespace slamsph::verification::free_fall
