#include "verification/metrics/norms.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace slamsph::verification {
namespace {

double relative(double error_norm, double reference_norm) {
  if (reference_norm > 0.0) return error_norm / reference_norm;
  if (error_norm == 0.0) return 0.0;
  if (std::isnan(error_norm) || std::isnan(reference_norm))
    return std::numeric_limits<double>::quiet_NaN();
  return std::numeric_limits<double>::infinity();
}

// Accumulates the three norms; NaN propagates through sum and through max (handled explicitly).
struct NormAccumulator {
  double sum_abs = 0.0, sum_sq = 0.0, max_abs = 0.0;
  std::size_t n = 0;
  std::size_t argmax = 0;
  bool seen_nan = false;
  void add(double e) {
    const double a = std::fabs(e);
    sum_abs += a;
    sum_sq += a * a;
    if (std::isnan(a)) {
      if (!seen_nan) argmax = n;
      seen_nan = true;
    } else if (!seen_nan && (n == 0 || a > max_abs)) {
      max_abs = a;
      argmax = n;
    }
    ++n;
  }
  ErrorNorms result() const {
    const double count = static_cast<double>(n);
    return {sum_abs / count, std::sqrt(sum_sq / count),
            seen_nan ? std::numeric_limits<double>::quiet_NaN() : max_abs};
  }
};

}  // namespace

ErrorNorms norms_of(const std::vector<double>& v) {
  if (v.empty()) throw std::invalid_argument("norms of an empty vector");
  NormAccumulator acc;
  for (double value : v) acc.add(value);
  return acc.result();
}

ErrorNorms error_norms(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size())
    throw std::invalid_argument(
        fmt::format("error norms: vectors differ in length ({} and {})", a.size(), b.size()));
  if (a.empty()) throw std::invalid_argument("error norms of empty vectors");
  NormAccumulator acc;
  for (std::size_t i = 0; i < a.size(); ++i) acc.add(a[i] - b[i]);
  return acc.result();
}

CurveComparison compare_to_reference(const std::vector<double>& x, const std::vector<double>& y,
                                     const Interpolant& reference) {
  if (x.size() != y.size())
    throw std::invalid_argument(fmt::format(
        "comparing with reference '{}': computed x has {} points but y has {}", reference.name(),
        x.size(), y.size()));
  CurveComparison c;
  NormAccumulator err, ref;
  std::vector<double> used_x;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]))
      throw std::invalid_argument(fmt::format(
          "comparing with reference '{}': computed abscissa {} is not finite ({})",
          reference.name(), i, x[i]));
    if (x[i] < reference.x_min()) {
      ++c.n_dropped_below;
      continue;
    }
    if (x[i] > reference.x_max()) {
      ++c.n_dropped_above;
      continue;
    }
    const double r = reference.at(x[i]);
    err.add(y[i] - r);
    ref.add(r);
    used_x.push_back(x[i]);
    lo = std::min(lo, x[i]);
    hi = std::max(hi, x[i]);
  }
  if (err.n == 0) {
    const auto [cmin, cmax] = std::minmax_element(x.begin(), x.end());
    throw std::invalid_argument(fmt::format(
        "comparing with reference '{}': no computed point lies inside the reference range "
        "[{}, {}] (computed range {})",
        reference.name(), reference.x_min(), reference.x_max(),
        x.empty() ? std::string("empty") : fmt::format("[{}, {}]", *cmin, *cmax)));
  }
  const ErrorNorms e = err.result();
  const ErrorNorms r = ref.result();
  c.l1 = e.l1;
  c.l2 = e.l2;
  c.linf = e.linf;
  c.rel_l1 = relative(e.l1, r.l1);
  c.rel_l2 = relative(e.l2, r.l2);
  c.rel_linf = relative(e.linf, r.linf);
  c.n_used = err.n;
  c.overlap_min = lo;
  c.overlap_max = hi;
  c.x_at_linf = used_x[err.argmax];
  return c;
}

CurveComparison compare_to_reference(const std::vector<double>& x, const std::vector<double>& y,
                                     const ReferenceCurve& reference, InterpolationMethod method) {
  return compare_to_reference(x, y, Interpolant(reference, method));
}

}  // namespace slamsph::verification
