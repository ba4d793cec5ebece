#include "verification/suites/kernels/shapes.hpp"

#include <cmath>

namespace slamsph::verification::suites::kernels {

double KernelShape::radial_integral() const {
  if (gaussian) return 0.5;
  long double total = 0.0L;
  for (const ShapeTerm& t : terms)
    for (std::size_t m = 0; m < t.Q.size(); ++m) {
      // k^{m+n+2} (m+1)! n! / (m+n+2)!
      long double v = std::pow(static_cast<long double>(t.k), static_cast<long double>(m + t.n + 2));
      for (int a = 1; a <= static_cast<int>(m) + 1; ++a) v *= a;
      for (int a = 1; a <= t.n; ++a) v *= a;
      for (int a = 1; a <= static_cast<int>(m) + t.n + 2; ++a) v /= a;
      total += static_cast<long double>(t.c) * static_cast<long double>(t.Q[m]) * v;
    }
  return static_cast<double>(total);
}

double KernelShape::expected_integral() const { return gaussian ? 1.0 - std::exp(-R * R) : 1.0; }

double KernelShape::expected_gradient_moment() const {
  return gaussian ? -(1.0 - (1.0 + R * R) * std::exp(-R * R)) : -1.0;
}

std::vector<KernelShape> kernel_shapes() {
  std::vector<KernelShape> s;
  // (3.29): (3-q)^5 - 6 (2-q)^5 + 15 (1-q)^5, pieces clamped at zero.
  s.push_back({KernelType::Quintic, "quintic", 3.0, {1.0, 2.0},
               {{1.0, 3.0, 5, {1.0}}, {-6.0, 2.0, 5, {1.0}}, {15.0, 1.0, 5, {1.0}}}, false});
  // Monaghan's cubic B-spline: (1/4) (2-q)^3 - (1-q)^3.
  s.push_back({KernelType::CubicSpline, "cubic", 2.0, {1.0},
               {{0.25, 2.0, 3, {1.0}}, {-1.0, 1.0, 3, {1.0}}}, false});
  // Wendland C2: (1 - q/2)^4 (2q + 1) = (1/16) (2 - q)^4 (1 + 2q).
  s.push_back({KernelType::WendlandC2, "wendland_c2", 2.0, {}, {{1.0 / 16.0, 2.0, 4, {1.0, 2.0}}},
               false});
  // Gaussian exp(-q^2), truncated at q = 3.
  s.push_back({KernelType::Gaussian, "gaussian", 3.0, {}, {}, true});
  return s;
}

}  // namespace slamsph::verification::suites::kernels
