#include "verification/references/interpolation.hpp"

#include "verification/metrics/gsl_support.hpp"

#include <fmt/format.h>
#include <gsl/gsl_interp.h>

#include <cmath>
#include <stdexcept>

namespace slamsph::verification {

std::string to_string(InterpolationMethod method) {
  switch (method) {
    case InterpolationMethod::Linear: return "linear";
    case InterpolationMethod::Steffen: return "steffen";
  }
  return "unknown";
}

namespace {
const gsl_interp_type* gsl_type(InterpolationMethod method) {
  return method == InterpolationMethod::Steffen ? gsl_interp_steffen : gsl_interp_linear;
}
struct InterpDeleter {
  void operator()(gsl_interp* p) const { gsl_interp_free(p); }
};
struct AccelDeleter {
  void operator()(gsl_interp_accel* p) const { gsl_interp_accel_free(p); }
};
}  // namespace

struct Interpolant::Impl {
  std::string name;
  InterpolationMethod method;
  FunctionSamples nodes;
  std::unique_ptr<gsl_interp, InterpDeleter> interp;
  std::unique_ptr<gsl_interp_accel, AccelDeleter> accel;

  Impl(std::string name_, InterpolationMethod method_, FunctionSamples nodes_)
      : name(std::move(name_)), method(method_), nodes(std::move(nodes_)) {
    const gsl_interp_type* type = gsl_type(method);
    const std::size_t min_size = gsl_interp_type_min_size(type);
    if (nodes.x.size() < min_size)
      throw std::invalid_argument(fmt::format(
          "interpolating '{}' with {}: needs at least {} distinct abscissae, has {}", name,
          to_string(method), min_size, nodes.x.size()));
    ScopedGslErrorHandlerOff guard;
    interp.reset(gsl_interp_alloc(type, nodes.x.size()));
    accel.reset(gsl_interp_accel_alloc());
    if (!interp || !accel)
      throw std::runtime_error(fmt::format("interpolating '{}': GSL allocation failed", name));
    check_gsl(gsl_interp_init(interp.get(), nodes.x.data(), nodes.y.data(), nodes.x.size()),
              fmt::format("interpolating '{}': gsl_interp_init", name));
  }
};

Interpolant::Interpolant(const ReferenceCurve& curve, InterpolationMethod method)
    : Interpolant(curve.x, curve.y, method,
                  curve.source_path.empty() ? curve.y_name : curve.source_path) {}

Interpolant::Interpolant(const std::vector<double>& x, const std::vector<double>& y,
                         InterpolationMethod method, const std::string& name) {
  FunctionSamples nodes;
  try {
    nodes = merge_duplicate_abscissae(x, y);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("interpolating '{}': {}", name, e.what()));
  }
  impl_ = std::make_unique<Impl>(name, method, std::move(nodes));
}

Interpolant::~Interpolant() = default;
Interpolant::Interpolant(Interpolant&&) noexcept = default;
Interpolant& Interpolant::operator=(Interpolant&&) noexcept = default;

Interpolant::Interpolant(const Interpolant& other)
    : impl_(std::make_unique<Impl>(other.impl_->name, other.impl_->method, other.impl_->nodes)) {}

Interpolant& Interpolant::operator=(const Interpolant& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(other.impl_->name, other.impl_->method,
                                                     other.impl_->nodes);
  return *this;
}

std::optional<double> Interpolant::operator()(double x) const {
  if (!contains(x)) return std::nullopt;  // also false for NaN
  const auto& n = impl_->nodes;
  double y = 0.0;
  // In range, gsl_interp_eval_e cannot fail; the guard keeps a GSL surprise from aborting.
  ScopedGslErrorHandlerOff guard;
  const int status = gsl_interp_eval_e(impl_->interp.get(), n.x.data(), n.y.data(), x,
                                       impl_->accel.get(), &y);
  check_gsl(status, fmt::format("interpolating '{}' at x = {}", impl_->name, x));
  return y;
}

double Interpolant::at(double x) const {
  if (auto y = (*this)(x)) return *y;
  throw std::out_of_range(fmt::format("interpolating '{}': x = {} is outside [{}, {}] "
                                      "(no extrapolation)",
                                      impl_->name, x, x_min(), x_max()));
}

double Interpolant::x_min() const { return impl_->nodes.x.front(); }
double Interpolant::x_max() const { return impl_->nodes.x.back(); }
InterpolationMethod Interpolant::method() const { return impl_->method; }
const std::string& Interpolant::name() const { return impl_->name; }
const std::vector<double>& Interpolant::nodes_x() const { return impl_->nodes.x; }
const std::vector<double>& Interpolant::nodes_y() const { return impl_->nodes.y; }
std::size_t Interpolant::merged_points() const { return impl_->nodes.merged_points; }

}  // namespace slamsph::verification
