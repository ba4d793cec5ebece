#pragma once
// The kernels' shapes, written down here from their definitions (thesis (3.28), (3.29); Wendland
// 1995; the Gaussian), independently of solver/kernel.cpp. A polynomial kernel is
//   W(r) = alpha sum_t c_t (k_t - q)_+^{n_t} Q_t(q),   q = r / h,
// and its 2-D normalisation follows from 1 = 2 pi h^2 alpha int_0^R q w(q) dq with the exact
//   int_0^k q^{m+1} (k - q)^n dq = k^{m+n+2} (m+1)! n! / (m+n+2)!     (a Beta integral).
#include <cmath>
#include <string>
#include <vector>

#include "solver/kernel.hpp"

namespace slamsph::verification::suites::kernels {

inline constexpr double kPi = 3.14159265358979323846;

struct ShapeTerm {
  double c;
  double k;
  int n;
  std::vector<double> Q;  // coefficients of Q(q), lowest power first
};

struct KernelShape {
  KernelType type;
  std::string name;
  double R;                    // support / h
  std::vector<double> knots;   // interior knots of the spline, in q
  std::vector<ShapeTerm> terms;
  bool gaussian = false;       // exp(-q^2) on [0, 3), no polynomial

  // w(q), the kernel without its constant.
  double w(double q) const;
  // dw/dq.
  double dw(double q) const;
  // int_0^R q w(q) dq, exactly (Beta integrals; for the Gaussian the untruncated 1/2, which is
  // the convention of its constant 1 / (pi h^2)).
  double radial_integral() const;
  // alpha h^2 derived from the shape.
  double alpha_h2() const { return 1.0 / (2.0 * kPi * radial_integral()); }
  // The exact integral of the implemented (possibly truncated) kernel: 1, or 1 - e^{-9}.
  double expected_integral() const;
  // The exact diagonal of int x (x) grad W dA: -int W dA plus the boundary term of a truncated
  // kernel; the implemented grad W has no delta at the cut, so for the Gaussian
  //   pi int_0^R r^3 F dr = -2 int_0^3 q^3 e^{-q^2} dq = -(1 - (1 + R^2) e^{-R^2}).
  double expected_gradient_moment() const;
};

// Defined inline: the measurements call them at thousands of samples.
inline double KernelShape::w(double q) const {
  if (gaussian) return q < R ? std::exp(-q * q) : 0.0;
  double s = 0.0;
  for (const ShapeTerm& t : terms) {
    if (q >= t.k) continue;
    double Qv = 0.0;
    for (std::size_t m = t.Q.size(); m-- > 0;) Qv = Qv * q + t.Q[m];
    s += t.c * std::pow(t.k - q, t.n) * Qv;
  }
  return s;
}

inline double KernelShape::dw(double q) const {
  if (gaussian) return q < R ? -2.0 * q * std::exp(-q * q) : 0.0;
  double s = 0.0;
  for (const ShapeTerm& t : terms) {
    if (q >= t.k) continue;
    double Qv = 0.0, dQ = 0.0;
    for (std::size_t m = t.Q.size(); m-- > 0;) Qv = Qv * q + t.Q[m];
    for (std::size_t m = t.Q.size(); m-- > 1;) dQ = dQ * q + static_cast<double>(m) * t.Q[m];
    const double a = t.k - q;
    s += t.c * (-t.n * std::pow(a, t.n - 1) * Qv + std::pow(a, t.n) * dQ);
  }
  return s;
}

// Every kernel of the solver, in the order the suite reports them.
std::vector<KernelShape> kernel_shapes();

}  // namespace slamsph::verification::suites::kernels
