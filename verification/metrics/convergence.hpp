#pragma once
// Convergence under grid refinement.
//
// Observed order from a least-squares fit: log(error) = intercept + order * log(dx).
//
// Three-grid Richardson extrapolation and Roache's grid convergence index (GCI), notation of
// Roache (1998), "Verification and Validation in Computational Science and Engineering", and of
// Celik et al. (2008), J. Fluids Eng. 130, 078001:
//   h1 < h2 < h3 (fine, medium, coarse), f1, f2, f3 the solutions, r21 = h2/h1, r32 = h3/h2,
//   e21 = f2 - f1, e32 = f3 - f2 (differences, signed).
// Classification, after Stern et al. (2001) but valid for unequal ratios too:
//   e32/e21 > 0: monotone; convergence if the observed order p > 0, divergence otherwise (with a
//                constant ratio this is Stern's 0 < R < 1, R = e21/e32 the convergence ratio);
//   e32/e21 < 0: oscillatory; convergence if |R| < 1, divergence otherwise.
// Observed order p for f = f0 + C h^p:
//   constant ratio r:  p = ln(e32/e21) / ln r                                        (Roache)
//   general ratios:    e32/e21 = r21^p (r32^p - 1) / (r21^p - 1), solved for p with GSL's Brent
//                      root finder (the right-hand side increases monotonically from 0 to infinity
//                      over all real p, so the root is unique); its limit ln r32 / ln r21 at p = 0
//                      is handled with expm1.
//   oscillatory:       Celik's form p = |ln|e32/e21| + q(p)| / ln r21, q = ln((r21^p + 1)/(r32^p + 1)),
//                      by fixed-point iteration with a convergence check; an apparent order only,
//                      reported with the kind so that no one mistakes it for asymptotic behaviour.
// Extrapolated value f_ext = f1 + (f1 - f2) / (r21^p - 1).
// GCI (Roache), safety factor Fs = 1.25 for three or more grids (3.0 for two grids):
//   GCI_fine  = Fs |e21| / (r21^p - 1),  GCI_coarse = Fs |e32| / (r32^p - 1), in units of f;
//   relative forms divide by |f1| and |f2| respectively (Roache's epsilon form).
// Asymptotic range check: GCI_coarse / (r21^p GCI_fine) (absolute forms) is 1 for an exact power
// law and close to 1 in the asymptotic range.
// Divergent or undetermined cases never throw: p, f_ext and the GCIs are NaN and `note` says why.
#include <cstddef>
#include <string>
#include <vector>

namespace slamsph::verification {

struct OrderFit {
  double order = 0.0;         // slope of log(error) against log(dx)
  double intercept = 0.0;     // log(C) in error = C dx^order
  double order_stderr = 0.0;  // standard error of the slope (NaN for two points: no residual dof)
  double r_squared = 0.0;     // coefficient of determination of the log-log fit
  std::size_t n_points = 0;
};

// Least-squares fit with gsl_fit_linear. Needs at least two points, equal lengths, dx and error
// strictly positive and finite (std::invalid_argument naming the offending index otherwise) and at
// least two distinct dx.
OrderFit fit_observed_order(const std::vector<double>& dx, const std::vector<double>& error);

enum class ConvergenceKind {
  Monotone,               // e32/e21 > 0 and p > 0
  Oscillatory,            // e32/e21 < 0 and |R| < 1
  MonotoneDivergence,     // e32/e21 > 0 and p <= 0
  OscillatoryDivergence,  // e32/e21 < 0 and |R| >= 1
  Converged,              // e21 = e32 = 0: the three solutions are identical
  Undetermined            // e32 = 0 with e21 != 0, or e21 = 0 with e32 != 0
};
std::string to_string(ConvergenceKind kind);

struct GridSolution {
  double h = 0.0;  // grid spacing (any monotone measure of resolution)
  double f = 0.0;  // the solution functional on that grid
};

struct RichardsonResult {
  GridSolution fine, medium, coarse;
  double r21 = 0.0, r32 = 0.0;
  double e21 = 0.0, e32 = 0.0;  // f2 - f1, f3 - f2
  double convergence_ratio = 0.0;  // R = e21 / e32 (NaN if e32 = 0)
  ConvergenceKind kind = ConvergenceKind::Undetermined;
  double order = 0.0;         // observed (or, if oscillatory, apparent) order p
  int iterations = 0;         // root-finder / fixed-point iterations (0 for the closed form)
  double extrapolated = 0.0;  // f1 + (f1 - f2)/(r21^p - 1)
  double safety_factor = 1.25;
  double gci_fine = 0.0, gci_coarse = 0.0;          // absolute, units of f
  double gci_fine_rel = 0.0, gci_coarse_rel = 0.0;  // divided by |f1|, |f2|
  double asymptotic_ratio = 0.0;  // gci_coarse / (r21^p gci_fine); ~1 in the asymptotic range
  std::string note;               // why something is NaN, or a warning (oscillatory, divergence)
};

// Three-grid Richardson extrapolation and GCI. Requires 0 < h1 < h2 < h3, finite values and
// safety_factor > 0 (std::invalid_argument otherwise); everything else is reported, not thrown.
RichardsonResult richardson_three_grid(GridSolution fine, GridSolution medium, GridSolution coarse,
                                       double safety_factor = 1.25);

// The constant-ratio closed form p = ln((f3 - f2)/(f2 - f1)) / ln r; NaN when the ratio of
// differences is not positive.
double observed_order_constant_ratio(double f1, double f2, double f3, double r);

// Roache's GCI for one grid pair: Fs |e| / (r^p - 1), e the (signed) difference of the pair.
double grid_convergence_index(double e, double r, double p, double safety_factor = 1.25);

}  // namespace slamsph::verification
