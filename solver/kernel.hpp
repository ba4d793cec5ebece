#pragma once
// Smoothing kernels W(r, h) in two dimensions behind one interface. Each kernel is a small value
// type with W(r) and F(r) = (1/r) dW/dr, so that grad_i W_ij = F(r_ij) (r_i - r_j); the pair loops
// are templates over the kernel type so that the active kernel is inlined.
#include <algorithm>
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

// The kernels are written without branches on q: the pieces of each spline are clamped at zero
// (max(k - q, 0)), which gives the exact piecewise polynomial, W = grad W = 0 beyond the support,
// and no mispredicted branches in the pair loops.

// Quintic spline, thesis (3.29); 2-D normalisation 7 / (478 pi h^2), support 3h.
struct QuinticKernel {
  double h, inv_h, alpha, support, support2;
  explicit QuinticKernel(double h_);
  double W(double r) const {
    const double q = r * inv_h;
    const double a = std::max(3.0 - q, 0.0), b = std::max(2.0 - q, 0.0), c = std::max(1.0 - q, 0.0);
    const double a2 = a * a, b2 = b * b, c2 = c * c;
    return alpha * (a2 * a2 * a - 6.0 * b2 * b2 * b + 15.0 * c2 * c2 * c);
  }
  // (1/r) dW/dr. For q < 1 the three terms of dW/dq cancel to O(q); expanded by hand, dW/dq / q
  // is -120 + 120 q^2 - 50 q^3 there, exact and free of cancellation as r -> 0.
  double F(double r) const { return F(r, 1.0 / r); }
  // The same with 1/r supplied by a pair loop that needs it anyway (one division per pair).
  double F(double r, double inv_r) const {
    const double q = r * inv_h;
    const double a = std::max(3.0 - q, 0.0), b = std::max(2.0 - q, 0.0);
    const double a2 = a * a, b2 = b * b;
    const double outer = alpha * inv_h * (-5.0 * a2 * a2 + 30.0 * b2 * b2) * inv_r;
    const double inner = alpha * inv_h * inv_h * (-120.0 + q * q * (120.0 - 50.0 * q));
    return q < 1.0 ? inner : outer;
  }
};

// Cubic B-spline, thesis (3.28) in Monaghan's form; 2-D normalisation 10 / (7 pi h^2), support 2h.
// (The thesis prints 3/2 - R^2 + R^3/2, a typo for 2/3 - R^2 + R^3/2 with 15/(7 pi h^2).)
// W = alpha (b^3 / 4 - c^3) with b = max(2 - q, 0), c = max(1 - q, 0).
struct CubicSplineKernel {
  double h, inv_h, alpha, support, support2;
  explicit CubicSplineKernel(double h_);
  double W(double r) const {
    const double q = r * inv_h;
    const double b = std::max(2.0 - q, 0.0), c = std::max(1.0 - q, 0.0);
    return alpha * (0.25 * b * b * b - c * c * c);
  }
  double F(double r) const { return F(r, 1.0 / r); }
  double F(double r, double inv_r) const {
    const double q = r * inv_h;
    const double b = std::max(2.0 - q, 0.0);
    // For q < 1, dW/dq / q = -3 + 2.25 q (finite at q = 0).
    const double inner = alpha * inv_h * inv_h * (-3.0 + 2.25 * q);
    const double outer = alpha * inv_h * (-0.75 * b * b) * inv_r;
    return q < 1.0 ? inner : outer;
  }
};

// Wendland C2 in 2-D: 7 / (4 pi h^2) (1 - q/2)^4 (2q + 1), support 2h.
struct WendlandC2Kernel {
  double h, inv_h, alpha, support, support2;
  explicit WendlandC2Kernel(double h_);
  double W(double r) const {
    const double q = r * inv_h;
    const double a = std::max(1.0 - 0.5 * q, 0.0), a2 = a * a;
    return alpha * a2 * a2 * (2.0 * q + 1.0);
  }
  double F(double r, double /*inv_r*/ = 0.0) const {
    // dW/dq = -5 q (1 - q/2)^3, so F = -5 alpha (1 - q/2)^3 / h^2.
    const double a = std::max(1.0 - 0.5 * r * inv_h, 0.0);
    return -5.0 * alpha * a * a * a * inv_h * inv_h;
  }
};

// Gaussian 1 / (pi h^2) exp(-q^2), truncated at 3h (it then misses e^-9 of its mass).
struct GaussianKernel {
  double h, inv_h, alpha, support, support2;
  explicit GaussianKernel(double h_);
  double W(double r) const {
    const double q = r * inv_h;
    const double w = alpha * std::exp(-q * q);
    return q < 3.0 ? w : 0.0;
  }
  double F(double r, double /*inv_r*/ = 0.0) const {
    const double q = r * inv_h;
    const double f = -2.0 * alpha * inv_h * inv_h * std::exp(-q * q);
    return q < 3.0 ? f : 0.0;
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
