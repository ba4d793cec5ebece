#include "verification/suites/zhao_faltinsen/notes.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "verification/suites/zhao_faltinsen/face_contact.hpp"

namespace slamsph::verification::zhao_faltinsen {

namespace {

std::string g3(double v) { return format_significant(v, 3); }
std::string g4(double v) { return format_significant(v, 4); }

// One phrase for every case when they share it, else "phrase (30 deg); phrase (20 deg)".
std::string per_case(const std::vector<CaseResult>& cases,
                     const std::function<std::string(const CaseResult&)>& phrase) {
  bool same = true;
  for (const CaseResult& cr : cases) same = same && phrase(cr) == phrase(cases.front());
  if (same) return cases.empty() ? std::string("-") : phrase(cases.front()) + " (every case)";
  std::string s;
  for (const CaseResult& cr : cases)
    s += fmt::format("{}{} ({} deg)", s.empty() ? "" : "; ", phrase(cr), cr.c->deadrise_deg);
  return s;
}

// The kernel as the runs resolve it, its support and its one-sided weights on a flat face.
std::string kernel_phrase(const CaseResult& cr) {
  const KernelType k = cr.phys.kernel;
  const double r = cr.phys.h_over_dx, f = support_factor(k);
  return fmt::format(
      "{}, h = {} dx, support {}h = {} dx, one-sided Shepard weight on a flat face {} with the "
      "fluid's edge on the face, {} with it dx/2 away, {} at dx",
      to_string(k), g3(r), f, g3(f * r), g3(one_sided_weight(k, r, 0.0)),
      g3(one_sided_weight(k, r, 0.5)), g3(one_sided_weight(k, r, 1.0)));
}

// Where each similarity curve's compared window ends.
std::string compared_windows(const std::vector<CaseResult>& cases) {
  std::vector<std::string> parts;  // one per deadrise: its presets share the curve
  for (const CaseResult& cr : cases) {
    if (!cr.own_curve()) continue;
    std::string part = fmt::format("zeta <= {} at {} deg", g3(cr.zeta_cut), cr.c->deadrise_deg);
    if (std::find(parts.begin(), parts.end(), part) == parts.end()) parts.push_back(std::move(part));
  }
  std::string s;
  for (const std::string& part : parts) s += (s.empty() ? "" : ", ") + part;
  return s.empty() ? std::string("none (no similarity solution)") : s;
}

}  // namespace

std::string setup_note(const std::vector<CaseResult>& cases, const Plan& plan, int threads) {
  std::string dxl, presets, cl;
  for (const SchemePreset* p : plan.presets) presets += (presets.empty() ? "" : ", ") + p->name;
  for (const CaseResult& cr : cases) {
    if (cr.preset != plan.presets.front()) continue;  // one entry per deadrise
    std::string steps;
    for (const RunMeasure& m : cr.runs)
      steps += fmt::format("{}{} (delta/dx {})", steps.empty() ? "" : ", ", m.label,
                           g3(m.delta_over_dx));
    dxl += fmt::format("{}{} deg: {}", dxl.empty() ? "" : "; ", cr.c->deadrise_deg, steps);
    const CasePhysics& p = cr.phys;
    const std::string layers =
        p.layer_width > 0.0
            ? fmt::format("absorbing layers {} m wide (strength {}) along the walls and bottom",
                          g3(p.layer_width), g3(p.layer_strength))
            : std::string("no absorbing layers");
    cl += fmt::format(
        "{}{} deg (water {} m deep, c0 = {} m/s, acoustic cap Cp <= 2 c0/V = {}, T = {} s; the "
        "first echo from the tank would reach the keel at {} s = {} T without layers; {})",
        cl.empty() ? "" : "; ", cr.c->deadrise_deg, g3(p.H), p.c0, g3(2.0 * p.c0 / p.V), g4(p.T),
        g3(p.first_echo), g3(p.first_echo / p.T), layers);
  }
  const auto body = [](const CaseResult& cr) {
    const CasePhysics& p = cr.phys;
    return fmt::format(
        "breadth {} m, height {} m, driven at V = {} m/s into a tank {} m x {} m, {}",
        g3(p.breadth), g3(p.height), g3(p.V), g3(p.tank_width), g3(p.tank_height),
        p.gravity == 0.0 ? std::string("gravity off")
                         : fmt::format("gravity {} m/s^2", g3(p.gravity)));
  };
  return fmt::format(
      "The wedge of each case: {}; keel at the still surface at t = 0; cases from "
      "`verification/cases/zhao_faltinsen/`: {}; scheme presets: {}; spacings{}: {}; {} OpenMP "
      "threads. The similarity window T = B tan(beta) / (pi V) is the time when Wagner's wetted "
      "half-width reaches the knuckle; delta = V T tan(beta) / 4 is Wagner's jet-root thickness "
      "at T, and a step of the ladder is the same delta/dx at every deadrise.",
      per_case(cases, body), cl, presets,
      plan.ladder.empty() ? std::string(" (given explicitly)")
                          : fmt::format(" (the ladder delta/dx = {})", [&] {
                              std::string l;
                              for (double r : plan.ladder) l += (l.empty() ? "" : ", ") + g3(r);
                              return l;
                            }()),
      dxl, threads);
}

std::string method_note(const std::vector<CaseResult>& cases) {
  return fmt::format(
      "From sensors to Cp(zeta): the method, and why each rule is what it is, is in "
      "`verification/cases/zhao_faltinsen/README.md` (\"From sensor readings to Cp(ζ)\"). Its "
      "numbers here: readings judged: {}, the run files' other reading shown beside them, not "
      "judged; a reading is used where its Shepard weight is >= {}; pooled over t in [{}, {}] T "
      "in zeta bins of {} with at least {} readings; the peak is the largest bin at zeta <= {} "
      "with readings in at least {} of the ringing sub-windows (so that its standard error is "
      "measured); "
      "compared window: {} (where the similarity curve, past its peak, falls below {} % of the "
      "peak); force: the first bin held down to the keel; ringing: {} sub-windows of {} T; "
      "collapse: t = {}, {}, {} T on {} points up to the pooled peak; contact weight over zeta "
      "in [{}, {}]; first-contact spike over t <= {} T. Kernel: {}.",
      per_case(cases, [](const CaseResult& cr) { return cr.phys.reading; }), kMinSensorWeight,
      kPoolStart, kPoolEnd, kZetaBinWidth, kMinBinCount, kPeakZetaMax, kMinPeakWindows,
      compared_windows(cases),
      100.0 * kJetFraction, kSpreadWindows, (kPoolEnd - kPoolStart) / kSpreadWindows,
      kCollapseTimes[0], kCollapseTimes[1], kCollapseTimes[2], kCollapsePoints, kContactZetaLo,
      kContactZetaHi, kSpikeEnd, per_case(cases, kernel_phrase));
}

std::vector<std::string> reference_notes(const std::vector<CaseResult>& cases,
                                         const ReferenceNotes& refs) {
  std::vector<std::string> out = {
      "References: the similarity solution judged at every deadrise is computed in-house "
      "(`verification/theory/similarity_solution.hpp`, coarse resolution, solved once per "
      "deadrise; docs/similarity.md, reports/similarity.md): its Cp(zeta), peak and force "
      "coefficient, and the band means derived from them. Cross-checks, reported beside it and "
      "not judged: the peak table `reference_data/zhao_faltinsen_1993_similarity_peaks.csv` "
      "(Zhao & Faltinsen 1993, J. Fluid Mech. 246, as tabulated by Iafrati 2013, Table 1) and "
      "the digitised Cp(zeta) curves found on the reference search path (not carried by the "
      "project); the table \"Similarity reference\" gives each with its difference. Wagner's "
      "outer solution and the MLM (Korobkin 2004) computed by "
      "`verification/theory/wedge_theory.cpp`."};
  out.insert(out.end(), refs.provenance.begin(), refs.provenance.end());
  bool any_reused = false;
  for (const CaseResult& cr : cases)
    for (const RunMeasure& m : cr.runs) any_reused = any_reused || m.run.reused;
  if (any_reused)
    out.push_back(
        "Some runs were reused from earlier run files with the same resolved "
        "options (the runs table names their code version); their wall times are "
        "those recorded in the files, and the suite's wall time includes them.");
  return out;
}

std::vector<std::string> skipped_note(const std::vector<std::string>& skipped) {
  if (skipped.empty()) return {};
  std::string s = "Skipped for a missing reference (not verdicts, not failures):";
  for (const std::string& k : skipped) s += "\n- `" + k + "`";
  return {s};
}

}  // namespace slamsph::verification::zhao_faltinsen
