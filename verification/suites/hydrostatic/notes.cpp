#include <fmt/format.h>

#include "verification/suites/hydrostatic/figures.hpp"

namespace slamsph::verification::hydrostatic {

namespace {

// The set-up in numbers; the method is the case README's.
std::string setup_note(const SuiteView& v) {
  const ResolutionRun& first = v.runs.front();
  const double T = v.end_time(), ts = v.plan.settle_time, period = v.acoustic_period();
  std::string ns, probes;
  for (const ResolutionRun& r : v.runs)
    ns += (ns.empty() ? "" : ", ") + fmt::format("{} ({} mm)", r.n, g3(1000 * r.dx));
  for (const Probe& p : v.probes)
    probes += (probes.empty() ? "" : ", ") +
              fmt::format("{} at ({}, {}) m, d = {} m", p.name, g3(p.x), g3(p.y), g3(first.H - p.y));
  return fmt::format(
      "Case `{}`: tank {} m wide, H = {} m, T = {} s, H/dx = {}; c0 = {} m/s, h = {} dx, acoustic "
      "period 4 H / c0 = {} s. Samples every {} s; averaging window t in [{}, {}] s ({:.1f} to "
      "{:.1f} acoustic periods); KE growth: [{}, {}] s over [{}, {}] s. Probes: {}. The method is "
      "in verification/cases/hydrostatic/README.md.",
      v.plan.case_file, g3(first.width), g3(first.H), T, ns, g3(first.c0), g3(first.h / first.dx),
      g3(period), v.plan.sample_interval, ts, T, ts / period, T / period, 0.75 * T, T, 0.5 * T,
      0.75 * T, probes);
}

}  // namespace

std::vector<std::string> notes(const SuiteView& v, const std::vector<Verdict>& verdicts) {
  std::vector<std::string> out = {setup_note(v)};
  for (const ProbeOrder& o : v.orders)
    if (!o.why_not_fitted.empty())
      out.push_back(fmt::format("The order at {} could not be fitted: {}", o.probe, o.why_not_fitted));
  for (const ResolutionRun& r : v.runs)
    if (!r.completed)
      out.push_back(fmt::format("**{} stopped early** at t = {:.4f} s: {}. Its values are NaN "
                                "and its verdicts fail.",
                                run_name(r), r.reached, r.diagnosis));
  std::string failed;
  for (const Verdict& verdict : verdicts)
    if (!verdict.passed) failed += (failed.empty() ? "" : ", ") + verdict.metric;
  if (!failed.empty())
    out.push_back(fmt::format(
        "Failed verdicts: {}. Where the thesis scheme misses a bound the bound is kept; what the "
        "scheme reaches and why is in the tables below and in the README (section \"What the "
        "thesis scheme reaches\"): the number-density table shows the column compacting at the "
        "bottom and thinning at the top while the diagnostic fluid mass grows.",
        failed));
  return out;
}

}  // namespace slamsph::verification::hydrostatic
