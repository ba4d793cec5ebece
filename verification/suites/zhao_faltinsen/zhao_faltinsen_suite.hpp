#pragma once
// Constant-velocity wedge entry against Zhao & Faltinsen (1993): runs the solver's wedge scene
// (verification/cases/zhao_faltinsen/wedge_<deadrise>.toml) at a list of particle spacings, turns
// the face sensors into Cp(zeta) (cp_profile.hpp) and sets it beside the similarity solution,
// Wagner's outer solution and the modified Logvinovich model. Every value is judged against
// verification/cases/zhao_faltinsen/metrics.toml. The method and every number of it are written
// once, in verification/cases/zhao_faltinsen/README.md; the results' notes point there and give
// the numbers of the runs (kernel, h/dx, windows, cuts).
//
// The suite is a pipeline, one file per step in this folder: plan (which runs: presets x
// deadrises x ladder steps), runs (make or reuse them), measure (run file -> numbers), judge and
// ladder_judge (numbers -> verdicts), figures, tables, notes.
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "verification/references/search_path.hpp"
#include "verification/report/results.hpp"
#include "verification/suites/zhao_faltinsen/cp_profile.hpp"

namespace slamsph::verification {

// One deadrise of the suite.
struct ZhaoFaltinsenCase {
  std::string name;  // "deadrise_30": verdict case names and metric names
  double deadrise_deg = 30.0;
  std::string case_file;  // file name in the case directory
  // The cross-checks of the in-house similarity reference (similarity_reference.hpp): the
  // digitised Cp(zeta) of this deadrise looked up on the search path (empty: none is known) and
  // the row of the tabulated peaks, when they have one.
  std::string digitised_curve;
  std::optional<double> table_deadrise;
};

// 30 (Zhao-Faltinsen), 20 (Zhao-Faltinsen), 35.6 (the thesis) and 15 degrees (a low deadrise,
// judged against the in-house similarity solution alone).
const std::vector<ZhaoFaltinsenCase>& zhao_faltinsen_cases();

struct ZhaoFaltinsenOptions {
  // "coarse" (the default ctest, one step per deadrise) or "acceptance" (the ladder): the first
  // part of every metric name, so one metrics file holds both variants' tolerances.
  std::string variant = "acceptance";
  // Explicit spacings dx [m], any order, in place of the plan's (the acceptance's ladder in
  // delta/dx, the coarse variant's one dx); empty: the plan's.
  std::vector<double> resolutions;
  // Scheme presets by name (plan.toml's [[preset]] tables); empty: the ladder's presets, else the
  // plan's default.
  std::vector<std::string> presets;
  // The acceptance on plan.toml's [fine_ladder] (its delta/dx, deadrises and default presets) in
  // place of [ladder]; the metrics stay the acceptance's. Named "zhao_faltinsen_fine".
  bool fine_ladder = false;
  // A subset of zhao_faltinsen_cases(); empty: the plan's ([coarse], [ladder] or [fine_ladder]).
  std::vector<double> deadrises;
  std::filesystem::path cases_dir;     // empty: verification_cases_dir() / "zhao_faltinsen"
  std::filesystem::path metrics_file;  // empty: cases_dir / "metrics.toml"
  std::filesystem::path plan_file;     // empty: cases_dir / "plan.toml"
  std::filesystem::path run_dir;       // where the run files go (required)
  // Where the pressure-field scatter (.dat, .gp and, with gnuplot, .png) goes; empty: not written.
  std::filesystem::path figure_dir;
  int threads = 2;
  // Reuse a run file found in run_dir when it completed and records the same resolved options
  // (reusable_run_file; the report says so); otherwise every run is made afresh.
  bool reuse_runs = false;
  // The run list is part of the variant's: the metrics of the cases and spacings left out are
  // dropped with a note instead of failed as not computed.
  bool narrowed = false;
  std::ostream* progress = nullptr;  // one line per run (and the solver's progress lines)
  std::optional<ReferenceSearchPath> references;  // empty: ReferenceSearchPath::standard()
  // empty: "zhao_faltinsen" (acceptance), "zhao_faltinsen_fine" (on the fine ladder) or
  // "zhao_faltinsen_<variant>"
  std::string suite_name;
  std::vector<std::string> overrides;  // extra scene overrides for every run (key=value)
};

// The environment knobs of the suite's tests and of scripts/run-default.sh:
//   SLAMSPH_ZF_REUSE_RUNS=1  reuse_runs (re-judge or re-plot without running again);
//   SLAMSPH_ZF_THREADS=n     threads;
//   SLAMSPH_ZF_PRESETS=thesis,riemann  the scheme presets to run (both variants; names of
//     plan.toml's [[preset]] tables, checked when the suite plans its runs);
//   SLAMSPH_ZF_DEADRISES, SLAMSPH_ZF_RESOLUTIONS (comma-separated degrees and metres): the
//     acceptance variant only, a part of its ladder or explicit spacings in place of it
//     (narrowed). The coarse variant always judges its whole run list.
//   SLAMSPH_ZF_SUITE_NAME=name ([a-z0-9_]+, acceptance only): the suite's name, so that a
//     narrowed or re-spaced sweep writes <name>.results.toml and its figures beside the
//     acceptance's own instead of over them (the run files are shared).
// Throws std::invalid_argument for a list entry that is not a number or a malformed name.
void apply_zhao_faltinsen_environment(ZhaoFaltinsenOptions& options);

// Runs the suite. Verdict case names "<case>/<preset>/dx_<mm>mm" (per run) or "<case>/<preset>"
// (over the ladder); metric names "<variant>.<case>.dx_<mm>mm.<what>" (per run) and
// "<variant>.<case>.{finest,ladder,every_step}.<what>" (over the ladder), shared by the presets. Throws when
// the metrics or a case file cannot be read, or a run cannot be written; a run that fails
// (instability) gives failed verdicts with its diagnosis.
SuiteResults run_zhao_faltinsen_suite(const ZhaoFaltinsenOptions& options);

}  // namespace slamsph::verification
