#pragma once
// Interpolation of a reference curve (GSL gsl_interp), inside its abscissa range only: no
// extrapolation, ever. operator() returns std::nullopt outside [x_min, x_max].
//
// Nodes: the curve is first made a function of x by merge_duplicate_abscissae (stable sort, exact
// duplicate abscissae merged into one point with the mean ordinate), because GSL requires strictly
// increasing x. Steffen's method (monotone between nodes, no overshoot: the right choice next to the
// near-vertical drop behind a pressure peak) needs at least 3 nodes after merging, linear needs 2.
//
// An Interpolant keeps a gsl_interp_accel (a lookup cache) that evaluation updates: one object must
// not be evaluated from two threads at once. Copies build their own GSL state; a moved-from
// Interpolant may only be destroyed or assigned to.
#include "verification/references/reference_curve.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace slamsph::verification {

enum class InterpolationMethod { Linear, Steffen };

std::string to_string(InterpolationMethod method);

class Interpolant {
 public:
  // Throws std::invalid_argument (naming the curve's source) when there are too few distinct
  // abscissae for the method or the curve holds non-finite values.
  Interpolant(const ReferenceCurve& curve, InterpolationMethod method);
  Interpolant(const std::vector<double>& x, const std::vector<double>& y, InterpolationMethod method,
              const std::string& name = "interpolant");
  ~Interpolant();
  Interpolant(const Interpolant& other);
  Interpolant& operator=(const Interpolant& other);
  Interpolant(Interpolant&&) noexcept;
  Interpolant& operator=(Interpolant&&) noexcept;

  // The interpolated value at x, or std::nullopt when x lies outside [x_min, x_max] (or is NaN).
  std::optional<double> operator()(double x) const;
  // As operator(), but throws std::out_of_range naming the range when x is outside it.
  double at(double x) const;
  bool contains(double x) const { return x >= x_min() && x <= x_max(); }

  double x_min() const;
  double x_max() const;
  InterpolationMethod method() const;
  const std::string& name() const;
  // The nodes after merging duplicates (strictly increasing x).
  const std::vector<double>& nodes_x() const;
  const std::vector<double>& nodes_y() const;
  std::size_t merged_points() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slamsph::verification
