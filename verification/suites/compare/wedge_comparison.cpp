#include "verification/suites/compare/compare_parts.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "solver/run_file.hpp"
#include "solver/run_record.hpp"
#include "solver/scene.hpp"
#include "verification/metrics/norms.hpp"
#include "verification/metrics/verdict.hpp"
#include "verification/references/interpolation.hpp"
#include "verification/suites/zhao_faltinsen/cp_profile.hpp"
#include "verification/suites/zhao_faltinsen/figures.hpp"
#include "verification/suites/zhao_faltinsen/ladder.hpp"
#include "verification/suites/zhao_faltinsen/measure.hpp"
#include "verification/suites/zhao_faltinsen/notes.hpp"
#include "verification/suites/zhao_faltinsen/plan.hpp"
#include "verification/suites/zhao_faltinsen/runs.hpp"
#include "verification/suites/zhao_faltinsen/similarity_reference.hpp"
#include "verification/suites/zhao_faltinsen/tables.hpp"

namespace slamsph::verification::compare {

namespace {

using namespace zhao_faltinsen;

std::string g3(double v) { return format_significant(v, 3); }
std::string g4(double v) { return format_significant(v, 4); }

// One run file, read and checked.
struct InputRun {
  std::string path;
  Scene scene;
  CasePhysics phys;
  double reached = 0.0;  // the last recorded time after first contact [s]
  std::string status;
  std::vector<std::string> scheme_changes;  // what the scheme sets beyond its preset
};

// The [scheme] lines of a scene's resolved options.
std::vector<std::string> scheme_lines(const Scene& s) {
  std::vector<std::string> out;
  std::istringstream in(s.resolved_options());
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.front() == '[') inside = line == "[scheme]";
    else if (inside && !line.empty()) out.push_back(line);
  }
  return out;
}

// What a run's scheme sets beyond its preset ("riemann_limiter = 1e9"), in resolved-options order.
std::vector<std::string> scheme_changes(const Scene& s) {
  Scene base = s;
  base.scheme = scheme_preset(s.scheme.preset);
  const std::vector<std::string> mine = scheme_lines(s), theirs = scheme_lines(base);
  std::vector<std::string> out;
  for (const std::string& line : mine)
    if (std::find(theirs.begin(), theirs.end(), line) == theirs.end()) out.push_back(line);
  return out;
}

InputRun read_input_run(const std::string& path) {
  InputRun in;
  in.path = path;
  try {
    const RunRecord record(path);
    in.status = record.status();
    in.scene = record.scene();
    // The series' time runs from the keel's first contact, as the pooling window does.
    const std::vector<double> t = record.series("time");
    in.reached = t.empty() ? 0.0 : t.back();
  } catch (const std::exception& e) {
    throw std::invalid_argument(fmt::format("compare: {}", e.what()));
  }
  const std::string name = file_name(path);
  if (in.scene.wedge->motion.kind != MotionKind::ConstantVelocity)
    throw std::invalid_argument(fmt::format(
        "compare: {}: motion.kind = \"{}\"; the similarity solution it is compared with is that of "
        "entry at constant velocity (motion.kind = \"constant_velocity\")",
        name,
        in.scene.wedge->motion.kind == MotionKind::FreeFall ? "free_fall" : "constant_acceleration"));
  if (!(in.scene.wedge->motion.velocity > 0.0))
    throw std::invalid_argument(
        fmt::format("compare: {}: entry speed {} m/s; the similarity variables need V > 0", name,
                    in.scene.wedge->motion.velocity));
  in.phys = case_physics(in.scene);
  // Every number is a mean over t in [0.5, 1] T; a run that stops short of T has not sampled it.
  if (in.reached < kPoolEnd * in.phys.T * (1.0 - kWindowEndSlack))
    throw std::invalid_argument(fmt::format(
        "compare: {}: the run reaches t = {} s after first contact ({}); its similarity window "
        "ends at T = B tan(beta) / (pi V) = {} s, over whose second half every number is pooled: "
        "run it to run.end_time >= {} s (after first contact, as the series' time)",
        name, g4(in.reached), in.status, g4(in.phys.T), g4(in.phys.T)));
  in.scheme_changes = scheme_changes(in.scene);
  return in;
}

// One case: the same wedge, entry, tank, fluid and sensor reading; its presets are compared side
// by side, and the runs of one preset at different spacings form its ladder.
std::string case_key(const InputRun& r) {
  const Scene& s = r.scene;
  return fmt::format("{}|{}|{}|{}|{}|{}|{}", s.wedge->geometry.deadrise_deg,
                     s.wedge->motion.velocity, s.wedge->geometry.breadth, r.phys.c0, r.phys.H,
                     r.phys.tank_width, r.phys.reading);
}
// One ladder: one case under one scheme (a preset and whatever the run set beyond it).
std::string ladder_key(const InputRun& r) {
  std::string key = case_key(r) + "|" + to_string(r.scene.scheme.preset);
  for (const std::string& line : r.scheme_changes) key += "|" + line;
  return key;
}

std::string case_name(double deadrise_deg) {
  std::string s = fmt::format("deadrise_{:g}", deadrise_deg);
  std::replace(s.begin(), s.end(), '.', '_');
  return s;
}

// The pooled profile against a supplied curve, over zeta up to the compared window's end.
struct CurveRow {
  std::string curve, run;
  std::optional<CurveComparison> cmp;
  std::string failure;
  double curve_peak = 0.0, curve_peak_zeta = 0.0, run_peak = 0.0;
};

ProfilePeak curve_peak(const ReferenceCurve& c) {
  const FunctionSamples f = merge_duplicate_abscissae(c.x, c.y);
  ProfilePeak p{f.y.front(), f.x.front()};
  for (std::size_t i = 0; i < f.x.size(); ++i)
    if (f.x[i] <= kPeakZetaMax && f.y[i] > p.cp) p = {f.y[i], f.x[i]};
  return p;
}

Table curve_table(const std::vector<CurveRow>& rows) {
  Table t;
  t.title = "Against the supplied curves (pooled Cp(zeta) over the compared window)";
  t.header = {"curve",       "run",          "points used (zeta range)", "rel L1", "rel L2",
              "rel Linf (at zeta)", "curve's peak (zeta <= 0.6)", "Cp_max against it"};
  for (const CurveRow& r : rows) {
    if (!r.cmp) {
      t.rows.push_back({r.curve, r.run, "none: " + r.failure, "-", "-", "-", "-", "-"});
      continue;
    }
    const CurveComparison& c = *r.cmp;
    t.rows.push_back({r.curve, r.run,
                      fmt::format("{} ({} to {})", c.n_used, g3(c.overlap_min), g3(c.overlap_max)),
                      g3(c.rel_l1), g3(c.rel_l2),
                      fmt::format("{} ({})", g3(c.rel_linf), g3(c.x_at_linf)),
                      fmt::format("{} at {}", g4(r.curve_peak), g3(r.curve_peak_zeta)),
                      fmt::format("{:+.1f} %", 100.0 * (r.run_peak / r.curve_peak - 1.0))});
  }
  return t;
}

// What the similarity solution leaves out, in the numbers of each case: gravity, the tank's
// echoes and compressibility.
std::string physics_note(const CaseResult& cr) {
  const CasePhysics& p = cr.phys;
  std::string s = fmt::format(
      "{}: deadrise {} deg, V = {} m/s, breadth {} m, T = {} s, water {} m deep in a tank {} m "
      "wide, c0 = {} m/s ({} V; acoustic cap Cp <= 2 c0 / V = {}).",
      cr.c->name, cr.c->deadrise_deg, g3(p.V), g3(p.breadth), g4(p.T), g3(p.H), g3(p.tank_width),
      g3(p.c0), g3(p.c0 / p.V), g3(2.0 * p.c0 / p.V));
  if (p.gravity != 0.0) {
    // The similarity solution neglects gravity: V^2 / (g V t) = V / (g t) measures it at t = T.
    const double fr = p.V / (std::fabs(p.gravity) * p.T);
    s += fmt::format(
        " Gravity is on (g = {} m/s^2); the similarity solution neglects it: V / (g t) = {} at "
        "t = T{}.",
        g3(p.gravity), g3(fr),
        fr < 10.0 ? " (below 10: gravity is not negligible over the window, and the comparison "
                    "with the similarity solution carries its effect)"
                  : "");
  }
  if (p.first_echo > 0.0 && p.first_echo < p.T)
    s += fmt::format(
        " Without absorbing layers the first echo from the tank would reach the keel at {} s = "
        "{} T, inside the window; {}.",
        g3(p.first_echo), g3(p.first_echo / p.T),
        p.layer_width > 0.0
            ? fmt::format("the runs have layers {} m wide (strength {})", g3(p.layer_width),
                          g3(p.layer_strength))
            : "the runs have none, so the pooled numbers carry the echo");
  return s;
}

std::string relative(double v, double ref) {
  return std::isfinite(ref) && ref != 0.0 ? fmt::format(" ({:+.1f} %)", 100.0 * (v / ref - 1.0))
                                          : std::string();
}

std::string run_line(const CaseResult& cr, const RunMeasure& m) {
  std::string s = fmt::format("{} dx = {} (delta/dx {}): Cp_max {} at zeta {} (SE {})",
                              cr.label(), m.label, g3(m.delta_over_dx), g4(m.peak.cp),
                              g3(m.peak.zeta), g3(m.peak_spread.std_error));
  if (cr.own_curve())
    s += fmt::format(" against the similarity peak {} at {}{}", g4(*cr.ref_cp), g3(*cr.ref_zeta),
                     relative(m.peak.cp, *cr.ref_cp));
  const double f = cr.reference_force();
  s += fmt::format("; F/(rho V^3 t) pooled {}{}, pair force {}{}", g4(m.cf), relative(m.cf, f),
                   g4(m.cf_pair), relative(m.cf_pair, f));
  if (std::isfinite(f)) s += " against " + g4(f);
  if (m.cmp) s += "; rel L2 " + g3(m.cmp->rel_l2);
  return s;
}

std::string curve_line(const CurveRow& r) {
  if (!r.cmp) return fmt::format("{} against {}: not compared: {}", r.run, r.curve, r.failure);
  return fmt::format("{} against {}: rel L1 {}, L2 {}, Linf {} over zeta {} to {}; its peak {} at {}, "
                     "Cp_max{}",
                     r.run, r.curve, g3(r.cmp->rel_l1), g3(r.cmp->rel_l2), g3(r.cmp->rel_linf),
                     g3(r.cmp->overlap_min), g3(r.cmp->overlap_max), g4(r.curve_peak),
                     g3(r.curve_peak_zeta), relative(r.run_peak, r.curve_peak));
}

std::vector<ReferenceCurve> read_curves(const std::vector<std::string>& paths) {
  std::vector<ReferenceCurve> curves;
  for (const std::string& path : paths) {
    try {
      curves.push_back(read_reference_curve(path));
      curves.back().validate();
    } catch (const std::exception& e) {
      throw std::invalid_argument(fmt::format("compare: curve {}: {}", file_name(path), e.what()));
    }
  }
  return curves;
}

// The runs of each preset of each case, in the order met, coarse to fine.
std::vector<std::vector<InputRun>> ladders_of(const std::vector<std::string>& run_files) {
  std::vector<std::string> keys;
  std::map<std::string, std::vector<InputRun>> groups;
  for (const std::string& path : run_files) {
    InputRun in = read_input_run(path);
    const std::string key = ladder_key(in);
    if (!groups.count(key)) keys.push_back(key);
    groups[key].push_back(std::move(in));
  }
  std::vector<std::vector<InputRun>> out;
  for (const std::string& key : keys) {
    std::vector<InputRun> runs = std::move(groups[key]);
    std::stable_sort(runs.begin(), runs.end(), [](const InputRun& a, const InputRun& b) {
      return a.scene.dx > b.scene.dx;
    });
    for (std::size_t i = 1; i < runs.size(); ++i)
      if (runs[i].scene.dx == runs[i - 1].scene.dx)
        throw std::invalid_argument(fmt::format(
            "compare: {} and {} are runs of one case at one spacing (dx = {} m); a case's runs "
            "form a ladder in dx",
            file_name(runs[i - 1].path), file_name(runs[i].path), runs[i].scene.dx));
    out.push_back(std::move(runs));
  }
  return out;
}

// The cases and presets the CaseResults point to, and each case's references, made once.
struct CaseBook {
  std::deque<ZhaoFaltinsenCase> cases;
  std::deque<SchemePreset> presets;
  std::map<std::string, const ZhaoFaltinsenCase*> case_of;  // by case_key
  std::map<std::string, const SchemePreset*> preset_of;     // by name
  std::map<std::string, int> names, scheme_names;
  std::map<const ZhaoFaltinsenCase*, CaseResult> referenced;
  ReferenceNotes refs;
  std::vector<std::string> scheme_notes;  // one per scheme that departs from its preset
  Plan plan;  // no digitised curve is looked up: the supplied curves are compared instead

  CaseResult start(const InputRun& first) {
    const Scene& s = first.scene;
    const ZhaoFaltinsenCase*& c = case_of[case_key(first)];
    if (!c) {
      std::string name = case_name(s.wedge->geometry.deadrise_deg);
      if (const int k = names[name]++; k > 0) name += fmt::format("_case{}", k + 1);
      cases.push_back({name, s.wedge->geometry.deadrise_deg, "", "", std::nullopt});
      c = &cases.back();
    }
    // A scheme that departs from its preset gets a name of its own ("riemann_2") and a note.
    const std::vector<std::string>& changes = first.scheme_changes;
    const std::string base = to_string(s.scheme.preset);
    std::string key = base;
    for (const std::string& line : changes) key += "; " + line;
    const SchemePreset*& preset = preset_of[key];
    if (!preset) {
      std::string name = base;
      if (const int k = scheme_names[name]++; k > 0 || !changes.empty())
        name += "_" + std::to_string(k + 1);
      presets.push_back({name, changes});
      preset = &presets.back();
      if (!changes.empty()) {
        std::string set;
        for (const std::string& line : changes) set += (set.empty() ? "" : ", ") + line;
        scheme_notes.push_back(fmt::format(
            "Scheme {}: the {} preset with {} (from its run files' resolved options).", name,
            base, set));
      }
    }
    auto ref = referenced.find(c);
    if (ref == referenced.end())
      ref = referenced.emplace(c, case_with_references(*c, std::nullopt, plan, refs)).first;
    CaseResult cr = ref->second;
    cr.preset = preset;
    cr.phys = first.phys;
    return cr;
  }
};

// One run file measured as the Zhao-Faltinsen suite measures its runs.
RunMeasure measured(const CaseResult& cr, const InputRun& in, std::vector<std::string>& notes) {
  RunMeasure m;
  m.dx = in.scene.dx;
  m.delta_over_dx = jet_root_thickness(cr.phys.V, cr.phys.T, cr.phys.beta) / m.dx;
  m.label = mm_label(m.dx);
  m.run = recorded_run(in.path);
  // A run that stopped after T (a diagnosis, an interruption) is measured on what it holds.
  m.run.completed = true;
  // Made elsewhere and read as it is: the runs table then names the code version that made it.
  m.run.reused = true;
  if (in.status != "completed")
    notes.push_back(fmt::format(
        "{}: the run file says \"{}\" at t = {} s after first contact, past T = {} s: it is "
        "measured on the rows it holds.",
        file_name(in.path), in.status, g4(in.reached), g4(cr.phys.T)));
  try {
    measure_run(cr, m);
  } catch (const std::exception& e) {
    throw std::invalid_argument(
        fmt::format("compare: {}: nothing to measure: {}", file_name(in.path), e.what()));
  }
  return m;
}

// Every run's pooled profile against each supplied curve, and the curves in the Cp figures.
void compare_curves(const std::vector<ReferenceCurve>& curves,
                    const std::vector<std::string>& paths, const std::vector<CaseResult>& cases,
                    RunComparison& out) {
  std::vector<CurveRow> rows;
  for (std::size_t k = 0; k < curves.size(); ++k) {
    const ReferenceCurve& c = curves[k];
    const std::string label = file_name(paths[k]);
    const std::string prov = provenance_line(c);
    out.results.notes.push_back(fmt::format("Supplied curve `{}`: {}.", label,
                                            prov.empty() ? "no provenance lines" : prov));
    const ProfilePeak cp = curve_peak(c);
    for (const CaseResult& cr : cases) {
      for (Figure& f : out.results.figures)
        if (f.name == "cp_" + cr.c->name) f.series.push_back({label, c.x, c.y, "lines"});
      for (const RunMeasure& m : cr.runs) {
        CurveRow row{label, cr.label() + " dx = " + m.label, std::nullopt, "", cp.cp, cp.zeta,
                     m.peak.cp};
        try {
          row.cmp = profile_against_curve(m.pooled, c, cr.own_curve() ? cr.zeta_cut : 1e300);
        } catch (const std::exception& e) {
          row.failure = e.what();
        }
        out.lines.push_back(curve_line(row));
        rows.push_back(std::move(row));
      }
    }
  }
  if (!rows.empty()) out.results.tables.push_back(curve_table(rows));
}

std::vector<std::string> comparison_notes(const std::vector<CaseResult>& cases,
                                          const CaseBook& book) {
  const ReferenceNotes& refs = book.refs;
  std::vector<std::string> notes;
  for (std::size_t i = 0; i < cases.size(); ++i)
    if (std::none_of(cases.begin(), cases.begin() + static_cast<std::ptrdiff_t>(i),
                     [&](const CaseResult& o) { return o.c == cases[i].c; }))
      notes.push_back(physics_note(cases[i]));
  notes.push_back(method_note(cases));
  notes.insert(notes.end(), refs.missing.begin(), refs.missing.end());
  notes.push_back(
      "References: the in-house similarity solution of each deadrise "
      "(`verification/theory/similarity_solution.hpp`, coarse resolution; docs/similarity.md, "
      "reports/similarity.md), Wagner's outer solution and the MLM (Korobkin 2004, "
      "`verification/theory/wedge_theory.cpp`), and the supplied curves, whose provenance is what "
      "their files' comment lines say.");
  notes.insert(notes.end(), refs.provenance.begin(), refs.provenance.end());
  for (const std::string& n : odd_run_notes(cases)) notes.push_back(n);
  notes.insert(notes.end(), book.scheme_notes.begin(), book.scheme_notes.end());
  for (const CaseResult& cr : cases) {
    // Above about 40 deg the similarity pressure is largest at the keel and has no spray-root
    // peak: the pooled Cp_max then sets the largest bin anywhere against the keel's value.
    if (cr.own_curve() && *cr.ref_zeta < -0.9)
      notes.push_back(fmt::format(
          "{}: at {} deg the similarity pressure is largest at the keel (Cp {} at zeta {}), with "
          "no spray-root peak; Cp_max and its zeta set the largest pooled bin against that value. "
          "The force coefficients, the band means and the norms of Cp(zeta) are the comparison "
          "here.",
          cr.label(), cr.c->deadrise_deg, g4(*cr.ref_cp), g3(*cr.ref_zeta)));
    for (const RunMeasure& m : cr.runs) {
      // The suite's peak rule passes over bins seen in fewer than kMinPeakWindows sub-windows.
      const ProfilePeak& largest = m.largest_bin;
      if (largest.cp > m.peak.cp)
        notes.push_back(fmt::format(
            "{} dx = {}: the largest pooled bin at zeta <= {} (Cp {} at zeta {}) holds readings "
            "from {} of the {} sub-windows of 0.05 T, a passing transient rather than a part of "
            "the self-similar profile; the peak is the largest bin with readings in at least {} "
            "(Cp {} at zeta {}).",
            cr.label(), m.label, kPeakZetaMax, g4(largest.cp), g3(largest.zeta),
            m.largest_bin_windows,
            kSpreadWindows, kMinPeakWindows, g4(m.peak.cp), g3(m.peak.zeta)));
    }
  }
  // Cases of one deadrise share the similarity solution and its provenance line.
  std::vector<std::string> unique;
  for (std::string& n : notes)
    if (std::find(unique.begin(), unique.end(), n) == unique.end()) unique.push_back(std::move(n));
  return unique;
}

}  // namespace

void compare_wedge_runs(const std::vector<std::string>& run_files,
                        const std::vector<std::string>& curve_files, RunComparison& out) {
  const std::vector<ReferenceCurve> curves = read_curves(curve_files);
  const std::vector<std::vector<InputRun>> ladders = ladders_of(run_files);
  CaseBook book;
  std::vector<CaseResult> cases;
  std::vector<std::string> run_notes;
  for (const std::vector<InputRun>& runs : ladders) {
    CaseResult cr = book.start(runs.front());
    for (const InputRun& in : runs) {
      cr.runs.push_back(measured(cr, in, run_notes));
      out.lines.push_back(run_line(cr, cr.runs.back()));
    }
    cases.push_back(std::move(cr));
  }
  add_case_figures(out.results, cases, {});
  add_tables(out.results, cases);
  add_sweep_figures(out.results, cases, 0);
  std::vector<std::string> notes = comparison_notes(cases, book);
  notes.insert(notes.end(), run_notes.begin(), run_notes.end());
  out.results.notes.insert(out.results.notes.end(), notes.begin(), notes.end());
  compare_curves(curves, curve_files, cases, out);
}

}  // namespace slamsph::verification::compare
