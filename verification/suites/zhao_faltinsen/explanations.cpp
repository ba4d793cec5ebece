// The numbers behind a failed verdict or an odd run of the Zhao-Faltinsen suite, as notes.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "solver/run.hpp"
#include "verification/suites/zhao_faltinsen/cp_profile.hpp"
#include "verification/suites/zhao_faltinsen/face_contact.hpp"
#include "verification/suites/zhao_faltinsen/judge.hpp"
#include "verification/suites/zhao_faltinsen/notes.hpp"
#include "verification/theory/wedge_theory.hpp"

namespace slamsph::verification::zhao_faltinsen {

namespace {

std::string g3(double v) { return format_significant(v, 3); }
std::string g4(double v) { return format_significant(v, 4); }

// The pooled peak against the similarity peak, and how well the ringing lets it be known.
std::string explain_peak(const CaseResult& cr, const RunMeasure& m) {
  if (!cr.ref_cp) return "";
  const double ref = *cr.ref_cp;
  std::string s = fmt::format(
      " Pooled Cp_max {} is {:+.1f} % from the similarity peak {}, at zeta {} against {}{}.",
      g4(m.peak.cp), 100.0 * (m.peak.cp / ref - 1.0), g4(ref), g3(m.peak.zeta), g4(*cr.ref_zeta),
      m.cmp ? fmt::format("; relative L2 of Cp(zeta) {}", g3(m.cmp->rel_l2)) : std::string());
  const BinSpread& b = m.peak_spread;
  if (std::isfinite(b.std_error) && b.std_error > 0.0)
    s += fmt::format(
        " How well the pooled peak is known: read over {} sub-windows of {} T the peak bin "
        "ranges {} to {} (acoustic ringing); the standard error of the pooled mean is {} "
        "({:.1f} % of the similarity peak), so the deviation is {:.1f} standard errors.",
        b.count, (kPoolEnd - kPoolStart) / kSpreadWindows, g3(b.min), g3(b.max), g3(b.std_error),
        100.0 * b.std_error / ref, std::fabs(m.peak.cp - ref) / b.std_error);
  return s;
}

std::string explain_sound_speed(const CaseResult& cr, const RunMeasure& m) {
  const double margin = sound_speed_margin(cr.phys.c0, m.run.largest_speed);
  if (!(margin < kSoundSpeedOverFlowSpeed)) return "";
  return fmt::format(
      " Speed of sound: c0 = {} m/s is {} times the fastest fluid particle ({} m/s, in the "
      "jet); the thesis asks for at least {} (after (3.33)). What meeting it does (with "
      "deeper water as well) is in the case README, verification/cases/zhao_faltinsen.",
      g3(cr.phys.c0), g3(margin), g3(m.run.largest_speed), kSoundSpeedOverFlowSpeed);
}

// The kernel's support along the face against the width of the similarity peak.
std::string explain_kernel_width(const CaseResult& cr, const RunMeasure& m) {
  const CasePhysics& ph = cr.phys;
  const double t_mid = 0.5 * (kPoolStart + kPoolEnd) * ph.T;
  const double h = ph.h_over_dx * m.dx;
  const double f = support_factor(ph.kernel);
  const double kernel_dzeta = f * h * std::sin(ph.beta) / (ph.V * t_mid);
  const std::string width = cr.own_curve() ? g3(peak_fall_width(*cr.curve)) : std::string("-");
  const double cap = 2.0 * ph.c0 / ph.V;
  return fmt::format(
      " Peak and profile: the kernel support {}h = {} m along the face spans delta zeta = "
      "{}h sin(beta) / (V t) = {} at the middle of the pooling window, against a similarity "
      "peak that falls to half its height within delta zeta = {} past it: the kernel averages "
      "the peak with the lower pressures around it along the face, and the jet root holds "
      "fewer particles than the support. (The acoustic cap 2 c0 / V = {} is {:.1f} x "
      "the peak: not the limit.)",
      f, g3(f * h), f, g3(kernel_dzeta), width, g3(cap), cap / cr.peak_scale());
}

// The keel sensor's drift through the window and the finite depth as its suspect.
std::string explain_self_similarity(const CaseResult& cr, const RunMeasure& m) {
  const CasePhysics& ph = cr.phys;
  std::string keel;
  const bool rises = m.at_times.size() >= 2 && !m.at_times.front().cp.empty() &&
                     !m.at_times.back().cp.empty() &&
                     m.at_times.back().cp.front() > 1.05 * m.at_times.front().cp.front();
  for (std::size_t j = 0; j < m.at_times.size(); ++j)
    keel += fmt::format("{}{} at {} T", j ? ", " : "",
                        m.at_times[j].cp.empty() ? std::string("-") : g3(m.at_times[j].cp.front()),
                        kCollapseTimes[j]);
  // Image of the wetted plate's far-field dipole in the tank bottom: extra pressure on the body
  // rho V c dc/dt / (2 H), i.e. delta Cp = c dc/dt / (H V^2) = pi^2 V t / (4 tan^2 b H).
  const auto depth_dcp = [&](double frac) {
    return pi * pi * ph.V * frac * ph.T / (4.0 * std::tan(ph.beta) * std::tan(ph.beta) * ph.H);
  };
  return fmt::format(
      " Self-similarity: the keel sensor reads Cp {} (the similarity solution is constant in "
      "time){}. A suspect is the finite depth H = {} m of the tank, which the similarity "
      "solution takes as infinite: the image of the wetted plate's far-field dipole in the bottom "
      "adds about delta Cp = pi^2 V t / (4 tan^2(beta) H) to the face, {} at 0.5 T and {} at T "
      "(it grows as t, so it breaks the similarity), and with c0 = {} m/s it reaches the body "
      "only after the acoustic round trip 2 H / c0 = {} T.",
      keel, rises ? ": the pressures rise through the window" : "", g3(ph.H), g3(depth_dcp(0.5)),
      g3(depth_dcp(1.0)), g3(ph.c0), g3(2.0 * ph.H / ph.c0 / ph.T));
}

// Where the pooled force differs from the body's: the readings past the compared window (the
// jet root and the jet), where the similarity solution carries almost none of its force.
std::string explain_force(const CaseResult& cr, const RunMeasure& m) {
  if (!cr.own_curve() || m.pooled.zeta.empty()) return "";
  const double ref = cr.reference_force(), beta = cr.phys.beta, cut = cr.zeta_cut;
  const double cf_cut = force_coefficient(m.pooled.zeta, m.pooled.cp, beta, cut);
  const double ref_curve = force_coefficient(cr.curve->x, cr.curve->y, beta);
  const double ref_cut = force_coefficient(cr.curve->x, cr.curve->y, beta, cut);
  return fmt::format(
      " Force: the pooled profile gives F/(rho V^3 t) = {} ({:+.1f} % from the similarity "
      "solution's {}), the body's pair force {} ({:+.1f} %). The pooled readings past the "
      "compared window (zeta > {}, the jet root and the jet) carry {} of it ({:.1f} %), where "
      "the similarity solution carries {}: up to zeta {} the pooled force is {} against {} "
      "({:+.1f} %). A Shepard reading divides by the fluid's weight, so a face point beside the "
      "thin jet reads the pressure of the few particles in reach at full weight, where the "
      "pair force counts only the fluid that is there.",
      g4(m.cf), 100.0 * (m.cf / ref - 1.0), g4(ref), g4(m.cf_pair), 100.0 * (m.cf_pair / ref - 1.0),
      g3(cut), g3(m.cf - cf_cut), 100.0 * (m.cf - cf_cut) / m.cf, g3(ref_curve - ref_cut), g3(cut),
      g4(cf_cut), g4(ref_cut), 100.0 * (cf_cut / ref_cut - 1.0));
}

// The last part of each failed metric name of the run ("cp_max", ...).
std::vector<std::string> failed_of_run(const CaseResult& cr, const RunMeasure& m,
                                       const std::vector<Verdict>& verdicts) {
  // The ladder's verdicts belong to its finest run.
  const bool finest = !cr.runs.empty() && &m == &cr.runs.back();
  std::vector<std::string> failed;
  for (const Verdict& v : verdicts)
    if (!v.passed && (v.case_name == run_case_name(cr, m) ||
                      (finest && v.case_name == cr.verdict_name())))
      failed.push_back(v.metric.substr(v.metric.rfind('.') + 1));
  return failed;
}

std::string explain_run(const CaseResult& cr, const RunMeasure& m,
                        const std::vector<std::string>& failed) {
  // A metric of the run ("cp_max") or of its ladder ("cp_max_error_beyond_2se").
  const auto has = [&](const char* what) {
    return std::find_if(failed.begin(), failed.end(), [&](const std::string& f) {
             return f.compare(0, std::string(what).size(), what) == 0;
           }) != failed.end();
  };
  std::string list;
  for (const std::string& f : failed) list += (list.empty() ? "" : ", ") + f;
  std::string text =
      fmt::format("**{} at dx = {}: verdicts fail ({}).**", cr.label(), m.label, list);
  text += explain_peak(cr, m);
  text += explain_sound_speed(cr, m);
  if (has("cp_max") || has("zeta_max") || has("cp_l2_rel")) text += explain_kernel_width(cr, m);
  if (has("collapse_spread") || has("cp_max") || has("cp_l2_rel"))
    text += explain_self_similarity(cr, m);
  if (has("force_")) text += explain_force(cr, m);
  return text;
}

std::string off_face_note(const CaseResult& cr, const RunMeasure& m) {
  const KernelType k = cr.phys.kernel;
  const double r = cr.phys.h_over_dx;
  const double g = gap_for_weight(k, r, m.contact);
  return fmt::format(
      "**{} at dx = {}: the fluid is off the wedge face.** The mean Shepard weight of the "
      "lower-face readings (zeta in [{}, {}], t in [{}, {}] T) is {}; a face in contact with the "
      "fluid gives {} ({} with the fluid's edge dx/2 away, {} at 1 dx; {} kernel, h = {} dx), so "
      "the fluid's edge sits about {:.1f} dx = {:.0f} mm off the face. The face sensors then read "
      "the pressure of a fluid layer that does not touch the body, and the suite's Cp(zeta) and "
      "force from them are not the body's. This is a solver (boundary) defect, not a tolerance "
      "question: look at the pressure of the body particles on the face.",
      cr.label(), m.label, kContactZetaLo, kContactZetaHi, kPoolStart, kPoolEnd, g3(m.contact),
      g3(one_sided_weight(k, r, 0.0)), g3(one_sided_weight(k, r, 0.5)),
      g3(one_sided_weight(k, r, 1.0)), to_string(k), g3(r), g, g * m.dx * 1000.0);
}

std::string peak_far_note(const CaseResult& cr, const RunMeasure& m) {
  const bool in_jet = cr.own_curve() && m.peak.zeta > cr.zeta_cut;
  return fmt::format(
      "{} at dx = {}: the pooled peak (Cp {}) lies at zeta {}, {:+.3f} from the similarity peak "
      "at {}{}. Its Cp_max is the largest pressure of the profile wherever it is, so a verdict "
      "on Cp_max alone can pass with the peak in the wrong place; the zeta_max verdict (finest "
      "step, zeta_max_error) and the profile figure show it.",
      cr.label(), m.label, g4(m.peak.cp), g3(m.peak.zeta), m.peak.zeta - *cr.ref_zeta,
      g4(*cr.ref_zeta),
      in_jet ? fmt::format(", beyond the compared window (zeta <= {}): in the jet region of the "
                           "similarity solution, where its Cp is near zero and the particle "
                           "jet is a few particles thick at most",
                           g3(cr.zeta_cut))
             : "");
}

}  // namespace

std::vector<std::string> failure_explanations(const std::vector<CaseResult>& cases,
                                              const std::vector<Verdict>& verdicts) {
  std::vector<std::string> out;
  for (const CaseResult& cr : cases)
    for (const RunMeasure& m : cr.runs) {
      if (!m.run.completed) continue;
      const std::vector<std::string> failed = failed_of_run(cr, m, verdicts);
      if (!failed.empty()) out.push_back(explain_run(cr, m, failed));
    }
  return out;
}

std::vector<std::string> odd_run_notes(const std::vector<CaseResult>& cases) {
  std::vector<std::string> out;
  for (const CaseResult& cr : cases)
    for (const RunMeasure& m : cr.runs)
      if (m.run.completed && m.contact < 0.30) out.push_back(off_face_note(cr, m));
  for (const CaseResult& cr : cases) {
    if (!cr.ref_zeta) continue;
    for (const RunMeasure& m : cr.runs)
      if (m.run.completed && !(std::fabs(m.peak.zeta - *cr.ref_zeta) <= 0.1))
        out.push_back(peak_far_note(cr, m));
  }
  return out;
}

}  // namespace slamsph::verification::zhao_faltinsen
