#include "verification/suites/hydrostatic/windows.hpp"

#include <cmath>
#include <cstddef>
#include <limits>

namespace slamsph::verification::hydrostatic {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool inside(double t, double lo, double hi) { return t >= lo - 1e-12 && t <= hi + 1e-12; }

}  // namespace

double hydrostatic_excess(double p, double y, double H, double rho0, double g) {
  const double depth = H - y;
  return (p - rho0 * g * depth) / (rho0 * g * H);
}

double window_mean(const std::vector<double>& t, const std::vector<double>& v, double lo, double hi) {
  double s = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (inside(t[i], lo, hi)) {
      s += v[i];
      ++n;
    }
  return n > 0 ? s / static_cast<double>(n) : kNaN;
}

double window_rms(const std::vector<double>& t, const std::vector<double>& v, double lo, double hi) {
  const double mean = window_mean(t, v, lo, hi);
  double s = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (inside(t[i], lo, hi)) {
      s += (v[i] - mean) * (v[i] - mean);
      ++n;
    }
  return n > 0 ? std::sqrt(s / static_cast<double>(n)) : kNaN;
}

double relative_trend(const std::vector<double>& t, const std::vector<double>& v, double lo, double hi) {
  double st = 0, sv = 0, stt = 0, stv = 0;
  double n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (inside(t[i], lo, hi)) {
      st += t[i];
      sv += v[i];
      stt += t[i] * t[i];
      stv += t[i] * v[i];
      n += 1;
    }
  if (n < 3) return kNaN;
  const double slope = (n * stv - st * sv) / (n * stt - st * st);
  return slope * (hi - lo) / (sv / n);
}

}  // namespace slamsph::verification::hydrostatic
