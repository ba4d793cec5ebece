// The Zhao-Faltinsen suite as a pipeline: plan -> make or reuse the runs -> measure -> judge ->
// figures, tables, notes.
#include <fmt/format.h>

#include <algorithm>
#include <exception>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "solver/version.hpp"
#include "verification/suites/common/suite_support.hpp"
#include "verification/suites/zhao_faltinsen/figures.hpp"
#include "verification/suites/zhao_faltinsen/judge.hpp"
#include "verification/suites/zhao_faltinsen/notes.hpp"
#include "verification/suites/zhao_faltinsen/plan.hpp"
#include "verification/suites/zhao_faltinsen/runs.hpp"
#include "verification/suites/zhao_faltinsen/similarity_reference.hpp"
#include "verification/suites/zhao_faltinsen/tables.hpp"
#include "verification/suites/zhao_faltinsen/zhao_faltinsen_suite.hpp"

namespace slamsph::verification {

namespace {

using namespace zhao_faltinsen;

// One case's runs, made or reused and measured. A run that completed but left nothing to measure
// (no wetted sensor, say) is judged like a failed run, with the reason.
void run_case(CaseResult& cr, const Plan& plan, const ZhaoFaltinsenOptions& opt) {
  for (const PlannedStep& step : planned_steps(plan, *cr.c)) {
    RunMeasure m;
    m.dx = step.dx;
    m.delta_over_dx = step.delta_over_dx;
    m.label = mm_label(step.dx);
    const Scene scene = planned_scene(plan, *cr.c, *cr.preset, step.dx, opt.overrides);
    cr.phys = case_physics(scene);
    m.run = make_or_reuse_run(scene, cr.label() + " dx = " + m.label, opt);
    if (m.run.completed) {
      try {
        measure_run(cr, m);
      } catch (const std::exception& e) {
        m.run.completed = false;
        m.run.failure = "analysis";
        m.run.diagnosis = e.what();
      }
    }
    cr.runs.push_back(std::move(m));
  }
}

// Drops the "(not computed)" verdicts that `unjudged` names (the metrics of runs a narrowed or
// fine run list left out), not failing them, and says how many with `note`.
void drop_unjudged(SuiteResults& res, const std::function<bool(const Verdict&)>& unjudged,
                   const std::function<std::string(std::size_t)>& note) {
  std::size_t dropped = 0;
  std::vector<Verdict> kept;
  for (const Verdict& v : res.verdicts)
    if (v.case_name == "(not computed)" && unjudged(v))
      ++dropped;
    else
      kept.push_back(v);
  res.verdicts = std::move(kept);
  res.notes.push_back(note(dropped));
}

// A narrowed run list judges only what it ran.
void drop_metrics_not_run(SuiteResults& res) {
  drop_unjudged(
      res, [](const Verdict&) { return true; },
      [](std::size_t n) {
        return "Narrowed sweep (SLAMSPH_ZF_DEADRISES / SLAMSPH_ZF_RESOLUTIONS): " +
               std::to_string(n) +
               " metrics of the cases and ladder steps not run (a ladder without its ratio-2 pair) "
               "are not judged here.";
      });
}

// The fine ladder judges its own deadrises: the acceptance metrics of the others (the metrics
// file holds all four).
void drop_metrics_of_cases_not_planned(SuiteResults& res, const Plan& plan,
                                       const std::string& variant) {
  std::string planned;
  for (const ZhaoFaltinsenCase* c : plan.cases) planned += (planned.empty() ? "" : ", ") + c->name;
  const auto of_other_case = [&](const Verdict& v) {
    for (const ZhaoFaltinsenCase& c : zhao_faltinsen_cases()) {
      const std::string head = variant + "." + c.name + ".";
      const bool is_planned = std::find(plan.cases.begin(), plan.cases.end(), &c) != plan.cases.end();
      if (!is_planned && v.metric.compare(0, head.size(), head) == 0) return true;
    }
    return false;
  };
  drop_unjudged(res, of_other_case, [&](std::size_t n) {
    return "The fine ladder judges " + planned + ": " + std::to_string(n) +
           " acceptance metrics of the other deadrises are not judged here.";
  });
}

template <class T>
void append(std::vector<T>& to, std::vector<T> from) {
  to.insert(to.end(), std::make_move_iterator(from.begin()), std::make_move_iterator(from.end()));
}

}  // namespace

SuiteResults run_zhao_faltinsen_suite(const ZhaoFaltinsenOptions& opt) {
  const suites::WallClock clock;
  const Plan plan = plan_suite(opt);
  SuiteResults res;
  res.suite = plan.suite;
  res.title = fmt::format("Constant-velocity wedge entry against Zhao & Faltinsen (1993) ({}{})",
                          opt.variant, opt.fine_ladder ? ", fine ladder" : "");
  res.code_version = code_version();
  suites::MetricBook book(plan.metrics_file, opt.variant);

  ReferenceNotes refs;
  const std::optional<ReferenceTable> table = load_peak_table(plan, refs);
  std::vector<CaseResult> cases;
  // Preset by preset, so that a narrowed or interrupted run list has every deadrise of the
  // first preset before the next one. The references are looked up once per deadrise.
  std::vector<CaseResult> referenced;
  for (const ZhaoFaltinsenCase* c : plan.cases)
    referenced.push_back(case_with_references(*c, table, plan, refs));
  for (const SchemePreset* preset : plan.presets)
    for (const CaseResult& ref : referenced) {
      cases.push_back(ref);
      cases.back().preset = preset;
      run_case(cases.back(), plan, opt);
    }

  judge_cases(book, cases, opt.variant);
  res.verdicts = book.finish();
  add_case_figures(res, cases, opt.figure_dir);
  add_tables(res, cases);
  add_sweep_figures(res, cases, opt.threads);

  res.notes = {setup_note(cases, plan, opt.threads), method_note(cases)};
  append(res.notes, refs.missing);
  append(res.notes, reference_notes(cases, refs));
  append(res.notes, preset_notes(cases, res.verdicts));
  append(res.notes, failure_explanations(cases, res.verdicts));
  append(res.notes, odd_run_notes(cases));
  append(res.notes, skipped_note(book.skipped()));
  if (opt.narrowed)
    drop_metrics_not_run(res);
  else if (opt.fine_ladder)
    drop_metrics_of_cases_not_planned(res, plan, opt.variant);

  // What the suite cost: this call, plus the recorded wall time of every run it reused.
  res.wall_seconds = clock.seconds();
  for (const CaseResult& cr : cases)
    for (const RunMeasure& m : cr.runs)
      if (m.run.reused) res.wall_seconds += m.run.wall;
  return res;
}

}  // namespace slamsph::verification
