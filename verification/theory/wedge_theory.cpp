#include "verification/theory/wedge_theory.hpp"

#include "verification/metrics/gsl_support.hpp"

#include <fmt/format.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_min.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

// Derivations (constant entry speed V, deadrise beta, A = pi / tan(beta)).
//
// Wagner (1932). The wetted region is treated as a flat plate of half-width c(t) moving down at V;
// on the plate phi = -V sqrt(c^2 - x^2). The Wagner condition (the free surface rises to meet the
// body at x = c) gives, for a wedge, c(t) = pi V t / (2 tan beta), so dc/dt = pi V / (2 tan beta).
// Linearised Bernoulli, p = -rho dphi/dt = rho V c (dc/dt) / sqrt(c^2 - x^2). With xi = x/c:
//   Cp = 2 (dc/dt) / (V sqrt(1 - xi^2)) = (pi/tan beta) / sqrt(1 - xi^2).
// On the face x = (1 + zeta) V t / tan(beta), hence xi = x/c = 2 (1 + zeta)/pi (the jet root,
// xi = 1, is at zeta = pi/2 - 1). The outer solution diverges at xi -> 1; the inner (jet) solution
// of Wagner / Zhao & Faltinsen caps it at p_max = 0.5 rho (dc/dt)^2, i.e. Cp_max = (pi/(2 tan beta))^2.
// Vertical force: the vertical component of p n ds on a face is p dx, both faces together
//   F = 2 int_0^c p dx = rho V c (dc/dt) int_{-1}^{1} dxi / sqrt(1 - xi^2) = pi rho V c dc/dt
//     = rho V^3 t pi^3 / (4 tan^2 beta)  (the rate of change of the added mass 0.5 rho pi c^2 V).
// In terms of Cp: F / (rho V^3 t) = (c / (V t)) int_0^1 Cp dxi = (pi / (2 tan beta)) int_0^1 Cp dxi.
//
// Modified Logvinovich model (Korobkin 2004). The flat-plate potential is kept, phi = -V sqrt(c^2 -
// x^2) at y = 0, but it is carried to the real body surface y_b = f(x) - h(t) (f = x tan beta,
// dh/dt = V) by a first-order Taylor step, Phi(x, t) = phi(x, y_b) = -V (sqrt(c^2 - x^2) + f - h),
// and the full Bernoulli equation p = -rho (phi_t + |grad phi|^2 / 2) is applied on the body.
// From the body condition phi_y - f' phi_x = -V and Phi_x = phi_x + f' phi_y:
//   |grad phi|^2 = (Phi_x^2 + V^2) / (1 + f'^2),  phi_t = Phi_t + V phi_y,
//   phi_y = (-V + f' Phi_x) / (1 + f'^2).
// With Phi_t = -V c c' / sqrt(c^2 - x^2) + V^2 and Phi_x = V (s - f'), s = x / sqrt(c^2 - x^2), the
// terms in f' cancel and p / rho = V c c' / sqrt(c^2 - x^2) - V^2 / 2 - (V^2/2) cos^2(beta) s^2, so
//   Cp = (pi / tan beta) / sqrt(1 - xi^2) - 1 - cos^2(beta) xi^2 / (1 - xi^2),
// with c(t) from Wagner's condition. The formula turns negative near the jet root (and tends to
// -infinity there); the model sets the pressure to zero where it is negative.
// With u = 1/sqrt(1 - xi^2) >= 1: Cp = A u - cos^2(beta) u^2 - sin^2(beta), a parabola in u with
// vertex u* = A / (2 cos^2 beta) = pi / sin(2 beta) > 1, so
//   Cp_max = A^2 / (4 cos^2 beta) - sin^2 beta = pi^2 / (4 sin^2 beta) - sin^2 beta.
// Its roots in u are u_pm = [A +- sqrt(A^2 - sin^2(2 beta))] / (2 cos^2 beta) (real: A > sin 2beta
// for every beta since pi > 2 sin^2 beta); u_- = tan^2(beta) / u_+ avoids cancellation. The
// positive-pressure region is u in [max(1, u_-), u_+]. An antiderivative over xi is
//   G(xi) = A asin(xi) - xi - cos^2(beta) (atanh(xi) - xi)   (xi^2/(1 - xi^2) = 1/(1 - xi^2) - 1).

namespace slamsph::verification {
namespace {

void check_beta(double beta, const char* where) {
  if (!(beta > 0.0 && beta < pi / 2.0))
    throw std::domain_error(fmt::format(
        "{}: deadrise beta = {} rad is outside (0, pi/2) (angles are in radians: use degrees())",
        where, beta));
}

void check_zeta(double zeta, const char* where) {
  if (!(zeta >= -1.0))
    throw std::domain_error(
        fmt::format("{}: zeta = {} lies below the apex (zeta >= -1 on the wedge face)", where, zeta));
}

void check_dimensional(double rho, double V, double t, const char* where) {
  if (!(rho > 0.0 && std::isfinite(rho)) || !(V > 0.0 && std::isfinite(V)) ||
      !(t >= 0.0 && std::isfinite(t)))
    throw std::domain_error(fmt::format(
        "{}: needs rho > 0, V > 0, t >= 0 (finite), got rho = {}, V = {}, t = {}", where, rho, V, t));
}

double A_of(double beta) { return pi / std::tan(beta); }

// Roots u_- <= u_+ of -cos^2(beta) u^2 + A u - sin^2(beta) = 0.
struct MlmRoots {
  double u_minus, u_plus;
};
MlmRoots mlm_roots(double beta) {
  const double A = A_of(beta), c2 = std::cos(beta) * std::cos(beta);
  const double s2b = std::sin(2.0 * beta);
  const double u_plus = (A + std::sqrt(A * A - s2b * s2b)) / (2.0 * c2);
  const double t = std::tan(beta);
  return {t * t / u_plus, u_plus};
}
double xi_of_u(double u) { return u <= 1.0 ? 0.0 : std::sqrt(1.0 - 1.0 / (u * u)); }

struct WorkspaceDeleter {
  void operator()(gsl_integration_workspace* w) const { gsl_integration_workspace_free(w); }
};
struct QawsTableDeleter {
  void operator()(gsl_integration_qaws_table* t) const { gsl_integration_qaws_table_free(t); }
};
struct MinimizerDeleter {
  void operator()(gsl_min_fminimizer* m) const { gsl_min_fminimizer_free(m); }
};

constexpr std::size_t workspace_size = 1000;
constexpr double quad_epsrel = 1e-12;

}  // namespace

double wagner_wetted_half_width(double beta, double V, double t) {
  check_beta(beta, "wagner_wetted_half_width");
  return pi * V * t / (2.0 * std::tan(beta));
}

double xi_from_zeta(double zeta) { return 2.0 * (1.0 + zeta) / pi; }
double zeta_from_xi(double xi) { return pi * xi / 2.0 - 1.0; }

double wagner_cp_xi(double beta, double xi) {
  check_beta(beta, "wagner_cp");
  const double a = std::fabs(xi);
  if (a > 1.0) return 0.0;  // dry face beyond the jet root: atmospheric pressure
  if (a == 1.0) return std::numeric_limits<double>::infinity();
  return A_of(beta) / std::sqrt(1.0 - a * a);
}

double wagner_cp(double beta, double zeta) {
  check_zeta(zeta, "wagner_cp");
  return wagner_cp_xi(beta, xi_from_zeta(zeta));
}

double wagner_jet_root_peak(double beta) {
  check_beta(beta, "wagner_jet_root_peak");
  const double k = pi / (2.0 * std::tan(beta));
  return k * k;
}

double wagner_force_coefficient(double beta) {
  check_beta(beta, "wagner_force_coefficient");
  const double t = std::tan(beta);
  return pi * pi * pi / (4.0 * t * t);
}

double wagner_vertical_force(double beta, double rho, double V, double t) {
  check_beta(beta, "wagner_vertical_force");
  check_dimensional(rho, V, t, "wagner_vertical_force");
  const double c = wagner_wetted_half_width(beta, V, t);
  if (c == 0.0) return 0.0;
  // p(x) = 0.5 rho V^2 A / sqrt(1 - x^2/c^2) = [0.5 rho V^2 A c / sqrt(c + x)] (c - x)^(-1/2):
  // the bracket is smooth on [0, c]; QAWS integrates it against the weight (c - x)^(-1/2).
  struct Params {
    double q, c;  // q = 0.5 rho V^2 A c
  } params{0.5 * rho * V * V * A_of(beta) * c, c};
  gsl_function F;
  F.function = [](double x, void* p) {
    const auto* P = static_cast<const Params*>(p);
    return P->q / std::sqrt(P->c + x);
  };
  F.params = &params;
  ScopedGslErrorHandlerOff guard;
  std::unique_ptr<gsl_integration_workspace, WorkspaceDeleter> ws(
      gsl_integration_workspace_alloc(workspace_size));
  std::unique_ptr<gsl_integration_qaws_table, QawsTableDeleter> table(
      gsl_integration_qaws_table_alloc(0.0, -0.5, 0, 0));
  if (!ws || !table) throw std::runtime_error("wagner_vertical_force: GSL allocation failed");
  double half = 0.0, abserr = 0.0;
  check_gsl(gsl_integration_qaws(&F, 0.0, c, table.get(), 0.0, quad_epsrel, workspace_size,
                                 ws.get(), &half, &abserr),
            "wagner_vertical_force: gsl_integration_qaws");
  return 2.0 * half;  // two faces
}

double wagner_force_coefficient_quadrature(double beta) {
  return wagner_vertical_force(beta, 1.0, 1.0, 1.0);  // F / (rho V^3 t) with rho = V = t = 1
}

double mlm_cp_formula_xi(double beta, double xi) {
  check_beta(beta, "mlm_cp");
  const double a2 = xi * xi;
  if (a2 >= 1.0) return -std::numeric_limits<double>::infinity();
  const double c = std::cos(beta);
  return A_of(beta) / std::sqrt(1.0 - a2) - 1.0 - c * c * a2 / (1.0 - a2);
}

double mlm_cp_xi(double beta, double xi) {
  const double cp = mlm_cp_formula_xi(beta, xi);
  return cp > 0.0 ? cp : 0.0;
}

double mlm_cp(double beta, double zeta) {
  check_zeta(zeta, "mlm_cp");
  return mlm_cp_xi(beta, xi_from_zeta(zeta));
}

PressurePeak mlm_peak(double beta) {
  check_beta(beta, "mlm_peak");
  const double s = std::sin(beta);
  PressurePeak peak;
  peak.cp = pi * pi / (4.0 * s * s) - s * s;
  peak.xi = xi_of_u(pi / std::sin(2.0 * beta));
  peak.zeta = zeta_from_xi(peak.xi);
  return peak;
}

double mlm_positive_region_end_xi(double beta) {
  check_beta(beta, "mlm_positive_region_end_xi");
  return xi_of_u(mlm_roots(beta).u_plus);
}

double mlm_positive_region_start_xi(double beta) {
  check_beta(beta, "mlm_positive_region_start_xi");
  return xi_of_u(mlm_roots(beta).u_minus);
}

PressurePeak mlm_peak_numerical(double beta) {
  check_beta(beta, "mlm_peak_numerical");
  const double lo = mlm_positive_region_start_xi(beta);
  const double hi = mlm_positive_region_end_xi(beta);
  gsl_function F;
  F.function = [](double xi, void* p) { return -mlm_cp_formula_xi(*static_cast<double*>(p), xi); };
  F.params = &beta;
  // Coarse scan for a bracket (a, m, b) with f(m) below f(a) and f(b), as Brent's method requires.
  constexpr int n = 400;
  const auto node = [&](int k) { return lo + (hi - lo) * k / n; };
  int best = 1;
  for (int k = 2; k < n; ++k)
    if (F.function(node(k), F.params) < F.function(node(best), F.params)) best = k;
  double a = node(best - 1), m = node(best), b = node(best + 1);

  ScopedGslErrorHandlerOff guard;
  std::unique_ptr<gsl_min_fminimizer, MinimizerDeleter> minimizer(
      gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent));
  if (!minimizer) throw std::runtime_error("mlm_peak_numerical: GSL allocation failed");
  check_gsl(gsl_min_fminimizer_set(minimizer.get(), &F, m, a, b),
            "mlm_peak_numerical: gsl_min_fminimizer_set");
  constexpr int max_iterations = 200;
  bool converged = false;
  for (int it = 0; it < max_iterations && !converged; ++it) {
    check_gsl(gsl_min_fminimizer_iterate(minimizer.get()),
              "mlm_peak_numerical: gsl_min_fminimizer_iterate");
    a = gsl_min_fminimizer_x_lower(minimizer.get());
    b = gsl_min_fminimizer_x_upper(minimizer.get());
    // A smooth maximum is located in x only to about sqrt(machine epsilon) (Brent's own
    // tolerance); its value is exact to round-off well before that.
    converged = gsl_min_test_interval(a, b, 1e-9, 1e-7) == GSL_SUCCESS;
  }
  if (!converged)
    throw std::runtime_error(fmt::format(
        "mlm_peak_numerical: Brent minimiser did not converge in {} iterations", max_iterations));
  PressurePeak peak;
  peak.xi = gsl_min_fminimizer_x_minimum(minimizer.get());
  peak.cp = -gsl_min_fminimizer_f_minimum(minimizer.get());
  peak.zeta = zeta_from_xi(peak.xi);
  return peak;
}

double mlm_vertical_force(double beta, double rho, double V, double t) {
  check_beta(beta, "mlm_vertical_force");
  check_dimensional(rho, V, t, "mlm_vertical_force");
  const double c = wagner_wetted_half_width(beta, V, t);
  if (c == 0.0) return 0.0;
  // The dimensional chain: x on the face -> zeta(x) = x tan(beta)/(V t) - 1 -> Cp(zeta) ->
  // p = 0.5 rho V^2 Cp -> F = 2 int p dx. The clipped pressure vanishes outside the positive
  // region, so the integral runs over [x_start, x_end] where the integrand is smooth.
  struct Params {
    double beta, rho, V, t;
  } params{beta, rho, V, t};
  gsl_function F;
  F.function = [](double x, void* p) {
    const auto* P = static_cast<const Params*>(p);
    const double zeta = x * std::tan(P->beta) / (P->V * P->t) - 1.0;
    return 0.5 * P->rho * P->V * P->V * mlm_cp(P->beta, zeta);
  };
  F.params = &params;
  const double x_start = mlm_positive_region_start_xi(beta) * c;
  const double x_end = mlm_positive_region_end_xi(beta) * c;
  ScopedGslErrorHandlerOff guard;
  std::unique_ptr<gsl_integration_workspace, WorkspaceDeleter> ws(
      gsl_integration_workspace_alloc(workspace_size));
  if (!ws) throw std::runtime_error("mlm_vertical_force: GSL allocation failed");
  double half = 0.0, abserr = 0.0;
  check_gsl(gsl_integration_qag(&F, x_start, x_end, 0.0, quad_epsrel, workspace_size,
                                GSL_INTEG_GAUSS61, ws.get(), &half, &abserr),
            "mlm_vertical_force: gsl_integration_qag");
  return 2.0 * half;  // two faces
}

double mlm_force_coefficient(double beta) { return mlm_vertical_force(beta, 1.0, 1.0, 1.0); }

double mlm_force_coefficient_closed_form(double beta) {
  check_beta(beta, "mlm_force_coefficient_closed_form");
  const double A = A_of(beta), c2 = std::cos(beta) * std::cos(beta);
  const auto G = [&](double xi) { return A * std::asin(xi) - xi - c2 * (std::atanh(xi) - xi); };
  const double a = mlm_positive_region_start_xi(beta), b = mlm_positive_region_end_xi(beta);
  return (pi / (2.0 * std::tan(beta))) * (G(b) - G(a));
}

}  // namespace slamsph::verification
