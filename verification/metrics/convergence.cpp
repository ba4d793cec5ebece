#include "verification/metrics/convergence.hpp"

#include "verification/metrics/gsl_support.hpp"

#include <fmt/format.h>
#include <gsl/gsl_fit.h>
#include <gsl/gsl_roots.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

namespace slamsph::verification {
namespace {

constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();

// log|expm1(x)| without overflow for large |x|; x != 0.
double log_abs_expm1(double x) {
  if (x > 30.0) return x + std::log1p(-std::exp(-x));
  return std::log(std::fabs(std::expm1(x)));
}

// Exact power-law relation for monotone convergence:
//   g(p) = ln[r21^p (r32^p - 1)/(r21^p - 1)] - ln(e32/e21)
//        = p a21 + ln|expm1(p a32)| - ln|expm1(p a21)| - L,     a = ln r, L = ln(e32/e21).
// expm1(p a32)/expm1(p a21) > 0 for every p != 0 and tends to a32/a21 as p -> 0.
struct OrderEquation {
  double a21, a32, L;
};
double order_equation(double p, void* params) {
  const auto* eq = static_cast<const OrderEquation*>(params);
  const double q = (p == 0.0) ? std::log(eq->a32 / eq->a21)
                              : log_abs_expm1(p * eq->a32) - log_abs_expm1(p * eq->a21);
  return p * eq->a21 + q - eq->L;
}

struct RootSolverDeleter {
  void operator()(gsl_root_fsolver* s) const { gsl_root_fsolver_free(s); }
};

// Solves g(p) = 0 with Brent's method; returns NaN (and a note) if it cannot.
double solve_monotone_order(double a21, double a32, double L, int& iterations, std::string& note) {
  OrderEquation eq{a21, a32, L};
  gsl_function F;
  F.function = &order_equation;
  F.params = &eq;
  // g is increasing in p: widen a symmetric bracket until it changes sign.
  double lo = -1.0, hi = 1.0;
  while (!(order_equation(lo, &eq) < 0.0 && order_equation(hi, &eq) > 0.0)) {
    lo *= 2.0;
    hi *= 2.0;
    if (hi > 1e4) {
      note = "observed order: no root of the power-law relation in [-1e4, 1e4]";
      return nan_value;
    }
  }
  ScopedGslErrorHandlerOff guard;
  std::unique_ptr<gsl_root_fsolver, RootSolverDeleter> solver(
      gsl_root_fsolver_alloc(gsl_root_fsolver_brent));
  if (!solver) throw std::runtime_error("observed order: GSL root solver allocation failed");
  check_gsl(gsl_root_fsolver_set(solver.get(), &F, lo, hi), "observed order: gsl_root_fsolver_set");
  constexpr int max_iterations = 200;
  for (iterations = 1; iterations <= max_iterations; ++iterations) {
    check_gsl(gsl_root_fsolver_iterate(solver.get()), "observed order: gsl_root_fsolver_iterate");
    const double x_lo = gsl_root_fsolver_x_lower(solver.get());
    const double x_hi = gsl_root_fsolver_x_upper(solver.get());
    if (gsl_root_test_interval(x_lo, x_hi, 1e-15, 1e-14) == GSL_SUCCESS)
      return gsl_root_fsolver_root(solver.get());
  }
  note = fmt::format("observed order: Brent root finder did not converge in {} iterations",
                     max_iterations);
  return nan_value;
}

// Celik et al. (2008) fixed-point iteration with s = -1 (oscillatory):
//   p = |ln|e32/e21| + ln((r21^p + 1)/(r32^p + 1))| / ln r21.
double solve_oscillatory_order(double a21, double a32, double log_abs_ratio, int& iterations,
                               std::string& note) {
  double p = std::fabs(log_abs_ratio) / a21;
  constexpr int max_iterations = 500;
  for (iterations = 1; iterations <= max_iterations; ++iterations) {
    const double q = std::log((std::exp(p * a21) + 1.0) / (std::exp(p * a32) + 1.0));
    const double next = std::fabs(log_abs_ratio + q) / a21;
    if (!std::isfinite(next)) break;
    const bool converged = std::fabs(next - p) <= 1e-13 * (1.0 + std::fabs(next));
    p = next;
    if (converged) return p;
  }
  note = "apparent order (oscillatory): fixed-point iteration did not converge";
  return nan_value;
}

}  // namespace

std::string to_string(ConvergenceKind kind) {
  switch (kind) {
    case ConvergenceKind::Monotone: return "monotone convergence";
    case ConvergenceKind::Oscillatory: return "oscillatory convergence";
    case ConvergenceKind::MonotoneDivergence: return "monotone divergence";
    case ConvergenceKind::OscillatoryDivergence: return "oscillatory divergence";
    case ConvergenceKind::Converged: return "converged (identical solutions)";
    case ConvergenceKind::Undetermined: return "undetermined";
  }
  return "unknown";
}

OrderFit fit_observed_order(const std::vector<double>& dx, const std::vector<double>& error) {
  if (dx.size() != error.size())
    throw std::invalid_argument(fmt::format(
        "observed order fit: {} grid spacings but {} errors", dx.size(), error.size()));
  if (dx.size() < 2)
    throw std::invalid_argument(
        fmt::format("observed order fit: needs at least 2 points, got {}", dx.size()));
  const std::size_t n = dx.size();
  std::vector<double> lx(n), ly(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!(std::isfinite(dx[i]) && dx[i] > 0.0))
      throw std::invalid_argument(
          fmt::format("observed order fit: dx[{}] = {} is not a positive finite number", i, dx[i]));
    if (!(std::isfinite(error[i]) && error[i] > 0.0))
      throw std::invalid_argument(fmt::format(
          "observed order fit: error[{}] = {} is not a positive finite number (a log-log fit needs "
          "nonzero errors)",
          i, error[i]));
    lx[i] = std::log(dx[i]);
    ly[i] = std::log(error[i]);
  }
  double mean_x = 0.0, mean_y = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    mean_x += lx[i];
    mean_y += ly[i];
  }
  mean_x /= static_cast<double>(n);
  mean_y /= static_cast<double>(n);
  double ss_x = 0.0, ss_y = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    ss_x += (lx[i] - mean_x) * (lx[i] - mean_x);
    ss_y += (ly[i] - mean_y) * (ly[i] - mean_y);
  }
  if (!(ss_x > 0.0))
    throw std::invalid_argument("observed order fit: all grid spacings are equal");
  double c0 = 0.0, c1 = 0.0, cov00 = 0.0, cov01 = 0.0, cov11 = 0.0, sumsq = 0.0;
  {
    ScopedGslErrorHandlerOff guard;
    check_gsl(gsl_fit_linear(lx.data(), 1, ly.data(), 1, n, &c0, &c1, &cov00, &cov01, &cov11, &sumsq),
              "observed order fit: gsl_fit_linear");
  }
  OrderFit fit;
  fit.order = c1;
  fit.intercept = c0;
  // gsl_fit_linear estimates the residual variance as sumsq/(n - 2): undefined for two points.
  fit.order_stderr = n > 2 ? std::sqrt(cov11) : nan_value;
  fit.r_squared = ss_y > 0.0 ? 1.0 - sumsq / ss_y : 1.0;
  fit.n_points = n;
  return fit;
}

double observed_order_constant_ratio(double f1, double f2, double f3, double r) {
  const double ratio = (f3 - f2) / (f2 - f1);
  if (!(ratio > 0.0) || !std::isfinite(ratio) || !(r > 1.0)) return nan_value;
  return std::log(ratio) / std::log(r);
}

double grid_convergence_index(double e, double r, double p, double safety_factor) {
  return safety_factor * std::fabs(e) / std::expm1(p * std::log(r));
}

RichardsonResult richardson_three_grid(GridSolution fine, GridSolution medium, GridSolution coarse,
                                       double safety_factor) {
  for (const auto& g : {fine, medium, coarse})
    if (!std::isfinite(g.h) || !std::isfinite(g.f))
      throw std::invalid_argument(
          fmt::format("Richardson extrapolation: non-finite input (h = {}, f = {})", g.h, g.f));
  if (!(0.0 < fine.h && fine.h < medium.h && medium.h < coarse.h))
    throw std::invalid_argument(fmt::format(
        "Richardson extrapolation: needs 0 < h_fine < h_medium < h_coarse, got {}, {}, {}", fine.h,
        medium.h, coarse.h));
  if (!(safety_factor > 0.0))
    throw std::invalid_argument("Richardson extrapolation: safety factor must be positive");

  RichardsonResult res;
  res.fine = fine;
  res.medium = medium;
  res.coarse = coarse;
  res.safety_factor = safety_factor;
  res.r21 = medium.h / fine.h;
  res.r32 = coarse.h / medium.h;
  res.e21 = medium.f - fine.f;
  res.e32 = coarse.f - medium.f;
  res.convergence_ratio = res.e32 != 0.0 ? res.e21 / res.e32 : nan_value;
  const double a21 = std::log(res.r21), a32 = std::log(res.r32);

  const auto set_undetermined = [&](ConvergenceKind kind, std::string note) {
    res.kind = kind;
    res.order = res.extrapolated = nan_value;
    res.gci_fine = res.gci_coarse = res.gci_fine_rel = res.gci_coarse_rel = nan_value;
    res.asymptotic_ratio = nan_value;
    res.note = std::move(note);
  };

  if (res.e21 == 0.0 && res.e32 == 0.0) {
    set_undetermined(ConvergenceKind::Converged,
                     "the three solutions are identical: no order can be observed");
    res.extrapolated = fine.f;
    res.gci_fine = res.gci_coarse = res.gci_fine_rel = res.gci_coarse_rel = 0.0;
    return res;
  }
  if (res.e21 == 0.0 || res.e32 == 0.0) {
    set_undetermined(ConvergenceKind::Undetermined,
                     res.e21 == 0.0 ? "f1 = f2 but f3 differs: order undetermined (infinite)"
                                    : "f2 = f3 but f1 differs: order undetermined");
    return res;
  }

  const double ratio = res.e32 / res.e21;
  std::string note;
  int iterations = 0;
  double p = nan_value;
  if (ratio > 0.0) {
    if (std::fabs(a21 - a32) <= 1e-12 * a21) {
      p = std::log(ratio) / a21;  // Roache's closed form for a constant ratio
    } else {
      p = solve_monotone_order(a21, a32, std::log(ratio), iterations, note);
    }
    res.kind = (p > 0.0) ? ConvergenceKind::Monotone : ConvergenceKind::MonotoneDivergence;
  } else {
    p = solve_oscillatory_order(a21, a32, std::log(-ratio), iterations, note);
    res.kind = std::fabs(res.convergence_ratio) < 1.0 ? ConvergenceKind::Oscillatory
                                                      : ConvergenceKind::OscillatoryDivergence;
  }
  res.iterations = iterations;

  if (std::isnan(p)) {
    const ConvergenceKind kind = res.kind;
    set_undetermined(kind, note);
    return res;
  }
  res.order = p;
  if (res.kind == ConvergenceKind::MonotoneDivergence ||
      res.kind == ConvergenceKind::OscillatoryDivergence) {
    const double order = p;
    const ConvergenceKind kind = res.kind;
    set_undetermined(kind, fmt::format("{}: no extrapolation or GCI (observed order {:.4g})",
                                       to_string(kind), order));
    res.order = order;
    return res;
  }
  const double rp21m1 = std::expm1(p * a21);  // r21^p - 1
  res.extrapolated = fine.f - res.e21 / rp21m1;
  res.gci_fine = grid_convergence_index(res.e21, res.r21, p, safety_factor);
  res.gci_coarse = grid_convergence_index(res.e32, res.r32, p, safety_factor);
  res.gci_fine_rel = fine.f != 0.0 ? res.gci_fine / std::fabs(fine.f) : nan_value;
  res.gci_coarse_rel = medium.f != 0.0 ? res.gci_coarse / std::fabs(medium.f) : nan_value;
  res.asymptotic_ratio = res.gci_coarse / (std::exp(p * a21) * res.gci_fine);
  if (res.kind == ConvergenceKind::Oscillatory)
    res.note = "oscillatory convergence: the order is apparent (Celik et al. 2008), the "
               "extrapolation and GCI are indicative only";
  else
    res.note = note;
  return res;
}

}  // namespace slamsph::verification
