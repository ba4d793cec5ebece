#include "verification/suites/zhao_faltinsen/similarity_reference.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>

#include "verification/metrics/verdict.hpp"
#include "verification/references/interpolation.hpp"

namespace slamsph::verification::zhao_faltinsen {

namespace {

std::string g4(double v) { return format_significant(v, 4); }

// One solve (or its failure) per deadrise for the life of the process.
struct CachedSolve {
  std::shared_ptr<const SimilaritySolution> solution;
  std::string failure;
};

// The tabulated peak of the case's row, when the table has one.
void tabulated_peak(const ZhaoFaltinsenCase& c, const std::optional<ReferenceTable>& table,
                    SimilarityCrossCheck& x) {
  if (!table || !c.table_deadrise) return;
  const auto& d = table->column("deadrise_deg");
  for (std::size_t i = 0; i < d.size(); ++i)
    if (std::fabs(d[i] - *c.table_deadrise) < 1e-9) {
      x.table_cp = table->column("Cp_max")[i];
      x.table_zeta = table->column("zeta_max")[i];
    }
}

// The digitised curve of the case's deadrise on the search path, when it names one.
void digitised_curve(const ZhaoFaltinsenCase& c, const Plan& plan, SimilarityCrossCheck& x,
                     ReferenceNotes& notes) {
  if (c.digitised_curve.empty()) return;
  const auto path = plan.refs.find(c.digitised_curve);
  if (!path) {
    x.digitised_missing = plan.refs.not_available_message(c.digitised_curve);
    notes.missing.push_back(fmt::format(
        "{}: {}; the cross-check against the digitised curve is left out, every check is still "
        "judged against the in-house similarity solution.",
        c.name, x.digitised_missing));
    return;
  }
  x.digitised = read_reference_curve(*path);
  notes.provenance.push_back(fmt::format("Digitised curve for {} deg (cross-check): `{}` ({}).",
                                         c.deadrise_deg, path->name(),
                                         provenance_line(*x.digitised)));
}

// The in-house solution as the case's judged reference.
void take_solution(const SimilaritySolution& s, double seconds, CaseResult& cr) {
  cr.curve = similarity_reference_curve(s);
  cr.ref_cp = s.cp_max;
  cr.ref_zeta = s.zeta_max;
  cr.ref_force = s.force_coefficient;
  cr.zeta_cut = jet_start(*cr.curve);
  cr.cross.residual = s.residual_norm;
  cr.cross.seconds = seconds;
  cr.cross.spray_root_zeta = s.spray_root_zeta;
  cr.cross.jet_tip_zeta = s.jet_tip_zeta;
  cr.cross.force_from_curve = force_coefficient_from_curve(s);
}

}  // namespace

SimilaritySolution cached_similarity_solution(double deadrise_deg) {
  static std::mutex mutex;
  static std::map<double, CachedSolve> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(deadrise_deg);
  if (it == cache.end()) {
    CachedSolve entry;
    try {
      entry.solution = std::make_shared<const SimilaritySolution>(
          solve_similarity(deadrise_deg, similarity_coarse_resolution()));
    } catch (const std::exception& e) {
      entry.failure = e.what();
    }
    it = cache.emplace(deadrise_deg, std::move(entry)).first;
  }
  if (!it->second.solution) throw std::runtime_error(it->second.failure);
  return *it->second.solution;
}

std::optional<ReferenceTable> load_peak_table(const Plan& plan, ReferenceNotes& notes) {
  const std::string file = "zhao_faltinsen_1993_similarity_peaks.csv";
  if (const auto path = plan.refs.find(file)) return read_reference_table(*path);
  notes.missing.push_back(plan.refs.not_available_message(file) +
                          " (a cross-check only: the peaks judged are the in-house solution's)");
  return std::nullopt;
}

CaseResult case_with_references(const ZhaoFaltinsenCase& c,
                                const std::optional<ReferenceTable>& table, const Plan& plan,
                                ReferenceNotes& notes, const SimilaritySolver& solve) {
  CaseResult cr;
  cr.c = &c;
  tabulated_peak(c, table, cr.cross);
  digitised_curve(c, plan, cr.cross, notes);
  const auto start = std::chrono::steady_clock::now();
  try {
    const SimilaritySolution s = solve ? solve(c.deadrise_deg) : cached_similarity_solution(c.deadrise_deg);
    take_solution(s, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
                  cr);
  } catch (const std::exception& e) {
    cr.curve_missing = fmt::format("the in-house similarity solution failed at {} deg: {}",
                                   c.deadrise_deg, e.what());
    notes.missing.push_back(fmt::format(
        "{}: {}; the checks against the similarity solution are skipped (no other reference is "
        "judged in its place), every other check runs.",
        c.name, cr.curve_missing));
    return cr;
  }
  notes.provenance.push_back(fmt::format(
      "Similarity reference for {} deg: the in-house solution (coarse resolution, residual {}): "
      "Cp_max {} at zeta {}, F/(rho V^3 t) {}.",
      c.deadrise_deg, format_significant(cr.cross.residual, 2), g4(*cr.ref_cp), g4(*cr.ref_zeta),
      g4(cr.ref_force)));
  return cr;
}

double reference_band_mean(const CaseResult& cr, const CpBand& band) {
  if (!cr.own_curve()) return std::numeric_limits<double>::quiet_NaN();
  const Interpolant ref(*cr.curve, InterpolationMethod::Steffen);
  // The curve sampled finely enough that the trapezoidal rule is exact to well below the
  // solution's own error (2000 panels over a band of at most 1 in zeta).
  CpProfile p;
  const int n = 2000;
  for (int i = 0; i <= n; ++i) {
    const double z = band.lo + (band.hi - band.lo) * i / n;
    if (const std::optional<double> v = ref(z)) {  // within the curve's range
      p.zeta.push_back(z);
      p.cp.push_back(*v);
    }
  }
  return band_mean(p, band.lo, band.hi);
}

}  // namespace slamsph::verification::zhao_faltinsen
