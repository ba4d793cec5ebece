// The scheme's terms on lattices, against what the mathematics says they must give.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include "lattice.hpp"
#include "solver/equation_of_state.hpp"
#include "solver/kernel.hpp"
#include "solver/neighbour_list.hpp"
#include "solver/scheme.hpp"
#include "solver/terms/viscous_penalty.hpp"

using namespace slamsph;
using slamsph::testing::interior;
using slamsph::testing::lattice_box;
using slamsph::testing::sorted_neighbour_list;
using slamsph::testing::square_lattice;

namespace {

SchemeConfig quintic_config(double dx) {
  SchemeConfig c;
  c.kernel = KernelType::Quintic;
  c.h = 1.33 * dx;
  return c;
}

const TaitEquationOfState kEos(1000.0, 40.0, 7.0);

}  // namespace

TEST(EquationOfState, TaitRoundTripAndReferenceState) {
  EXPECT_EQ(kEos.pressure(1000.0), 0.0);
  for (double rho : {980.0, 999.0, 1000.5, 1010.0, 1050.0})
    EXPECT_NEAR(kEos.density(kEos.pressure(rho)), rho, 1e-10 * rho);
  for (double p : {-2000.0, 0.0, 9810.0, 2.0e5}) EXPECT_NEAR(kEos.pressure(kEos.density(p)), p, 1e-9 * 2e5);
  // dp/drho at rho0 is c0^2 (linearised Tait); central difference, step 1e-4 rho0.
  const double e = 0.1;
  EXPECT_NEAR((kEos.pressure(1000.0 + e) - kEos.pressure(1000.0 - e)) / (2 * e), 1600.0, 1e-3);
  // gamma != 7 goes through pow(): same closed form.
  const TaitEquationOfState eos3(1000.0, 40.0, 3.0);
  EXPECT_NEAR(eos3.pressure(1010.0), 1000.0 * 1600.0 / 3.0 * (std::pow(1.01, 3) - 1.0), 1e-8);
}

TEST(GradientCorrection, ReproducesLinearFieldsOnPerturbedParticles) {
  const int n = 24;
  const double dx = 0.01;
  Particles P = square_lattice(n, dx, 0.25);
  SchemeConfig c = quintic_config(dx);
  const Scheme scheme(c, kEos);
  P.allocate_scratch(scheme.fields());
  const NeighbourList list = sorted_neighbour_list(P, lattice_box(n, dx), scheme);
  scheme.kernel_sums(P, list, false);
  scheme.gradient_correction(P, list);

  // f = 3 + 2 x - 5 y: the corrected difference gradient sum_j V_j (f_j - f_i) L_i grad W_ij
  // equals (2, -5) exactly, up to round-off, wherever L_i is the inverse (not the guarded I).
  auto f = [](double x, double y) { return 3.0 + 2.0 * x - 5.0 * y; };
  const QuinticKernel k(c.h);
  int checked = 0;
  for (std::uint32_t i = 0; i < P.size(); ++i) {
    double gx = 0, gy = 0;
    for (const std::uint32_t* it = list.begin(i); it != list.end(i); ++it) {
        const std::uint32_t j = *it;
        const double rx = P.x[i] - P.x[j], ry = P.y[i] - P.y[j];
        const double d = std::hypot(rx, ry);
        if (d >= k.support) continue;
        const double wx = k.F(d) * rx, wy = k.F(d) * ry;
        const double cx = P.L00[i] * wx + P.L01[i] * wy, cy = P.L10[i] * wx + P.L11[i] * wy;
        const double df = f(P.x[j], P.y[j]) - f(P.x[i], P.y[i]);
        gx += P.volume[j] * df * cx;
        gy += P.volume[j] * df * cy;
      }
    const bool guarded = P.L00[i] == 1.0 && P.L01[i] == 0.0 && P.L10[i] == 0.0 && P.L11[i] == 1.0;
    if (guarded) continue;
    // Round-off: ~45 terms of size |f| ~ 5 with V |grad W| ~ 1/dx, summed and multiplied by L.
    EXPECT_NEAR(gx, 2.0, 1e-10);
    EXPECT_NEAR(gy, -5.0, 1e-10);
    ++checked;
  }
  // Every particle of a full square has enough support for the correction (det M >= 0.1).
  EXPECT_EQ(checked, n * n);
}

TEST(GradientCorrection, GuardKeepsIsolatedParticlesUncorrected) {
  Particles P;
  P.add(0.5, 0.5, 1000.0, Phase::Fluid);
  P.add(0.51, 0.5, 1000.0, Phase::Fluid);  // a pair: M has rank one
  const Scheme scheme(quintic_config(0.01), kEos);
  P.allocate_scratch(scheme.fields());
  const NeighbourList list = sorted_neighbour_list(P, Box{0, 0, 1, 1}, scheme);
  scheme.kernel_sums(P, list, false);
  scheme.gradient_correction(P, list);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(P.L00[i], 1.0);
    EXPECT_EQ(P.L01[i], 0.0);
    EXPECT_EQ(P.L10[i], 0.0);
    EXPECT_EQ(P.L11[i], 1.0);
    EXPECT_TRUE(std::isfinite(P.L00[i]));
  }
}

TEST(DensityFilter, KeepsAConstantField) {
  const int n = 20;
  const double dx = 0.01;
  Particles P = square_lattice(n, dx, 0.3);
  for (double& r : P.rho) r = 1012.5;
  const Scheme scheme(quintic_config(dx), kEos);
  P.allocate_scratch(scheme.fields());
  const NeighbourList list = sorted_neighbour_list(P, lattice_box(n, dx), scheme);
  scheme.kernel_sums(P, list, true);
  // (3.39) is a Shepard average: exact for a constant, edges and disorder included.
  for (double r : P.rho) EXPECT_NEAR(r, 1012.5, 1e-10);
}

TEST(DensityFilter, SmoothsANoisyField) {
  const int n = 20;
  const double dx = 0.01;
  Particles P = square_lattice(n, dx);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double& r : P.rho) r = 1000.0 + u(rng);
  SchemeConfig c = quintic_config(dx);
  c.filter_free_surface = true;  // the Shepard average itself, everywhere
  const Scheme scheme(c, kEos);
  P.allocate_scratch(scheme.fields());
  const NeighbourList list = sorted_neighbour_list(P, lattice_box(n, dx), scheme);
  auto variance = [&] {
    double s = 0, s2 = 0;
    for (double r : P.rho) s += r, s2 += r * r;
    const double N = static_cast<double>(P.size());
    const double m = s / N;
    return s2 / N - m * m;
  };
  const double before = variance();
  scheme.kernel_sums(P, list, true);
  // Averaging over ~44 neighbours with weights W divides the variance of white noise by about
  // sum(W^2)/(sum W)^2 ~ 1/15 on this lattice; asserting a factor 5 leaves room for edge particles.
  EXPECT_LT(variance(), before / 5.0);
}

TEST(ParticleShifting, ZeroOnAPerfectLattice) {
  const int n = 24;
  const double dx = 0.01;
  Particles P = square_lattice(n, dx);
  // Velocities that differ from particle to particle, so that u_cff = |delta u| > 0 (3.43).
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < P.size(); ++i) P.vx[i] = u(rng), P.vy[i] = u(rng);
  const Scheme scheme(quintic_config(dx), kEos);
  P.allocate_scratch(scheme.fields());
  const NeighbourList list = sorted_neighbour_list(P, lattice_box(n, dx), scheme);
  scheme.kernel_sums(P, list, false);
  const double support = scheme.support();
  int interior_count = 0;
  double edge_max = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const double s = std::hypot(P.shift_x[i], P.shift_y[i]);
    if (interior(P, i, n, dx, support)) {
      // The sum of r_ij / r^3 over a symmetric neighbourhood cancels; scale of one term:
      // r0^2 u_cff / dx^2 ~ 5 u_cff, so 1e-12 is round-off.
      EXPECT_LT(s, 1e-12) << "particle " << P.id[i];
      EXPECT_GT(std::hypot(P.du_x[i], P.du_y[i]), 0.0);
      ++interior_count;
    } else {
      edge_max = std::max(edge_max, s);
    }
  }
  EXPECT_GT(interior_count, 100);
  // At the edges the neighbourhood is one-sided and the shift is not zero: the test is not vacuous.
  EXPECT_GT(edge_max, 1e-3);
}

TEST(ParticleShifting, PushesACrowdedParticleAway) {
  const int n = 24;
  const double dx = 0.01;
  Particles P = square_lattice(n, dx);
  // Move the centre particle towards its right neighbour: the shift must push it back (-x).
  const std::size_t c = (n / 2) * n + n / 2;
  P.x[c] += 0.3 * dx;
  for (std::size_t i = 0; i < P.size(); ++i) P.vx[i] = (i % 2) ? 0.1 : -0.1;
  const Scheme scheme(quintic_config(dx), kEos);
  P.allocate_scratch(scheme.fields());
  const NeighbourList list = sorted_neighbour_list(P, lattice_box(n, dx), scheme);
  scheme.kernel_sums(P, list, false);
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.id[i] == c) {
      EXPECT_LT(P.shift_x[i], 0.0);
      EXPECT_NEAR(P.shift_y[i], 0.0, 1e-12);
    }
}

TEST(DensityFilter, LeavesFreeSurfaceParticlesAlone) {
  // By default (3.39) skips particles whose neighbour count is below the free-surface threshold:
  // on a square patch those are the edge particles, which keep their density exactly.
  const int n = 20;
  const double dx = 0.01;
  Particles P = square_lattice(n, dx);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double& r : P.rho) r = 1000.0 + u(rng);
  const std::vector<double> before = P.rho;
  const Scheme scheme(quintic_config(dx), kEos);
  P.allocate_scratch(scheme.fields());
  const NeighbourList list = sorted_neighbour_list(P, lattice_box(n, dx), scheme);
  scheme.kernel_sums(P, list, true);
  std::uint16_t max_count = 0;
  for (auto c : P.neighbours) max_count = std::max(max_count, c);
  int kept = 0, filtered = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.neighbours[i] < 0.65 * max_count) {
      EXPECT_EQ(P.rho[i], before[P.id[i]]);
      ++kept;
    } else {
      filtered += P.rho[i] != before[P.id[i]];
    }
  }
  EXPECT_GT(kept, 0);
  EXPECT_GT(filtered, 100);
}

namespace {
// Fluid over the top rows of a square lattice, the bottom `wall_rows` rows turned into walls.
Particles tank_bottom(int n, double dx, int wall_rows, double jitter) {
  Particles P = square_lattice(n, dx, jitter);
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.y[i] < wall_rows * dx) P.phase[i] = static_cast<std::uint8_t>(Phase::Wall);
  return P;
}
}  // namespace

TEST(WallPressure, ExtrapolationHoldsTheHydrostaticPressureAtTheWalls) {
  // Fluid pressure rho0 g (H - y) set exactly; each fluid term of the extrapolation is then
  // p_f + rho_f g (y_f - y_w) = rho0 g (H - y_w) + (rho_f - rho0) g (y_f - y_w), so the wall
  // pressure is hydrostatic up to the compressibility of rho_f: |rho_f / rho0 - 1| <= g H / c0^2
  // (linearised Tait) over |y_f - y_w| <= 3h, on perturbed particles too.
  const int n = 30, wall_rows = 4;
  const double dx = 0.01, g = 9.81, H = n * dx;
  Particles P = tank_bottom(n, dx, wall_rows, 0.2);
  SchemeConfig c = quintic_config(dx);
  c.params.gravity = -g;
  const Scheme scheme(c, kEos);
  P.allocate_scratch(scheme.fields());
  const NeighbourList list = sorted_neighbour_list(P, lattice_box(n, dx), scheme);
  for (std::size_t i = 0; i < P.size(); ++i) P.rho[i] = kEos.density(1000.0 * g * (H - P.y[i]));
  scheme.kernel_sums(P, list, false);
  scheme.pressure(P);
  for (std::size_t i = 0; i < P.size(); ++i) P.p[i] = 1000.0 * g * (H - P.y[i]);
  scheme.wall_pressure(P, list, 0.0, 0.0);
  const double bound = 1000.0 * (g * H / (kEos.c0 * kEos.c0)) * g * 3.0 * c.h;
  const QuinticKernel k(c.h);
  int walls = 0, wetted = 0;
  for (std::uint32_t i = 0; i < P.size(); ++i) {
    if (P.phase[i] != static_cast<std::uint8_t>(Phase::Wall)) continue;
    ++walls;
    bool reached = false;  // some fluid particle inside the support
    for (const std::uint32_t* it = list.begin(i); it != list.end(i); ++it)
      reached = reached || (P.phase[*it] == static_cast<std::uint8_t>(Phase::Fluid) &&
                            std::hypot(P.x[i] - P.x[*it], P.y[i] - P.y[*it]) < k.support);
    if (!reached) {
      EXPECT_EQ(P.p[i], 0.0);  // the deepest layer, 4 dx = 3.01 h below the fluid
      continue;
    }
    ++wetted;
    const double exact = 1000.0 * g * (H - P.y[i]);
    EXPECT_NEAR(P.p[i], exact, bound) << "wall particle at y = " << P.y[i];
    EXPECT_NEAR(P.rho[i], kEos.density(P.p[i]), 1e-9);  // rho consistent with p (3.33)
    EXPECT_NEAR(P.p_over_psi2[i], P.p[i] / (P.psi[i] * P.psi[i]), 1e-9 * std::abs(P.p[i]));
  }
  EXPECT_EQ(walls, n * wall_rows);
  EXPECT_GE(wetted, n * (wall_rows - 1));  // the three layers within 3h of the fluid
}

TEST(WallPressure, ParticlesWithoutFluidTakeZeroAndTheBodyItsAcceleration) {
  // A body particle under fluid at uniform pressure p0 without gravity: p_w = p0 - a . (sum rho_f
  // r_wf W / sum W); a body accelerating into the fluid (a along r_fw) raises its pressure. A wall
  // particle with no fluid in reach takes p = 0 and rho = rho0.
  const double dx = 0.01;
  const int n = 20;
  Particles P = square_lattice(n, dx);
  // Bottom rows solid, plus one wall particle far away.
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.y[i] < 4 * dx) P.phase[i] = static_cast<std::uint8_t>(Phase::Solid);
  P.add(5.0, 5.0, 1010.0, Phase::Wall);
  SchemeConfig c = quintic_config(dx);
  c.params.gravity = 0.0;
  const Scheme scheme(c, kEos);
  P.allocate_scratch(scheme.fields());
  const NeighbourList list = sorted_neighbour_list(P, Box{-dx, -dx, 6.0, 6.0}, scheme);
  scheme.kernel_sums(P, list, false);
  for (double& r : P.rho) r = 1000.0;
  scheme.pressure(P);
  const double p0 = 2000.0, a = 5.0;  // body accelerating upward (into the fluid above it)
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.phase[i] == static_cast<std::uint8_t>(Phase::Fluid)) P.p[i] = p0;
  scheme.wall_pressure(P, list, 0.0, a);
  const QuinticKernel k(c.h);
  int checked = 0;
  for (std::uint32_t w = 0; w < P.size(); ++w) {
    if (P.phase[w] == static_cast<std::uint8_t>(Phase::Wall)) {
      EXPECT_EQ(P.p[w], 0.0);
      EXPECT_EQ(P.rho[w], 1000.0);
      continue;
    }
    if (P.phase[w] != static_cast<std::uint8_t>(Phase::Solid)) continue;
    double sw = 0.0, sy = 0.0;
    for (const std::uint32_t* it = list.begin(w); it != list.end(w); ++it)
      if (P.phase[*it] == static_cast<std::uint8_t>(Phase::Fluid)) {
        const double W = k.W(std::hypot(P.x[w] - P.x[*it], P.y[w] - P.y[*it]));
        sw += W;
        sy += 1000.0 * (P.y[*it] - P.y[w]) * W;  // rho_f r_fw . e_y
      }
    if (sw == 0.0) continue;
    // The fluid lies above (r_fw . e_y > 0): the extra term a * rho * mean height is positive.
    EXPECT_NEAR(P.p[w], p0 + a * sy / sw, 1e-9 * p0);
    EXPECT_GT(P.p[w], p0);
    ++checked;
  }
  EXPECT_GT(checked, n);
}

TEST(GradientCorrection, ForcePassComputesTheSameMatricesAsTheirOwnPass) {
  // forces() sums L_i (3.38) over the buffers of its own pair loop: the same terms in the same
  // order as the correction pass, so the matrices agree to the last bit, for the fluid and for
  // the walls (whose continuity (3.34) takes their own L).
  const int n = 24, wall_rows = 4;
  const double dx = 0.01;
  Particles P = tank_bottom(n, dx, wall_rows, 0.25);
  const Scheme scheme(quintic_config(dx), kEos);
  P.allocate_scratch(scheme.fields());
  const NeighbourList list = sorted_neighbour_list(P, lattice_box(n, dx), scheme);
  for (std::size_t i = 0; i < P.size(); ++i) P.rho[i] = 1000.0 + 0.5 * std::sin(37.0 * P.x[i]);
  scheme.kernel_sums(P, list, false);
  scheme.pressure(P);
  scheme.wall_pressure(P, list, 0.0, 0.0);
  scheme.gradient_correction(P, list);
  const std::vector<double> l00 = P.L00, l01 = P.L01, l10 = P.L10, l11 = P.L11;
  for (double* v : {P.L00.data(), P.L01.data(), P.L10.data(), P.L11.data()})
    std::fill(v, v + P.size(), -7.0);
  scheme.forces(P, list);
  int corrected = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    SCOPED_TRACE(::testing::Message() << "particle " << i);
    EXPECT_EQ(P.L00[i], l00[i]);
    EXPECT_EQ(P.L01[i], l01[i]);
    EXPECT_EQ(P.L10[i], l10[i]);
    EXPECT_EQ(P.L11[i], l11[i]);
    corrected += P.L00[i] != 1.0;
  }
  // Not only the guarded L = I: the interior and the wet wall rows are corrected.
  EXPECT_GT(corrected, n * (n - 2 * wall_rows));
}

TEST(Momentum, PlainPressureGradientConservesMomentumAndTheCorrectedOneDoesNot) {
  // With grad W_ij antisymmetric the pressure pair forces m_i a_ij cancel pairwise, so
  // sum_i m_i a_i = 0 (m_i = rho_i / psi_i, gravity and viscosity off) to round-off; with
  // L_i grad W_ij they do not, on disordered particles with a non-uniform pressure.
  const int n = 16;
  const double dx = 0.01;
  auto net_force = [&](bool correct_pressure) {
    Particles P = square_lattice(n, dx, 0.25, 3);
    SchemeConfig c = quintic_config(dx);
    c.viscosity = false;
    c.free_surface = false;
    c.shifting = false;
    c.extrapolated_wall_pressure = false;
    c.correct_pressure_gradient = correct_pressure;
    const Scheme scheme(c, kEos);
    P.allocate_scratch(scheme.fields());
    const NeighbourList list = sorted_neighbour_list(P, lattice_box(n, dx), scheme);
    for (std::size_t i = 0; i < P.size(); ++i)
      P.rho[i] = 1000.0 + 5.0 * std::sin(40.0 * P.x[i]) * std::cos(30.0 * P.y[i]);
    scheme.evaluate(P, list, false);
    double fx = 0.0, fy = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < P.size(); ++i) {
      const double m = P.rho[i] / P.psi[i];
      fx += m * P.ax[i];
      fy += m * P.ay[i];
      scale += m * std::hypot(P.ax[i], P.ay[i]);
    }
    return std::hypot(fx, fy) / scale;
  };
  EXPECT_LT(net_force(false), 1e-12);
  EXPECT_GT(net_force(true), 1e-4);
}

TEST(ViscousPenalty, WeightedHarmonicMeanOfThePhaseViscosities) {
  // (4.3) with c^f = 1 - c^s: the fluid's viscosity without solid, the solid's inside it, and
  // nu_f / (1 - c) in between as nu_s grows without bound.
  const double nf = 1e-6, ns = 1.0;
  EXPECT_DOUBLE_EQ(penalty_viscosity(0.0, nf, ns), nf);
  EXPECT_DOUBLE_EQ(penalty_viscosity(1.0, nf, ns), ns);
  EXPECT_NEAR(penalty_viscosity(0.5, nf, ns), 1.0 / (0.5 / ns + 0.5 / nf), 1e-20);
  EXPECT_NEAR(penalty_viscosity(0.5, nf, 1e12), 2.0 * nf, 1e-15 * nf);
}

TEST(ViscousPenalty, ViscosityRisesTowardsTheSolidAndIsTheFluidsBeyondTheSupport) {
  // Solid rows at the bottom of a lattice: rows farther than 3h from the solid keep nu_f exactly;
  // nearer, nu_i follows (4.1) and (4.3) with the solid colour summed here over every particle
  // (not the neighbour list), and it falls with the distance from the solid.
  const int n = 20;
  const double dx = 0.01, nf = 1e-6, ns = 1.0;
  Particles P = square_lattice(n, dx);
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.y[i] < 4 * dx) P.phase[i] = static_cast<std::uint8_t>(Phase::Solid);
  SchemeConfig c = quintic_config(dx);
  c.viscous_penalty = true;
  c.fluid_viscosity = nf;
  c.solid_viscosity = ns;
  c.params.viscous_factor = 8.0 * nf;
  const Scheme scheme(c, kEos);
  EXPECT_TRUE(scheme.fields().has(Field::ViscousPenalty));
  P.allocate_scratch(scheme.fields());
  ASSERT_EQ(P.nu.size(), P.size());
  const NeighbourList list = sorted_neighbour_list(P, lattice_box(n, dx), scheme);
  scheme.evaluate(P, list, false);
  const QuinticKernel k(c.h);
  std::vector<double> row_nu(n, 0.0);
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.phase[i] != static_cast<std::uint8_t>(Phase::Fluid)) continue;
    double ws = 0.0, w = 0.0;
    for (std::size_t j = 0; j < P.size(); ++j) {
      const double W = k.W(std::hypot(P.x[i] - P.x[j], P.y[i] - P.y[j]));
      w += W;
      if (P.phase[j] == static_cast<std::uint8_t>(Phase::Solid)) ws += W;
    }
    EXPECT_NEAR(P.nu[i], penalty_viscosity(ws / w, nf, ns), 1e-12 * P.nu[i]);
    const double gap = P.y[i] - 3.5 * dx;  // from the top row of the solid
    if (gap >= k.support) {
      EXPECT_EQ(P.nu[i], nf);
    }
    if (std::abs(P.x[i] - 0.5 * n * dx) < dx) row_nu[static_cast<int>(P.y[i] / dx)] = P.nu[i];
  }
  // The first fluid row, dx/2 above the solid's edge, has solid over less than half its support
  // (about 0.3 of it): nu between nu_f and 2 nu_f.
  EXPECT_GT(row_nu[4], 1.2 * nf);
  EXPECT_LT(row_nu[4], 2.0 * nf);
  // Rows 5 and 6 still reach the solid's top row (3h = 3.99 dx), row 7 no longer does.
  for (int r = 5; r <= 7; ++r) EXPECT_LT(row_nu[r], row_nu[r - 1]) << "row " << r;
  EXPECT_EQ(row_nu[7], nf);
}

namespace {
// d rho / dt of the force pass with the particles at rest, so that continuity (3.34) adds nothing
// and what remains is the density diffusion with coefficient delta h c0 = `coefficient`.
std::vector<double> diffusion_rate(Particles& P, const Box& box, double dx, double coefficient,
                                   const std::function<double(double, double)>& rho) {
  SchemeConfig c = quintic_config(dx);
  c.free_surface = false;
  c.shifting = false;
  c.extrapolated_wall_pressure = false;
  c.params.density_diffusion = coefficient;
  const Scheme scheme(c, kEos);
  P.allocate_scratch(scheme.fields());
  const NeighbourList list = sorted_neighbour_list(P, box, scheme);
  for (std::size_t i = 0; i < P.size(); ++i) {
    P.rho[i] = rho(P.x[i], P.y[i]);
    P.vx[i] = P.vy[i] = 0.0;
  }
  scheme.kernel_sums(P, list, false);
  scheme.pressure(P);
  scheme.forces(P, list);
  return P.drho;
}

[[gnu::noinline]] double wavy_density(double x, double y) {
  return 1000.0 + 4.0 * std::sin(41.0 * x) * std::cos(29.0 * y);
}
}  // namespace

TEST(DensityDiffusion, IsTheLaplacianOfTheDensityInTheInterior) {
  // 2 sum_j (rho_j - rho_i) (r_ji . grad_i W_ij) / r^2 V_j -> lap(rho): on a regular lattice the
  // first-order part cancels by symmetry and the second-order part is the kernel's second moment,
  // -(1/2) int F r^2 dV = 1 per unit trace of the Hessian. rho = 1000 + a x^2 + b y^2 has
  // lap(rho) = 2 (a + b) everywhere, so delta h c0 lap(rho) is the rate at every interior particle.
  const int n = 40;
  const double dx = 0.01, a = 300.0, b = -120.0, k = 0.1 * 1.33 * dx * 40.0;
  Particles P = square_lattice(n, dx);
  const auto rate = diffusion_rate(P, lattice_box(n, dx), dx, k, [&](double x, double y) {
    return 1000.0 + a * x * x + b * y * y;
  });
  int checked = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    // Two supports from the edges, so that the neighbours' volumes 1/psi_j are the lattice's too
    // (nearer, the cut supports of the neighbours leave a first-order part of a few 1e-3).
    if (!interior(P, i, n, dx, 8.0 * dx)) continue;
    // The quintic's lattice second moment at h = 1.33 dx, -sum_j F x_j^2 / sum_j W_j, is 1.00087
    // (0.09 % above the continuous 1); 2e-3 leaves room for it and nothing else.
    EXPECT_NEAR(rate[i], k * 2.0 * (a + b), 2e-3 * k * 2.0 * std::abs(a + b));
    ++checked;
  }
  EXPECT_GT(checked, 300);
  // And a uniform density gives no rate at all, boundary particles included.
  Particles Q = square_lattice(n, dx, 0.25);
  const auto still = diffusion_rate(Q, lattice_box(n, dx), dx, k, [](double, double) { return 1003.0; });
  for (double r : still) EXPECT_EQ(r, 0.0);
}

TEST(DensityDiffusion, ExchangesDensityBetweenFluidPairsOnlyAndConservesItsVolumeSum) {
  // The pair kernel -F(r_ij) V_i V_j is symmetric in i and j and the difference antisymmetric, so
  // sum_i V_i d rho_i/dt = 0 over the fluid for any density field on any particles; the walls
  // neither give nor take (their density is not a fluid state), so a wall density far from the
  // fluid's leaves the fluid rates as they are.
  const int n = 20, wall_rows = 4;
  const double dx = 0.01, k = 0.1 * 1.33 * dx * 40.0;
  // One compiled body and one set of positions for both runs: built or inlined twice, the
  // compiler may contract an expression into an FMA in one place and not the other, and the two
  // runs would then differ in the last bit before the walls' density could make them.
  const auto field = &wavy_density;
  Particles P = tank_bottom(n, dx, wall_rows, 0.25);
  Particles Q = P;
  const auto rate = diffusion_rate(P, lattice_box(n, dx), dx, k, field);
  double sum = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.phase[i] == static_cast<std::uint8_t>(Phase::Fluid)) {
      sum += P.volume[i] * rate[i];
      scale += P.volume[i] * std::abs(rate[i]);
    }
  EXPECT_GT(scale, 0.0);
  EXPECT_LT(std::abs(sum), 1e-12 * scale);
  const auto with_dense_walls = diffusion_rate(Q, lattice_box(n, dx), dx, k, [&](double x, double y) {
    return y < wall_rows * dx ? 1100.0 : field(x, y);
  });
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.phase[i] == static_cast<std::uint8_t>(Phase::Fluid)) {
      EXPECT_EQ(with_dense_walls[i], rate[i]);
    }
  }
}

TEST(BodyLoad, IsMinusTheFluidsForceAndMomentFromTheBody) {
  // Fluid around a solid block, with disturbed densities, and no gravity, viscosity or gradient
  // correction: the fluid-fluid pairs of (3.35) are then equal, opposite and central, so the
  // fluid's total force sum m_i a_i (m_i = rho_i / psi_i) and its moment about any point are those
  // the body exerts on it. The body's load must be their negatives, to round-off.
  const int n = 24;
  const double dx = 0.01;
  Particles P = square_lattice(n, dx, 0.2);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < P.size(); ++i) {
    P.rho[i] = 1000.0 * (1.0 + 0.003 * u(rng));
    // A block off-centre in x, so that the moment is not zero by symmetry.
    if (P.x[i] > 0.06 && P.x[i] < 0.13 && P.y[i] > 0.08 && P.y[i] < 0.16)
      P.phase[i] = static_cast<std::uint8_t>(Phase::Solid);
  }
  SchemeConfig c = quintic_config(dx);
  c.gradient_correction = false;
  c.correct_pressure_gradient = false;
  c.viscosity = false;
  c.free_surface = false;
  c.shifting = false;
  c.extrapolated_wall_pressure = false;
  const Scheme scheme(c, kEos);
  P.allocate_scratch(scheme.fields());
  const NeighbourList list = sorted_neighbour_list(P, lattice_box(n, dx), scheme);
  scheme.evaluate(P, list, false);
  const double cx = 0.1, cy = 0.12;
  double fx = 0.0, fy = 0.0, tz = 0.0, scale = 0.0, moment_scale = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.phase[i] != static_cast<std::uint8_t>(Phase::Fluid)) continue;
    const double m = P.rho[i] / P.psi[i];
    fx += m * P.ax[i];
    fy += m * P.ay[i];
    tz += m * ((P.x[i] - cx) * P.ay[i] - (P.y[i] - cy) * P.ax[i]);
    scale += m * std::hypot(P.ax[i], P.ay[i]);
    moment_scale += m * std::hypot(P.x[i] - cx, P.y[i] - cy) * std::hypot(P.ax[i], P.ay[i]);
  }
  const BodyLoad load = scheme.body_load(P, list, cx, cy);
  // Not vacuous: the body's share is a sizeable part of the fluid's forces.
  EXPECT_GT(std::hypot(load.fx, load.fy), 1e-3 * scale);
  EXPECT_GT(std::abs(load.torque), 1e-4 * moment_scale);
  EXPECT_NEAR(load.fx, -fx, 1e-12 * scale);
  EXPECT_NEAR(load.fy, -fy, 1e-12 * scale);
  EXPECT_NEAR(load.torque, -tz, 1e-12 * moment_scale);
}
