#include "verification/suites/convergence/judge.hpp"

#include <string>

namespace slamsph::verification::suites::convergence {
namespace {

void judge_operator(const std::string& base, const std::string& case_base,
                    const OperatorSeries& s, MetricBook& book) {
  const std::string mb = base + "." + s.op;
  const std::string cn = case_base + "/" + s.op;
  const auto record = [&](const std::string& what, double v) {
    if (book.wants(mb + "." + what)) book.record(cn, mb + "." + what, v);
  };
  record("order", s.fit.order);
  record("local_order", s.local_order);
  record("finest_l2_error", s.l2.back());
  record("coarsest_l2_error", s.l2.front());
  record("finest_projection", s.finest_projection);
  if (s.floor_finest) record("floor_finest", *s.floor_finest);
  if (s.floor_coarsest) record("floor_coarsest", *s.floor_coarsest);
}

}  // namespace

void judge_series(const LatticeSeries& s, MetricBook& book) {
  const std::string base = s.kernel + "." + s.lattice;
  const std::string case_base = s.kernel + "/" + s.lattice;
  for (const OperatorSeries& op : s.ops) judge_operator(base, case_base, op, book);
  const auto record = [&](const std::string& name, double v) {
    if (book.wants(name)) book.record(case_base, name, v);
  };
  record(base + ".linear_field.corrected_max_error", s.linear_corrected_max);
  record(base + ".linear_field.plain_max_error", s.linear_plain_max);
  record(base + ".linear_field.plain_l2_finest", s.linear_plain_l2.back());
  record(base + ".linear_field.plain_l2_order", s.linear_plain_fit.order);
  // The fits mean something only with enough particles in the window.
  record(base + ".interior_particles_coarsest", static_cast<double>(s.interior.front()));
}

}  // namespace slamsph::verification::suites::convergence
