#pragma once
// Smoothing kernels W(r, h) in two dimensions behind one interface. Each kernel is a small value
// type with W(r) and F(r) = (1/r) dW/dr, so that grad_i W_ij = F(r_ij) (r_i - r_j); the pair loops
// are templates over the kernel type so that the active kernel is inlined.
#include <cmath>
#include <optional>
#include <string>

namespace slamsph {

enum class KernelType { Quintic, CubicSpline, WendlandC2, Gaussian };

std::string to_string(KernelType k);
std::optional<KernelType> kernel_from_string(const std::string& name);
// Default h/dx per kernel: quintic 1.33 (thesis), cubic 1.3, Wendland C2 2.0, Gaussian 1.0.
double default_h_over_dx(KernelType k);
// Support radius in units of h: quintic 3, cubic 2, Wendland C2 2, Gaussian 3 (truncated).
double support_factor(KernelType k);

// Quintic spline, thesis (3.29); 2-D normalisation 7 / (478 pi h^2), support 3h.
struct QuinticKernel {
  double h, inv_h, alpha, support, support2;
  explicit QuinticKernel(double h_);
  double W(double r) const {
    const double q = r * inv_h;
    if (q >= 3.0) return 0.0;
    const double a = 3.0 - q, b = 2.0 - q, c = 1.0 - q;
    double w = a * a * a * a * a;
    if (q < 2.0) w -= 6.0 * b * b * b * b * b;
    if (q < 1.0) w += 15.0 * c * c * c * c * c;
    return alpha * w;
  }
  // (1/r) dW/dr. For q < 1 the three terms of dW/dq cancel to O(q); expanded, dW/dq / q is
  // -120 + 120 q^2 - 50 q^3 there, which is exact and free of cancellation as r -> 0.
  double F(double r) const {
    const double q = r * inv_h;
    if (q >= 3.0) return 0.0;
    if (q < 1.0) return alpha * inv_h * inv_h * (-120.0 + q * q * (120.0 - 50.0 * q));
    const double a = 3.0 - q, b = 2.0 - q;
    double d = -5.0 * a * a * a * a;
    if (q < 2.0) d += 30.0 * b * b * b * b;
    return alpha * d * inv_h / r;
  }
};

// Cubic B-spline, thesis (3.28) in Monaghan's form; 2-D normalisation 10 / (7 pi h^2), support 2h.
// (The thesis prints 3/2 - R^2 + R^3/2, a typo for 2/3 - R^2 + R^3/2 with 15/(7 pi h^2).)
struct CubicSplineKernel {
  double h, inv_h, alpha, support, support2;
  explicit CubicSplineKernel(double h_);
  double W(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    if (q < 1.0) return alpha * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    const double b = 2.0 - q;
    return alpha * 0.25 * b * b * b;
  }
  double F(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    // dW/dq / q: for q < 1, (-3 q + 2.25 q^2) / q = -3 + 2.25 q, finite at q = 0.
    if (q < 1.0) return alpha * inv_h * inv_h * (-3.0 + 2.25 * q);
    const double b = 2.0 - q;
    return alpha * inv_h * (-0.75 * b * b) / r;
  }
};

// Wendland C2 in 2-D: 7 / (4 pi h^2) (1 - q/2)^4 (2q + 1), support 2h.
struct WendlandC2Kernel {
  double h, inv_h, alpha, support, support2;
  explicit WendlandC2Kernel(double h_);
  double W(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    const double a = 1.0 - 0.5 * q;
    return alpha * a * a * a * a * (2.0 * q + 1.0);
  }
  double F(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    const double a = 1.0 - 0.5 * q;
    // dW/dq = -5 q (1 - q/2)^3, so F = -5 alpha (1 - q/2)^3 / h^2.
    return -5.0 * alpha * a * a * a * inv_h * inv_h;
  }
};

// Gaussian 1 / (pi h^2) exp(-q^2), truncated at 3h (it then misses e^-9 of its mass).
struct GaussianKernel {
  double h, inv_h, alpha, support, support2;
  explicit GaussianKernel(double h_);
  double W(double r) const {
    const double q = r * inv_h;
    if (q >= 3.0) return 0.0;
    return alpha * std::exp(-q * q);
  }
  double F(double r) const {
    const double q = r * inv_h;
    if (q >= 3.0) return 0.0;
    return -2.0 * alpha * inv_h * inv_h * std::exp(-q * q);
  }
};

// Calls f(kernel) with the concrete kernel of type k at smoothing length h: the one place where a
// runtime kernel choice becomes a compile-time type.
template <class Fn>
decltype(auto) with_kernel(KernelType k, double h, Fn&& f) {
  switch (k) {
    case KernelType::CubicSpline: return f(CubicSplineKernel(h));
    case KernelType::WendlandC2: return f(WendlandC2Kernel(h));
    case KernelType::Gaussian: return f(GaussianKernel(h));
    case KernelType::Quintic: break;
  }
  return f(QuinticKernel(h));
}

}  // namespace slamsph
