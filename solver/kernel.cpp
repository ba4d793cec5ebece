#include "solver/kernel.hpp"

#include <cmath>

namespace slamsph {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

std::string to_string(KernelType k) {
  switch (k) {
    case KernelType::Quintic: return "quintic";
    case KernelType::CubicSpline: return "cubic";
    case KernelType::WendlandC2: return "wendland_c2";
    case KernelType::Gaussian: return "gaussian";
  }
  return "quintic";
}

std::optional<KernelType> kernel_from_string(const std::string& name) {
  for (KernelType k : {KernelType::Quintic, KernelType::CubicSpline, KernelType::WendlandC2,
                       KernelType::Gaussian})
    if (to_string(k) == name) return k;
  return std::nullopt;
}

double default_h_over_dx(KernelType k) {
  switch (k) {
    case KernelType::Quintic: return 1.33;
    case KernelType::CubicSpline: return 1.3;
    case KernelType::WendlandC2: return 2.0;
    case KernelType::Gaussian: return 1.0;
  }
  return 1.33;
}

double support_factor(KernelType k) {
  switch (k) {
    case KernelType::Quintic: return 3.0;
    case KernelType::CubicSpline: return 2.0;
    case KernelType::WendlandC2: return 2.0;
    case KernelType::Gaussian: return 3.0;
  }
  return 3.0;
}

QuinticKernel::QuinticKernel(double h_)
    : h(h_), inv_h(1.0 / h_), alpha(7.0 / (478.0 * kPi * h_ * h_)), support(3.0 * h_),
      support2(9.0 * h_ * h_) {}

CubicSplineKernel::CubicSplineKernel(double h_)
    : h(h_), inv_h(1.0 / h_), alpha(10.0 / (7.0 * kPi * h_ * h_)), support(2.0 * h_),
      support2(4.0 * h_ * h_) {}

WendlandC2Kernel::WendlandC2Kernel(double h_)
    : h(h_), inv_h(1.0 / h_), alpha(7.0 / (4.0 * kPi * h_ * h_)), support(2.0 * h_),
      support2(4.0 * h_ * h_) {}

GaussianKernel::GaussianKernel(double h_)
    : h(h_), inv_h(1.0 / h_), alpha(1.0 / (kPi * h_ * h_)), support(3.0 * h_),
      support2(9.0 * h_ * h_) {}

}  // namespace slamsph
