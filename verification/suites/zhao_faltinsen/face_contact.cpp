#include "verification/suites/zhao_faltinsen/face_contact.hpp"

#include <algorithm>
#include <cmath>

namespace slamsph::verification::zhao_faltinsen {

namespace {

constexpr int kCells = 400;  // midpoint cells per direction

// With dx = 1: int_{y > gap} int W(sqrt(x^2 + y^2)) dx dy over the kernel's support.
template <class Kernel>
double half_plane_integral(const Kernel& w, double gap) {
  const double R = w.support;
  const double lo = std::clamp(gap, -R, R);
  const double dy = (R - lo) / kCells;
  double sum = 0.0;
  for (int j = 0; j < kCells; ++j) {
    const double y = lo + (j + 0.5) * dy;
    const double half = std::sqrt(std::max(0.0, R * R - y * y));
    const double dxc = half / kCells;
    double row = 0.0;
    for (int i = 0; i < kCells; ++i) row += w.W(std::hypot((i + 0.5) * dxc, y));
    sum += 2.0 * row * dxc * dy;
  }
  return sum;
}

}  // namespace

double one_sided_weight(KernelType kernel, double h_over_dx, double gap_dx) {
  return with_kernel(kernel, h_over_dx,
                     [&](const auto& w) { return half_plane_integral(w, gap_dx); });
}

double gap_for_weight(KernelType kernel, double h_over_dx, double weight) {
  const double support = support_factor(kernel) * h_over_dx;
  if (weight >= 0.5) return 0.0;
  if (weight <= 0.0) return support;
  double lo = 0.0, hi = support;  // the weight falls with the gap
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (lo + hi);
    (one_sided_weight(kernel, h_over_dx, mid) > weight ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace slamsph::verification::zhao_faltinsen
