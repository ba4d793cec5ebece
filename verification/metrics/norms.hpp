#pragma once
// Error norms. All norms here are discrete, over sample points:
//   L1   = (1/n) sum |e_i|            (mean absolute error)
//   L2   = sqrt((1/n) sum e_i^2)      (root mean square)
//   Linf = max |e_i|
// Relative versions divide by the same norm of the reference values on the same points:
// rel_L1 = L1(e) / L1(ref), and so on. When the reference norm is zero the relative norm is 0 if
// the error norm is zero too and +infinity otherwise. NaN in a computed value propagates into the
// norms (a verdict on a NaN fails; it is never hidden).
#include "verification/references/interpolation.hpp"
#include "verification/references/reference_curve.hpp"

#include <cstddef>
#include <vector>

namespace slamsph::verification {

struct ErrorNorms {
  double l1 = 0.0, l2 = 0.0, linf = 0.0;
};

// Norms of the vector itself.
ErrorNorms norms_of(const std::vector<double>& v);
// Norms of a - b for two equal-length, non-empty vectors (std::invalid_argument otherwise).
ErrorNorms error_norms(const std::vector<double>& a, const std::vector<double>& b);

// A computed series compared with a reference curve on the overlap of their abscissa ranges.
struct CurveComparison {
  double l1 = 0.0, l2 = 0.0, linf = 0.0;              // absolute error norms
  double rel_l1 = 0.0, rel_l2 = 0.0, rel_linf = 0.0;  // relative to the reference's norms
  std::size_t n_used = 0;           // computed points inside [x_min, x_max] of the reference
  std::size_t n_dropped_below = 0;  // computed points with x < reference x_min
  std::size_t n_dropped_above = 0;  // computed points with x > reference x_max
  double overlap_min = 0.0, overlap_max = 0.0;  // the abscissa interval the used points span
  double x_at_linf = 0.0;           // where the largest absolute error occurs
};

// Keeps the computed points whose abscissa lies inside the reference range (end points included),
// counts those dropped below and above, evaluates the reference there (no extrapolation) and
// returns the norms of computed - reference. Throws std::invalid_argument for mismatched lengths,
// a non-finite abscissa, or no computed point inside the reference range (the message names the
// reference and both ranges).
CurveComparison compare_to_reference(const std::vector<double>& x, const std::vector<double>& y,
                                     const Interpolant& reference);
CurveComparison compare_to_reference(const std::vector<double>& x, const std::vector<double>& y,
                                     const ReferenceCurve& reference,
                                     InterpolationMethod method = InterpolationMethod::Linear);

}  // namespace slamsph::verification
