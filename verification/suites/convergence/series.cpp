#include "verification/suites/convergence/series.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "verification/suites/convergence/plan.hpp"

namespace slamsph::verification::suites::convergence {
namespace {

OperatorSeries summarise_operator(const std::string& op, const std::vector<double>& dx,
                                  const std::vector<LevelResult>& levels) {
  OperatorSeries s;
  s.op = op;
  for (const LevelResult& l : levels) {
    s.l2.push_back(l.ops.at(op).l2());
    s.linf.push_back(l.ops.at(op).linf());
  }
  s.fit = fit_observed_order(dx, s.l2);
  const std::size_t m = s.l2.size();
  s.local_order = std::log(s.l2[m - 2] / s.l2[m - 1]) / std::log(dx[m - 2] / dx[m - 1]);
  s.finest_projection = levels.back().ops.at(op).projection();
  if (levels.back().gaps.count(op)) {
    s.floor_finest = levels.back().gaps.at(op).l2();
    s.floor_coarsest = levels.front().gaps.at(op).l2();
  }
  return s;
}

}  // namespace

const OperatorSeries& LatticeSeries::at(const std::string& op) const {
  for (const OperatorSeries& s : ops)
    if (s.op == op) return s;
  throw std::out_of_range("convergence suite: no operator '" + op + "'");
}

LatticeSeries measure_series(const std::string& kernel, const std::string& lattice) {
  LatticeSeries s;
  s.kernel = kernel;
  s.lattice = lattice;
  s.type = *kernel_from_string(kernel);
  s.jitter = lattice_jitter(lattice);
  std::vector<LevelResult> levels;
  for (int n : kResolutions) levels.push_back(measure_level(s.type, n, s.jitter));
  for (const LevelResult& l : levels) {
    s.n.push_back(l.n);
    s.dx.push_back(l.dx);
    s.interior.push_back(l.interior);
    s.linear_corrected_max = std::max(s.linear_corrected_max, l.linear_corrected);
    s.linear_plain_max = std::max(s.linear_plain_max, l.linear_plain.linf());
    s.linear_plain_l2.push_back(l.linear_plain.l2());
  }
  s.linear_plain_fit = fit_observed_order(s.dx, s.linear_plain_l2);
  for (const std::string& op : operator_list()) s.ops.push_back(summarise_operator(op, s.dx, levels));
  return s;
}

}  // namespace slamsph::verification::suites::convergence
