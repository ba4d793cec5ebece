#pragma once
// What the verification suites share: the metrics book that turns measured values into verdicts
// against the case's metrics file (and notices metrics the file expects but the suite did not
// compute, or values the suite computed that the file has no tolerance for), a wall clock, and the
// particle lattices the suites run the solver's passes on.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/cell_grid.hpp"
#include "solver/particles.hpp"
#include "solver/wall_clock.hpp"
#include "verification/metrics/metric_book.hpp"
#include "verification/metrics/verdict.hpp"

namespace slamsph::verification::suites {

using slamsph::WallClock;

// A case file named as the report may name it: its case folder and file name
// ("zhao_faltinsen/metrics.toml"), not the directory of the machine that judged it.
inline std::string case_relative(const std::filesystem::path& file) {
  return (file.parent_path().filename() / file.filename()).generic_string();
}

class MetricBook {
 public:
  explicit MetricBook(const std::filesystem::path& file) : metrics_(load_case_metrics(file)) {}
  // Only the metrics whose names start with "<variant>." (a suite run as one of several variants
  // that share a metrics file); the file must hold at least one.
  MetricBook(const std::filesystem::path& file, const std::string& variant) {
    const std::string prefix = variant + ".";
    const CaseMetrics all = load_case_metrics(file);
    metrics_.source_path = all.source_path;
    for (const std::string& name : all.order)
      if (name.compare(0, prefix.size(), prefix) == 0) {
        metrics_.by_name.emplace(name, all.at(name));
        metrics_.order.push_back(name);
      }
    if (metrics_.order.empty())
      throw std::runtime_error(case_relative(file) + ": no metric starts with '" + prefix + "'");
  }

  const CaseMetrics& metrics() const { return metrics_; }
  bool wants(const std::string& name) const { return metrics_.contains(name); }

  // The verdict of `value` for metric `name` of the file, filed under `case_name`, with `extra`
  // appended to its detail. A metric the file does not know is a failed verdict (a computed value
  // without a tolerance is a defect).
  void record(const std::string& case_name, const std::string& name, double value,
              const std::string& extra = "") {
    Verdict v;
    if (!metrics_.contains(name)) {
      v.case_name = case_name;
      v.metric = name;
      v.value = value;
      v.comparison = "?";
      v.reason = "no tolerance for this metric";
      v.passed = false;
      v.detail = "metric '" + name + "' is missing from " + case_relative(metrics_.source_path);
    } else {
      recorded_.insert(name);
      v = evaluate(metrics_.at(name), value, case_name);
    }
    if (!extra.empty()) v.detail += "; " + extra;
    verdicts_.push_back(v);
  }

  // A metric of the file not judged for a stated reason (its reference is not available): neither
  // a verdict nor a failure, and listed by skipped().
  void skip(const std::string& name, const std::string& why) {
    if (!wants(name)) return;
    recorded_.insert(name);
    skipped_.push_back(name + " (" + why + ")");
  }
  const std::vector<std::string>& skipped() const { return skipped_; }

  // All verdicts; every metric of the file that was neither recorded nor skipped becomes a failed
  // verdict.
  std::vector<Verdict> finish() const {
    std::vector<Verdict> out = verdicts_;
    for (const std::string& name : metrics_.order)
      if (recorded_.count(name) == 0) {
        const MetricSpec& s = metrics_.at(name);
        Verdict v;
        v.case_name = "(not computed)";
        v.metric = name;
        v.value = 0.0;
        v.tolerance = s.tolerance;
        v.comparison = to_string(s.comparison);
        v.expected = s.expected;
        v.reason = s.reason;
        v.passed = false;
        v.detail = "the metrics file expects this metric (" + s.source +
                   ") but the suite did not compute it (is its case or resolution in the run list?)";
        out.push_back(v);
      }
    return out;
  }

 private:
  CaseMetrics metrics_;
  std::vector<Verdict> verdicts_;
  std::set<std::string> recorded_;
  std::vector<std::string> skipped_;
};

// n x n fluid particles at spacing 1/n on the unit square, at ((i + 1/2) dx, (j + 1/2) dx), each
// coordinate moved by a uniform random offset in [-jitter dx, jitter dx] (std::mt19937 with `seed`,
// so that every run sees the same particles).
inline Particles unit_square_lattice(int n, double jitter, unsigned seed, double density) {
  Particles P;
  const double dx = 1.0 / n;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      double px = (i + 0.5) * dx, py = (j + 0.5) * dx;
      if (jitter > 0.0) {
        px += jitter * dx * u(rng);
        py += jitter * dx * u(rng);
      }
      P.add(px, py, density, Phase::Fluid);
    }
  return P;
}

// The box the cell grid of unit_square_lattice needs (one dx of slack on every side).
inline Box unit_square_box(int n) {
  const double dx = 1.0 / n;
  return Box{-dx, -dx, 1.0 + dx, 1.0 + dx};
}

}  // namespace slamsph::verification::suites
