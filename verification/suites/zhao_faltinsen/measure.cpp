#include "verification/suites/zhao_faltinsen/measure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/scene_physics.hpp"
#include "verification/metrics/norms.hpp"
#include "verification/references/interpolation.hpp"
#include "verification/theory/wedge_theory.hpp"

namespace slamsph::verification::zhao_faltinsen {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Relative L2 of the pooled profile over zeta in [-1, 0] against the MLM of the deadrise.
double lower_face_against_mlm(const CpProfile& pooled, double beta) {
  std::vector<double> e, r;
  for (std::size_t i = 0; i < pooled.zeta.size(); ++i)
    if (pooled.zeta[i] <= 0.0) {
      const double ref = mlm_cp(beta, std::max(-1.0, pooled.zeta[i]));
      e.push_back(pooled.cp[i] - ref);
      r.push_back(ref);
    }
  return r.empty() ? nan : norms_of(e).l2 / norms_of(r).l2;
}

// The pooled profile against the case's similarity curve.
CurveComparison against_curve(const CaseResult& cr, const CpProfile& pooled) {
  return profile_against_curve(pooled, *cr.curve, cr.zeta_cut);
}

// The pooled profile, its peak, the peak's spread over sub-windows, the contact and the force.
void measure_pooled(const CaseResult& cr, const WedgeSensorData& d, RunMeasure& m) {
  const double T = cr.phys.T;
  const std::vector<CpSample> s = similarity_samples(d, kPoolStart * T, kPoolEnd * T);
  m.pooled_samples = s.size();
  m.contact = mean_face_weight(d, kPoolStart * T, kPoolEnd * T, kContactZetaLo, kContactZetaHi);
  m.pooled = bin_by_zeta(s, -1.0, 2.0);
  if (m.pooled.cp.empty()) throw std::runtime_error(m.run.run_file + ": no usable sensor reading");
  m.largest_bin = profile_peak(m.pooled, kPeakZetaMax);
  m.largest_bin_windows =
      bin_spread_over_time(s, m.largest_bin.zeta, kPoolStart * T, kPoolEnd * T, kSpreadWindows).count;
  m.peak = pooled_peak(m.pooled, s, kPoolStart * T, kPoolEnd * T);
  m.peak_spread =
      bin_spread_over_time(s, m.peak.zeta, kPoolStart * T, kPoolEnd * T, kSpreadWindows);
  const double beta = cr.phys.beta;
  m.cf = force_coefficient(m.pooled.zeta, m.pooled.cp, beta);
  m.cf_spread =
      functional_spread_over_time(s, kPoolStart * T, kPoolEnd * T, kSpreadWindows,
                                  [&](const CpProfile& p) { return force_coefficient(p.zeta, p.cp, beta); });
  for (std::size_t b = 0; b < kBandCount; ++b) {
    const CpBand band = kBands[b];
    m.band[b] = band_mean(m.pooled, band.lo, band.hi);
    m.band_spread[b] =
        functional_spread_over_time(s, kPoolStart * T, kPoolEnd * T, kSpreadWindows,
                                    [&](const CpProfile& p) { return band_mean(p, band.lo, band.hi); });
  }
  m.mlm_lower = lower_face_against_mlm(m.pooled, cr.phys.beta);
  if (cr.own_curve()) m.cmp = against_curve(cr, m.pooled);
}

// Force coefficients against time (sensors and pair forces) and their means over the window.
void measure_force_series(const CaseResult& cr, const WedgeSensorData& d, RunMeasure& m) {
  const CasePhysics& ph = cr.phys;
  double sum_p = 0.0, sum_s = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < d.time.size(); ++i) {
    const double t = d.time[i];
    if (t < kSpikeEnd * ph.T) continue;
    const CpProfile p = profile_at(d, t);
    const double cs = force_coefficient(p.zeta, p.cp, ph.beta);
    const double cpair = d.force_y[i] / (ph.rho0 * ph.V * ph.V * ph.V * t);
    m.cf_t.push_back(t / ph.T);
    m.cf_sensor_t.push_back(cs);
    m.cf_pair_t.push_back(cpair);
    if (t >= kPoolStart * ph.T && t <= kPoolEnd * ph.T) {
      sum_p += cpair;
      sum_s += cs;
      ++n;
    }
  }
  m.cf_pair = n ? sum_p / n : nan;
  // cf_t is t / T: the window in units of T.
  m.cf_pair_spread = series_spread_over_time(m.cf_t, m.cf_pair_t, kPoolStart, kPoolEnd, kSpreadWindows);
  m.cf_sensor = n ? sum_s / n : nan;
}

// The other reading of the same run, for the report (not judged).
void measure_other_reading(const CaseResult& cr, const WedgeSensorData& d, RunMeasure& m) {
  m.pooled_other.reset();
  m.cmp_other.reset();
  m.other_name = d.other_name;
  if (d.other.empty()) return;
  WedgeSensorData ds = d;
  ds.pressure = d.other;
  const double T = cr.phys.T;
  const std::vector<CpSample> s = similarity_samples(ds, kPoolStart * T, kPoolEnd * T);
  m.pooled_other = bin_by_zeta(s, -1.0, 2.0);
  if (m.pooled_other->cp.empty()) {
    m.pooled_other.reset();
    return;
  }
  try {
    m.peak_other = pooled_peak(*m.pooled_other, s, kPoolStart * T, kPoolEnd * T);
  } catch (const std::invalid_argument&) {
    // The other reading is shown, not judged: without a peak of its own it shows none.
    m.peak_other = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  }
  if (cr.own_curve()) m.cmp_other = against_curve(cr, *m.pooled_other);
  m.mlm_lower_other = lower_face_against_mlm(*m.pooled_other, cr.phys.beta);
}

// Collapse: instantaneous profiles at fractions of T, from the keel to the pooled peak.
void measure_collapse(const CaseResult& cr, const WedgeSensorData& d, RunMeasure& m) {
  m.at_times.clear();
  for (double f : kCollapseTimes) m.at_times.push_back(profile_at(d, f * cr.phys.T));
  m.collapse_hi = m.peak.zeta;
  m.collapse = collapse_spread(m.at_times, m.collapse_hi);
}

// The first-contact spike: the largest used reading over t <= kSpikeEnd T.
void measure_spike(const CaseResult& cr, const WedgeSensorData& d, RunMeasure& m) {
  m.spike_cp = 0.0;
  m.spike_t = 0.0;
  for (std::size_t i = 0; i < d.time.size(); ++i) {
    if (d.time[i] <= 0.0 || d.time[i] > kSpikeEnd * cr.phys.T) continue;
    for (std::size_t k = 0; k < d.arc.size(); ++k)
      if (usable(d, k, i, kMinSensorWeight)) {
        const double cp = cp_of(d, d.pressure[k][i]);
        if (cp > m.spike_cp) {
          m.spike_cp = cp;
          m.spike_t = d.time[i];
        }
      }
  }
}

// The index of the largest value of a merged reference curve.
std::size_t peak_index(const FunctionSamples& f) {
  std::size_t ip = 0;
  for (std::size_t i = 1; i < f.y.size(); ++i)
    if (f.y[i] > f.y[ip]) ip = i;
  return ip;
}

}  // namespace

CurveComparison profile_against_curve(const CpProfile& pooled, const ReferenceCurve& curve,
                                      double zeta_cut) {
  std::vector<double> z, c;
  for (std::size_t i = 0; i < pooled.zeta.size(); ++i)
    if (pooled.zeta[i] <= zeta_cut) {
      z.push_back(pooled.zeta[i]);
      c.push_back(pooled.cp[i]);
    }
  const Interpolant ref(curve, InterpolationMethod::Steffen);
  return compare_to_reference(z, c, ref);
}

CasePhysics case_physics(const Scene& s) {
  const DerivedQuantities d = resolve(s);
  CasePhysics p;
  p.beta = degrees(s.wedge->geometry.deadrise_deg);
  p.V = s.wedge->motion.velocity;
  p.rho0 = s.fluid.rho0;
  p.c0 = d.sound_speed;
  p.T = s.wedge->geometry.breadth * std::tan(degrees(s.wedge->geometry.deadrise_deg)) / (pi * s.wedge->motion.velocity);
  p.keel_x = d.keel_x;
  p.H = s.tank.water_depth;
  p.breadth = s.wedge->geometry.breadth;
  p.height = s.wedge->geometry.height;
  p.tank_width = s.tank.width;
  p.tank_height = s.tank.height;
  p.gravity = s.gravity;
  p.kernel = s.scheme.kernel;
  p.h_over_dx = d.h_over_dx;
  p.first_echo = d.first_echo_time;
  p.layer_width = s.tank.absorbing_layer_width;
  p.layer_strength = s.tank.absorbing_layer_strength;
  const SensorReading reading = s.wedge->sensors.reading;
  p.reading = reading == SensorReading::Shepard ? "Shepard"
              : reading == SensorReading::Linear ? "linear" : "wall fit";
  return p;
}

double CaseResult::peak_scale() const { return ref_cp ? *ref_cp : mlm_peak(phys.beta).cp; }

double CaseResult::reference_force() const {
  return own_curve() ? ref_force : nan;
}

double jet_start(const ReferenceCurve& curve) {
  const FunctionSamples f = merge_duplicate_abscissae(curve.x, curve.y);
  const std::size_t ip = peak_index(f);
  for (std::size_t i = ip; i < f.y.size(); ++i)
    if (f.y[i] < kJetFraction * f.y[ip]) return f.x[i];
  return f.x.back();
}

double peak_fall_width(const ReferenceCurve& curve) {
  const FunctionSamples f = merge_duplicate_abscissae(curve.x, curve.y);
  const std::size_t ip = peak_index(f);
  std::size_t hi = ip;
  while (hi + 1 < f.y.size() && f.y[hi] > 0.5 * f.y[ip]) ++hi;
  return f.x[hi] - f.x[ip];
}

void measure_run(const CaseResult& cr, RunMeasure& m) {
  const CasePhysics& ph = cr.phys;
  const WedgeSensorData d = read_wedge_sensor_data(m.run.run_file, ph.beta, ph.V, ph.rho0);
  measure_pooled(cr, d, m);
  measure_force_series(cr, d, m);
  measure_other_reading(cr, d, m);
  measure_collapse(cr, d, m);
  measure_spike(cr, d, m);
}

SweepErrors sweep_errors(const CaseResult& cr) {
  SweepErrors e;
  const double cf_ref = cr.reference_force();
  const double ref_peak = cr.ref_cp ? *cr.ref_cp : nan;
  for (const RunMeasure& m : cr.runs) {
    if (!m.run.completed) continue;
    e.dx.push_back(m.dx);
    e.delta_over_dx.push_back(m.delta_over_dx);
    e.cp_max.push_back(m.peak.cp);
    e.cf.push_back(m.cf);
    e.wall.push_back(m.run.wall);
    e.e_cp.push_back(std::fabs(m.peak.cp / ref_peak - 1.0));
    e.e_l2.push_back(m.cmp ? m.cmp->rel_l2 : nan);
    e.e_cf.push_back(std::fabs(m.cf / cf_ref - 1.0));
  }
  return e;
}

}  // namespace slamsph::verification::zhao_faltinsen
