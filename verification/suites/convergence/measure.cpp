#include "verification/suites/convergence/measure.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "solver/cell_grid.hpp"
#include "solver/equation_of_state.hpp"
#include "solver/neighbour_list.hpp"
#include "solver/particles.hpp"
#include "solver/scheme.hpp"
#include "verification/suites/common/suite_support.hpp"
#include "verification/suites/convergence/fields.hpp"
#include "verification/suites/convergence/plan.hpp"

namespace slamsph::verification::suites::convergence {
namespace {

// The particles with the prescribed state and the solver's rates on them: with the gradient
// correction in P.ax, P.ay, P.drho (and P.L), without it in the *_plain copies.
struct PreparedLevel {
  Particles P;
  NeighbourList list;
  std::vector<double> ax_plain, ay_plain, drho_plain;
  // The viscous term alone (p = 0, no gravity), with and without L.
  std::vector<double> vx_corr, vy_corr, vx_plain, vy_plain;
};

// The solver's passes with only the terms under test: no gravity, viscosity, density filter, free
// surface or shifting.
SchemeConfig pass_config(KernelType type, double h, bool gradient_correction) {
  SchemeConfig cfg;
  cfg.kernel = type;
  cfg.h = h;
  cfg.density_filter = false;
  cfg.free_surface = false;
  cfg.shifting = false;
  cfg.viscosity = false;
  cfg.params.gravity = 0.0;
  cfg.params.viscous_factor = 0.0;
  cfg.gradient_correction = gradient_correction;
  return cfg;
}

// The same passes with only the viscous term of (3.35): uniform viscosity nu (K nu = 8 nu).
SchemeConfig viscous_config(KernelType type, double h, bool gradient_correction) {
  SchemeConfig cfg = pass_config(type, h, gradient_correction);
  cfg.viscosity = true;
  cfg.params.viscous_factor = kViscousK * kNu;
  return cfg;
}

// The viscous rates on a copy of the particles (positions and velocities) at uniform density rho0,
// so that p = 0 and only the viscous term is left; the copy's own volumes and L, from the same
// positions and list as those of P.
void run_viscous_passes(KernelType type, double h, PreparedLevel& L) {
  const TaitEquationOfState eos(kRho0, kC0, kGamma);
  const Scheme corrected(viscous_config(type, h, true), eos);
  const Scheme plain(viscous_config(type, h, false), eos);
  Particles V = L.P;
  V.allocate_scratch(corrected.fields() | plain.fields());  // zeroes the scratch fields
  corrected.kernel_sums(V, L.list, false);
  for (std::size_t i = 0; i < V.size(); ++i) V.rho[i] = kRho0;
  corrected.pressure(V);
  plain.forces(V, L.list);
  L.vx_plain = V.ax;
  L.vy_plain = V.ay;
  corrected.forces(V, L.list);
  L.vx_corr = V.ax;
  L.vy_corr = V.ay;
}

// Velocity field and rho = rho(p), so that the solver's equation of state gives back p. Set after
// the cell sort, which permutes the particles.
void prescribe_state(Particles& P, const TaitEquationOfState& eos) {
  for (std::size_t i = 0; i < P.size(); ++i) {
    const double sx = std::sin(kTwoPi * P.x[i]), cx = std::cos(kTwoPi * P.x[i]);
    const double sy = std::sin(kTwoPi * P.y[i]), cy = std::cos(kTwoPi * P.y[i]);
    P.vx[i] = kU * sx * cy;
    P.vy[i] = kU * cx * sy;
    P.rho[i] = eos.density(kP0 * sx * sy);
  }
}

// Volumes, pressure, correction matrices, and the rates with and without L.
PreparedLevel run_solver_passes(KernelType type, int n, double jitter, double h) {
  const TaitEquationOfState eos(kRho0, kC0, kGamma);
  const Scheme corrected(pass_config(type, h, true), eos);
  const Scheme plain(pass_config(type, h, false), eos);
  const double margin = kMarginSupports * corrected.support();
  if (kWindowLo < margin || 1.0 - kWindowHi < margin)
    throw std::logic_error(fmt::format("convergence suite: n = {} is too coarse for the error window "
                                       "[{}, {}] two supports from the edge",
                                       n, kWindowLo, kWindowHi));
  PreparedLevel L;
  L.P = unit_square_lattice(n, jitter, kSeed + static_cast<unsigned>(n), kRho0);
  L.P.allocate_scratch(corrected.fields());
  CellGrid grid(unit_square_box(n), corrected.list_radius());
  grid.sort(L.P);
  L.list.build(L.P, grid, corrected.list_radius());
  prescribe_state(L.P, eos);
  corrected.kernel_sums(L.P, L.list, false);
  corrected.pressure(L.P);
  corrected.gradient_correction(L.P, L.list);
  plain.forces(L.P, L.list);
  L.ax_plain = L.P.ax;
  L.ay_plain = L.P.ay;
  L.drho_plain = L.P.drho;
  corrected.forces(L.P, L.list);
  run_viscous_passes(type, h, L);
  return L;
}

// The fields at every particle, and the particles of the error window.
struct WindowFields {
  std::vector<double> f, lin;
  std::vector<std::uint32_t> inside;
};

WindowFields window_fields(const Particles& P) {
  WindowFields w;
  const std::size_t N = P.size();
  w.f.resize(N);
  w.lin.resize(N);
  for (std::uint32_t i = 0; i < N; ++i) {
    w.f[i] = field(P.x[i], P.y[i]);
    w.lin[i] = linear_field(P.x[i], P.y[i]);
    if (P.x[i] >= kWindowLo && P.x[i] <= kWindowHi && P.y[i] >= kWindowLo && P.y[i] <= kWindowHi)
      w.inside.push_back(i);
  }
  return w;
}

// The suite's own SPH sums at one particle: interpolation (and its Shepard denominator), and the
// plain, difference and corrected gradients of f and of the linear field.
struct Sums {
  double interp, shepard_den, gpx, gpy, gdx, gdy, gcx, gcy, lpx, lpy, lcx, lcy;
};

// In parallel: each particle gathers over its own list, as the solver's passes do.
template <class K>
std::vector<Sums> sph_sums(const K kernel, const PreparedLevel& L, const WindowFields& w) {
  const Particles& P = L.P;
  const double w0 = kernel.W(0.0);
  std::vector<Sums> sums(w.inside.size());
  const auto M = static_cast<std::int64_t>(w.inside.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t k = 0; k < M; ++k) {
    const std::uint32_t i = w.inside[static_cast<std::size_t>(k)];
    const double xi = P.x[i], yi = P.y[i], fi = w.f[i], li = w.lin[i];
    const double L00 = P.L00[i], L01 = P.L01[i], L10 = P.L10[i], L11 = P.L11[i];
    Sums q{P.volume[i] * fi * w0, P.volume[i] * w0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    for (const std::uint32_t* it = L.list.begin(i); it != L.list.end(i); ++it) {
      const std::uint32_t j = *it;
      const double rx = xi - P.x[j], ry = yi - P.y[j];
      const double r = std::sqrt(rx * rx + ry * ry);
      const double V = P.volume[j];
      const double wij = kernel.W(r);
      const double F = r > 0.0 ? kernel.F(r) : 0.0;
      const double wx = F * rx, wy = F * ry;  // grad_i W_ij
      const double cx = L00 * wx + L01 * wy, cy = L10 * wx + L11 * wy;
      const double fj = w.f[j], dfj = w.f[j] - fi, dl = w.lin[j] - li;
      // The sums of f fused (one rounding per pair), those of the linear field not: the rounding
      // the suite's numbers were first measured with, written out so that it does not depend on
      // how the compiler vectorises this loop.
      q.interp = std::fma(V * fj, wij, q.interp);
      q.shepard_den = std::fma(V, wij, q.shepard_den);
      q.gpx = std::fma(V * fj, wx, q.gpx);
      q.gpy = std::fma(V * fj, wy, q.gpy);
      q.gdx = std::fma(V * dfj, wx, q.gdx);
      q.gdy = std::fma(V * dfj, wy, q.gdy);
      q.gcx = std::fma(V * dfj, cx, q.gcx);
      q.gcy = std::fma(V * dfj, cy, q.gcy);
      q.lpx += V * dl * wx;
      q.lpy += V * dl * wy;
      q.lcx += V * dl * cx;
      q.lcy += V * dl * cy;
    }
    sums[static_cast<std::size_t>(k)] = q;
  }
  return sums;
}

// The norms over the window, in one thread (a fixed summation order).
void accumulate(const PreparedLevel& L, const WindowFields& w, const std::vector<Sums>& sums,
                LevelResult& out) {
  const Particles& P = L.P;
  ErrorNorm &interp_plain = out.ops["interpolation_plain"];
  ErrorNorm &interp_shepard = out.ops["interpolation_shepard"];
  ErrorNorm &grad_plain = out.ops["gradient_plain"], &grad_diff = out.ops["gradient_difference"];
  ErrorNorm &grad_corr = out.ops["gradient_corrected"];
  ErrorNorm &mom_plain = out.ops["momentum_plain"], &mom_corr = out.ops["momentum_corrected"];
  ErrorNorm &cont_plain = out.ops["continuity_plain"], &cont_corr = out.ops["continuity_corrected"];
  Gap &gap_grad = out.gaps["gradient_plain"], &gap_diff = out.gaps["gradient_difference"];
  Gap &gap_mom = out.gaps["momentum_plain"], &gap_cont = out.gaps["continuity_plain"];
  ErrorNorm &visc_plain = out.ops["viscous_plain"], &visc_corr = out.ops["viscous_corrected"];
  Gap& gap_visc = out.gaps["viscous_plain"];
  const double lin_norm = std::hypot(kLinearDx, kLinearDy);
  out.interior = w.inside.size();
  for (std::size_t k = 0; k < w.inside.size(); ++k) {
    const std::uint32_t i = w.inside[k];
    const Sums& q = sums[k];
    const double xi = P.x[i], yi = P.y[i], fi = w.f[i];
    const double gxe = field_dx(xi, yi), gye = field_dy(xi, yi);
    interp_plain.add(q.interp, 0.0, fi, 0.0);
    interp_shepard.add(q.interp / q.shepard_den, 0.0, fi, 0.0);
    grad_plain.add(q.gpx, q.gpy, gxe, gye);
    grad_diff.add(q.gdx, q.gdy, gxe, gye);
    grad_corr.add(q.gcx, q.gcy, gxe, gye);
    gap_grad.add(q.gpx, q.gpy, q.gcx, q.gcy, gxe, gye);
    gap_diff.add(q.gdx, q.gdy, q.gcx, q.gcy, gxe, gye);
    out.linear_corrected = std::max(
        out.linear_corrected, std::hypot(q.lcx - kLinearDx, q.lcy - kLinearDy) / lin_norm);
    out.linear_plain.add(q.lpx, q.lpy, kLinearDx, kLinearDy);
    // Solver terms: a = -grad p / rho_i, drho / rho = -div u.
    const double aex = -kP0 * gxe / P.rho[i], aey = -kP0 * gye / P.rho[i];
    mom_plain.add(L.ax_plain[i], L.ay_plain[i], aex, aey);
    mom_corr.add(P.ax[i], P.ay[i], aex, aey);
    gap_mom.add(L.ax_plain[i], L.ay_plain[i], P.ax[i], P.ay[i], aex, aey);
    const double div = velocity_divergence(xi, yi);
    const double rate_p = L.drho_plain[i] / P.rho[i], rate_c = P.drho[i] / P.rho[i];
    cont_plain.add(rate_p, 0.0, -div, 0.0);
    cont_corr.add(rate_c, 0.0, -div, 0.0);
    gap_cont.add(rate_p, 0.0, rate_c, 0.0, -div, 0.0);
    // Viscous term: nu (lap u + 2 grad div u) = -24 pi^2 nu u for this u (fields.hpp).
    const double vex = viscous_rate_factor() * P.vx[i], vey = viscous_rate_factor() * P.vy[i];
    visc_plain.add(L.vx_plain[i], L.vy_plain[i], vex, vey);
    visc_corr.add(L.vx_corr[i], L.vy_corr[i], vex, vey);
    gap_visc.add(L.vx_plain[i], L.vy_plain[i], L.vx_corr[i], L.vy_corr[i], vex, vey);
  }
}

}  // namespace

LevelResult measure_level(KernelType type, int n, double jitter) {
  LevelResult out;
  out.n = n;
  out.dx = 1.0 / n;
  const double h = default_h_over_dx(type) * out.dx;
  const PreparedLevel L = run_solver_passes(type, n, jitter, h);
  const WindowFields w = window_fields(L.P);
  const std::vector<Sums> sums =
      with_kernel(type, h, [&](const auto& kernel) { return sph_sums(kernel, L, w); });
  accumulate(L, w, sums, out);
  return out;
}

}  // namespace slamsph::verification::suites::convergence
