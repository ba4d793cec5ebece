#include "verification/suites/zhao_faltinsen/plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/scene_physics.hpp"
#include "verification/report/results.hpp"
#include "verification/suites/common/cases_dir.hpp"
#include "verification/theory/wedge_theory.hpp"

namespace slamsph::verification {

const std::vector<ZhaoFaltinsenCase>& zhao_faltinsen_cases() {
  static const std::vector<ZhaoFaltinsenCase> cases = {
      {"deadrise_30", 30.0, "wedge_30deg.toml", "zhao_faltinsen_1993_similarity_cp_30deg.csv",
       30.0},
      {"deadrise_20", 20.0, "wedge_20deg.toml", "zhao_faltinsen_1993_similarity_cp_20deg.csv",
       20.0},
      {"deadrise_35_6", 35.6, "wedge_35_6deg.toml", "", std::nullopt},
      {"deadrise_15", 15.0, "wedge_15deg.toml", "", std::nullopt},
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

// A comma-separated list of names; empty when the variable is unset or empty.
std::vector<std::string> env_names(const char* name) {
  std::vector<std::string> out;
  const char* v = std::getenv(name);
  if (!v) return out;
  const std::string s(v);
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t end = std::min(s.find(',', start), s.size());
    if (end > start) out.push_back(s.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

}  // namespace

void apply_zhao_faltinsen_environment(ZhaoFaltinsenOptions& o) {
  o.reuse_runs = env_flag("SLAMSPH_ZF_REUSE_RUNS");
  if (const char* v = std::getenv("SLAMSPH_ZF_THREADS"); v && *v)
    o.threads = std::max(1, std::atoi(v));
  if (auto names = env_names("SLAMSPH_ZF_PRESETS"); !names.empty()) o.presets = std::move(names);
  if (o.variant != "acceptance") return;
  o.resolutions = env_list("SLAMSPH_ZF_RESOLUTIONS", o.resolutions);
  o.deadrises = env_list("SLAMSPH_ZF_DEADRISES", o.deadrises);
  o.narrowed = std::getenv("SLAMSPH_ZF_DEADRISES") || std::getenv("SLAMSPH_ZF_RESOLUTIONS");
  if (const char* v = std::getenv("SLAMSPH_ZF_SUITE_NAME"); v && *v) {
    const std::string name(v);
    if (!valid_file_stem(name))
      throw std::invalid_argument("SLAMSPH_ZF_SUITE_NAME: expected [a-z0-9_]+, got \"" + name + "\"");
    o.suite_name = name;
  }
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
  const bool acceptance = opt.variant == "acceptance";
  if (opt.fine_ladder && !acceptance)
    throw std::invalid_argument("run_zhao_faltinsen_suite: the fine ladder is the acceptance's");
  p.suite = !opt.suite_name.empty() ? opt.suite_name
            : opt.fine_ladder       ? std::string("zhao_faltinsen_fine")
            : acceptance            ? std::string("zhao_faltinsen")
                                    : "zhao_faltinsen_" + opt.variant;
  if (opt.run_dir.empty())
    throw std::invalid_argument("run_zhao_faltinsen_suite: run_dir is empty");
  p.cases_dir = opt.cases_dir.empty() ? verification_cases_dir() / "zhao_faltinsen" : opt.cases_dir;
  p.metrics_file = opt.metrics_file.empty() ? p.cases_dir / "metrics.toml" : opt.metrics_file;
  p.file = read_plan_file(opt.plan_file.empty() ? p.cases_dir / "plan.toml" : opt.plan_file);
  p.refs = opt.references ? *opt.references : ReferenceSearchPath::standard();
  const PlanLadder& ladder = opt.fine_ladder ? p.file.fine_ladder : p.file.ladder;
  p.dxs = opt.resolutions;
  if (p.dxs.empty() && !acceptance) p.dxs = {p.file.coarse_dx};
  if (p.dxs.empty()) p.ladder = ladder.delta_over_dx;
  std::sort(p.dxs.begin(), p.dxs.end(), std::greater<double>());
  const std::vector<double>& deadrises = !opt.deadrises.empty() ? opt.deadrises
                                         : acceptance           ? ladder.deadrises
                                                                : p.file.coarse_deadrises;
  for (double deadrise : deadrises) p.cases.push_back(&case_for(deadrise));
  const std::vector<std::string>& presets = !opt.presets.empty()               ? opt.presets
                                            : acceptance && !ladder.presets.empty() ? ladder.presets
                                                                              : p.file.default_presets;
  for (const std::string& name : presets) p.presets.push_back(&find_preset(p.file, name));
  if (p.presets.empty()) throw std::invalid_argument("run_zhao_faltinsen_suite: no preset");
  return p;
}

std::vector<PlannedStep> planned_steps(const Plan& plan, const ZhaoFaltinsenCase& c) {
  const Scene base = load_scene((plan.cases_dir / c.case_file).string(), {});
  const double beta = degrees(base.wedge->geometry.deadrise_deg);
  const double B = base.wedge->geometry.breadth, V = base.wedge->motion.velocity;
  const double delta = jet_root_thickness(V, similarity_window(B, beta, V), beta);
  std::vector<PlannedStep> steps;
  for (double dx : plan.dxs) steps.push_back({dx, delta / dx});
  for (double r : plan.ladder) {
    const double dx = ladder_spacing(B, beta, V, r);
    steps.push_back({dx, delta / dx});
  }
  return steps;
}

std::string mm_label(double dx) { return fmt::format("{:g}mm", dx * 1000.0); }

Scene planned_scene(const Plan& plan, const ZhaoFaltinsenCase& c, const SchemePreset& preset,
                    double dx, const std::vector<std::string>& overrides) {
  const std::string tag = preset.name == "thesis" ? std::string() : preset.name + "_";
  std::vector<std::string> ov = {
      fmt::format("geometry.dx={}", dx),
      fmt::format("scene.name=\"zf_{}_{}dx_{}\"", c.name, tag, mm_label(dx))};
  ov.insert(ov.end(), preset.overrides.begin(), preset.overrides.end());
  ov.insert(ov.end(), overrides.begin(), overrides.end());
  Scene scene = load_scene((plan.cases_dir / c.case_file).string(), ov);
  const double T = case_physics(scene).T;
  if (scene.run.end_time < T * (1.0 - kWindowEndSlack))
    throw std::runtime_error(
        fmt::format("{}: run.end_time {} s ends before the similarity window T = {} s", c.case_file,
                    scene.run.end_time, T));
  return scene;
}

}  // namespace slamsph::verification::zhao_faltinsen
