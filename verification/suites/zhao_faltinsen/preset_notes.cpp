// What limits each scheme preset, from the numbers of its ladders and its failed verdicts.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "verification/metrics/verdict.hpp"
#include "verification/suites/zhao_faltinsen/ladder_analysis.hpp"
#include "verification/suites/zhao_faltinsen/notes.hpp"

namespace slamsph::verification::zhao_faltinsen {

namespace {

std::string g3(double v) { return format_significant(v, 3); }
std::string g4(double v) { return format_significant(v, 4); }

// The failed metrics of the case and preset over its ladder, as words with their numbers.
std::string limits_of(const CaseResult& cr, const std::vector<Verdict>& verdicts) {
  std::string s;
  for (const Verdict& v : verdicts) {
    if (v.passed || v.case_name != cr.verdict_name()) continue;
    const std::string tail = v.metric.substr(v.metric.find('.', v.metric.find('.') + 1) + 1);
    std::string what = tail;
    if (tail == "finest.cp_max_error_beyond_2se")
      what = fmt::format("the peak height ({:+.1f} % beyond 2 SE, target 5 %)", 100.0 * v.value);
    else if (tail == "finest.zeta_max_error")
      what = fmt::format("the peak position ({:+.3f} in zeta from the similarity peak, target 0.05)",
                         v.value);
    else if (tail == "finest.force_rel_error")
      what = fmt::format("the force ({:+.1f} %, target 3 %)", 100.0 * v.value);
    else if (tail.size() > 6 && tail.compare(tail.size() - 6, 6, "_order") == 0)
      what = fmt::format("{} not converging (pair order {})", tail.substr(7, tail.size() - 13),
                         g3(v.value));
    else if (tail.find("_steps_against_trend") != std::string::npos)
      what = fmt::format("{} not monotone within 2 SE", tail.substr(7, tail.find("_steps") - 7));
    s += (s.empty() ? "" : "; ") + what;
  }
  return s;
}

// The pair orders whose coarse error lies within 2 standard errors of the reference: an order
// from an error the ringing can explain says how the noise changed, not that the scheme converges.
std::string orders_of_noise(const std::vector<QuantityLadder>& ladders) {
  std::string s;
  for (const QuantityLadder& q : ladders) {
    if (!q.pair || !std::isfinite(q.pair_order)) continue;
    const std::size_t c = *q.pair;
    const double error = std::fabs(q.f[c] - q.ref), band = kTrendStandardErrors * q.se[c];
    if (!(error < band)) continue;
    s += fmt::format("{}{} at dx = {}: error {:.1f} % within 2 SE = {:.1f} %", s.empty() ? "" : "; ",
                     q.key, format_significant(1000.0 * q.dx[c], 3) + "mm",
                     100.0 * error / std::fabs(q.ref), 100.0 * band / std::fabs(q.ref));
  }
  return s.empty() ? s
                   : "the coarse end of these pairs lies within the ringing, so their order "
                     "measures the noise rather than convergence: " + s;
}

std::string case_summary(const CaseResult& cr, const std::vector<Verdict>& verdicts) {
  if (!ladder_complete(cr)) return fmt::format("{} deg: a run failed", cr.c->deadrise_deg);
  const RunMeasure& m = cr.runs.back();
  std::string s = fmt::format("{} deg, finest step dx = {} (delta/dx {}, {} s): Cp_max {} at zeta {}",
                              cr.c->deadrise_deg, m.label, g3(m.delta_over_dx), g3(m.run.wall),
                              g4(m.peak.cp), g3(m.peak.zeta));
  if (cr.ref_cp)
    s += fmt::format(" ({:+.1f} % from {}, standard error {} = {:.1f} %)",
                     100.0 * (m.peak.cp / *cr.ref_cp - 1.0), g4(*cr.ref_cp),
                     g3(m.peak_spread.std_error), 100.0 * m.peak_spread.std_error / *cr.ref_cp);
  if (cr.own_curve())
    s += fmt::format(", force {:+.1f} %", 100.0 * (m.cf / cr.reference_force() - 1.0));
  std::string orders;
  const std::vector<QuantityLadder> ladders = quantity_ladders(cr);
  for (const QuantityLadder& q : ladders)
    if (q.pair && std::isfinite(q.pair_order))
      orders += fmt::format("{}{} {}", orders.empty() ? "" : ", ", q.key, g3(q.pair_order));
  if (!orders.empty()) s += "; pair orders of the errors: " + orders;
  const std::string noise = orders_of_noise(ladders);
  if (!noise.empty()) s += " (" + noise + ")";
  const std::string limits = limits_of(cr, verdicts);
  s += limits.empty() ? std::string("; every judged quantity meets its target")
                      : "; limited by " + limits;
  return s;
}

}  // namespace

std::vector<std::string> preset_notes(const std::vector<CaseResult>& cases,
                                      const std::vector<Verdict>& verdicts) {
  std::vector<std::string> out;
  std::vector<const SchemePreset*> seen;
  for (const CaseResult& first : cases) {
    if (!first.preset || std::find(seen.begin(), seen.end(), first.preset) != seen.end()) continue;
    seen.push_back(first.preset);
    std::string s = fmt::format("**What limits the {} preset.**", first.preset->name);
    for (const CaseResult& cr : cases)
      if (cr.preset == first.preset) s += " " + case_summary(cr, verdicts) + ".";
    if (first.preset->name == "thesis")
      s += " The thesis scheme is the reference the other presets are measured against; where "
           "it misses a target, the miss is its measured finding, and no tolerance was moved "
           "for it.";
    out.push_back(s);
  }
  return out;
}

}  // namespace slamsph::verification::zhao_faltinsen
