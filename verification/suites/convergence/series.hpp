#pragma once
// Levels -> the numbers judged and reported for one kernel on one lattice: per operator the
// errors against dx, the fitted and local orders, the finest projection and the floors; and the
// linear-field checks.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "solver/kernel.hpp"
#include "verification/metrics/convergence.hpp"
#include "verification/suites/convergence/measure.hpp"

namespace slamsph::verification::suites::convergence {

struct OperatorSeries {
  std::string op;
  std::vector<double> l2, linf;     // relative errors, coarsest first
  OrderFit fit;                     // least-squares slope of log l2 on log dx
  double local_order = 0.0;         // from the two finest lattices
  double finest_projection = 0.0;
  std::optional<double> floor_finest, floor_coarsest;  // plain operators only
};

struct LatticeSeries {
  std::string kernel, lattice;
  KernelType type = KernelType::Quintic;
  double jitter = 0.0;
  std::vector<int> n;
  std::vector<double> dx;
  std::vector<std::size_t> interior;
  std::vector<OperatorSeries> ops;  // in the order of operator_list()
  double linear_corrected_max = 0.0, linear_plain_max = 0.0;
  std::vector<double> linear_plain_l2;
  OrderFit linear_plain_fit;

  const OperatorSeries& at(const std::string& op) const;
};

// Every level of plan.hpp's kResolutions for one kernel and lattice, measured and summarised.
LatticeSeries measure_series(const std::string& kernel, const std::string& lattice);

}  // namespace slamsph::verification::suites::convergence
