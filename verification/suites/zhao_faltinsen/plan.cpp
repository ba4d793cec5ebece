#include "verification/suites/zhao_faltinsen/plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "verification/suites/common/cases_dir.hpp"

namespace slamsph::verification {

const std::vector<ZhaoFaltinsenCase>& zhao_faltinsen_cases() {
  static const std::vector<ZhaoFaltinsenCase> cases = {
      {"deadrise_30", 30.0, "wedge_30deg.toml", "zhao_faltinsen_1993_similarity_cp_30deg.csv", true,
       30.0},
      {"deadrise_20", 20.0, "wedge_20deg.toml", "zhao_faltinsen_1993_similarity_cp_20deg.csv", true,
       20.0},
      {"deadrise_35_6", 35.6, "wedge_35_6deg.toml", "zhao_faltinsen_1993_similarity_cp_30deg.csv",
       false, std::nullopt},
  };
  return cases;
}

namespace {

bool env_flag(const char* name) {
  const char* v = std::getenv(name);
  return v && *v && std::string(v) != "0";
}

// A comma-separated list of numbers; `fallback` when the variable is unset, empty or lists none.
std::vector<double> env_list(const char* name, std::vector<double> fallback) {
  const char* v = std::getenv(name);
  if (!v || !*v) return fallback;
  std::vector<double> out;
  const std::string s(v);
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t end = std::min(s.find(',', start), s.size());
    if (end > start) out.push_back(std::stod(s.substr(start, end - start)));
    start = end + 1;
  }
  return out.empty() ? fallback : out;
}

}  // namespace

void apply_zhao_faltinsen_environment(ZhaoFaltinsenOptions& o) {
  o.reuse_runs = env_flag("SLAMSPH_ZF_REUSE_RUNS");
  if (const char* v = std::getenv("SLAMSPH_ZF_THREADS"); v && *v)
    o.threads = std::max(1, std::atoi(v));
  if (o.variant != "acceptance") return;
  o.resolutions = env_list("SLAMSPH_ZF_RESOLUTIONS", o.resolutions);
  o.deadrises = env_list("SLAMSPH_ZF_DEADRISES", o.deadrises);
  o.narrowed = std::getenv("SLAMSPH_ZF_DEADRISES") || std::getenv("SLAMSPH_ZF_RESOLUTIONS");
}

}  // namespace slamsph::verification

namespace slamsph::verification::zhao_faltinsen {

namespace {

const ZhaoFaltinsenCase& case_for(double deadrise) {
  const auto& all = zhao_faltinsen_cases();
  const auto it = std::find_if(all.begin(), all.end(), [&](const ZhaoFaltinsenCase& c) {
    return std::fabs(c.deadrise_deg - deadrise) < 1e-9;
  });
  if (it == all.end())
    throw std::invalid_argument(
        fmt::format("run_zhao_faltinsen_suite: no case for {} deg", deadrise));
  return *it;
}

}  // namespace

Plan plan_suite(const ZhaoFaltinsenOptions& opt) {
  Plan p;
  p.suite = !opt.suite_name.empty()       ? opt.suite_name
            : opt.variant == "acceptance" ? std::string("zhao_faltinsen")
                                          : "zhao_faltinsen_" + opt.variant;
  if (opt.run_dir.empty())
    throw std::invalid_argument("run_zhao_faltinsen_suite: run_dir is empty");
  if (opt.resolutions.empty())
    throw std::invalid_argument("run_zhao_faltinsen_suite: no resolution");
  p.cases_dir = opt.cases_dir.empty() ? verification_cases_dir() / "zhao_faltinsen" : opt.cases_dir;
  p.metrics_file = opt.metrics_file.empty() ? p.cases_dir / "metrics.toml" : opt.metrics_file;
  p.refs = opt.references ? *opt.references : ReferenceSearchPath::standard();
  p.dxs = opt.resolutions;
  std::sort(p.dxs.begin(), p.dxs.end(), std::greater<double>());
  for (double deadrise : opt.deadrises) p.cases.push_back(&case_for(deadrise));
  return p;
}

std::string mm_label(double dx) { return fmt::format("{:g}mm", dx * 1000.0); }

Scene planned_scene(const Plan& plan, const ZhaoFaltinsenCase& c, double dx,
                    const std::vector<std::string>& overrides) {
  std::vector<std::string> ov = {fmt::format("geometry.dx={}", dx),
                                 fmt::format("scene.name=\"zf_{}_dx_{}\"", c.name, mm_label(dx))};
  ov.insert(ov.end(), overrides.begin(), overrides.end());
  Scene scene = load_scene((plan.cases_dir / c.case_file).string(), ov);
  const double T = case_physics(scene).T;
  if (scene.run.end_time < T * (1.0 - 1e-4))
    throw std::runtime_error(
        fmt::format("{}: run.end_time {} s ends before the similarity window T = {} s", c.case_file,
                    scene.run.end_time, T));
  return scene;
}

std::optional<ReferenceTable> load_peak_table(const Plan& plan, ReferenceNotes& notes) {
  const std::string file = "zhao_faltinsen_1993_similarity_peaks.csv";
  if (const auto path = plan.refs.find(file)) return read_reference_table(*path);
  notes.missing.push_back(plan.refs.not_available_message(file));
  return std::nullopt;
}

CaseResult case_with_references(const ZhaoFaltinsenCase& c,
                                const std::optional<ReferenceTable>& table, const Plan& plan,
                                ReferenceNotes& notes) {
  CaseResult cr;
  cr.c = &c;
  if (table && c.table_deadrise) {
    const auto& d = table->column("deadrise_deg");
    for (std::size_t i = 0; i < d.size(); ++i)
      if (std::fabs(d[i] - *c.table_deadrise) < 1e-9) {
        cr.table_cp = table->column("Cp_max")[i];
        cr.table_zeta = table->column("zeta_max")[i];
      }
  }
  const auto path = plan.refs.find(c.reference_curve);
  if (!path) {
    cr.curve_missing = plan.refs.not_available_message(c.reference_curve);
    notes.missing.push_back(
        fmt::format("{}: {}; the checks that need the curve are skipped, every other check runs.",
                    c.name, cr.curve_missing));
    return cr;
  }
  cr.curve = read_reference_curve(*path);
  if (c.own_reference) {
    cr.zeta_cut = jet_start(*cr.curve);
    std::string prov;
    for (const std::string& line : cr.curve->provenance) prov += (prov.empty() ? "" : " / ") + line;
    notes.provenance.push_back(fmt::format("Digitised curve for {} deg: `{}` ({}).", c.deadrise_deg,
                                           path->name(), prov));
  }
  return cr;
}

}  // namespace slamsph::verification::zhao_faltinsen
