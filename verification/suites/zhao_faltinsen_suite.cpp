#include "verification/suites/zhao_faltinsen_suite.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <ostream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/run.hpp"
#include "solver/run_file.hpp"
#include "solver/scene.hpp"
#include "solver/version.hpp"
#include "verification/metrics/metric_book.hpp"
#include "verification/metrics/convergence.hpp"
#include "verification/references/interpolation.hpp"
#include "verification/metrics/norms.hpp"
#include "verification/references/reference_curve.hpp"
#include "verification/suites/common/cases_dir.hpp"
#include "verification/suites/common/suite_support.hpp"
#include "verification/theory/wedge_theory.hpp"

namespace slamsph::verification {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// Cases
// ---------------------------------------------------------------------------------------------

const std::vector<ZhaoFaltinsenCase>& zhao_faltinsen_cases() {
  static const std::vector<ZhaoFaltinsenCase> cases = {
      {"deadrise_30", 30.0, "wedge_30deg.toml", "zhao_faltinsen_1993_similarity_cp_30deg.csv", true,
       30.0},
      {"deadrise_20", 20.0, "wedge_20deg.toml", "zhao_faltinsen_1993_similarity_cp_20deg.csv", true,
       20.0},
      {"deadrise_35_6", 35.6, "wedge_35_6deg.toml", "zhao_faltinsen_1993_similarity_cp_30deg.csv",
       false, std::nullopt},
  };
  return cases;
}

// ---------------------------------------------------------------------------------------------
// Analysis steps
// ---------------------------------------------------------------------------------------------

WedgeSensorData read_wedge_sensor_data(const std::string& run_file, double beta, double V,
                                       double rho0) {
  WedgeSensorData d;
  d.beta = beta;
  d.V = V;
  d.rho0 = rho0;
  d.arc = RunFileReader::doubles_attribute(run_file, "sensor_arc_lengths");
  d.time = RunFileReader::series(run_file, "time");
  d.body_z = RunFileReader::series(run_file, "body_z");
  d.force_y = RunFileReader::series(run_file, "body_force_y");
  for (std::size_t k = 0; k < d.arc.size(); ++k) {
    d.pressure.push_back(RunFileReader::series(run_file, "sensor_" + std::to_string(k)));
    d.weight.push_back(RunFileReader::series(run_file, "sensor_" + std::to_string(k) + "_weight"));
    for (const char* name : {"linear", "shepard"}) {
      const std::string column = "sensor_" + std::to_string(k) + "_" + name;
      if (!RunFileReader::has_series(run_file, column)) continue;
      d.other.push_back(RunFileReader::series(run_file, column));
      d.other_name = name;
    }
  }
  if (!d.other.empty() && d.other.size() != d.arc.size())
    throw std::runtime_error(run_file + ": a second reading for some sensors only");
  return d;
}

namespace {

double sample_zeta(const WedgeSensorData& d, std::size_t k, std::size_t i) {
  return (d.body_z[i] + d.arc[k] * std::sin(d.beta)) / (d.V * d.time[i]);
}

double cp_of(const WedgeSensorData& d, double p) { return p / (0.5 * d.rho0 * d.V * d.V); }

bool usable(const WedgeSensorData& d, std::size_t k, std::size_t i, double min_weight) {
  return d.time[i] > 0.0 && std::isfinite(d.pressure[k][i]) && std::isfinite(d.weight[k][i]) &&
         d.weight[k][i] >= min_weight;
}

}  // namespace

double mean_face_weight(const WedgeSensorData& d, double t_lo, double t_hi, double zeta_lo,
                        double zeta_hi) {
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < d.time.size(); ++i) {
    if (d.time[i] <= 0.0 || d.time[i] < t_lo || d.time[i] > t_hi) continue;
    for (std::size_t k = 0; k < d.arc.size(); ++k) {
      const double z = sample_zeta(d, k, i);
      if (z < zeta_lo || z > zeta_hi || !std::isfinite(d.weight[k][i])) continue;
      sum += d.weight[k][i];
      ++n;
    }
  }
  return n ? sum / static_cast<double>(n) : std::numeric_limits<double>::quiet_NaN();
}

std::vector<CpSample> similarity_samples(const WedgeSensorData& d, double t_lo, double t_hi,
                                         double min_weight) {
  std::vector<CpSample> out;
  for (std::size_t i = 0; i < d.time.size(); ++i) {
    if (d.time[i] < t_lo || d.time[i] > t_hi) continue;
    for (std::size_t k = 0; k < d.arc.size(); ++k) {
      if (!usable(d, k, i, min_weight)) continue;
      out.push_back({d.time[i], sample_zeta(d, k, i), cp_of(d, d.pressure[k][i]), d.weight[k][i],
                     static_cast<int>(k)});
    }
  }
  return out;
}

CpProfile bin_by_zeta(const std::vector<CpSample>& samples, double zeta_lo, double zeta_hi,
                      double width, int min_count) {
  if (!(width > 0.0) || !(zeta_hi > zeta_lo))
    throw std::invalid_argument("bin_by_zeta: needs width > 0 and zeta_hi > zeta_lo");
  const auto nbins = static_cast<std::size_t>(std::ceil((zeta_hi - zeta_lo) / width));
  std::vector<double> sz(nbins, 0.0), sc(nbins, 0.0);
  std::vector<int> n(nbins, 0);
  for (const CpSample& s : samples) {
    if (s.zeta < zeta_lo || s.zeta >= zeta_hi) continue;
    const auto b = std::min(nbins - 1, static_cast<std::size_t>((s.zeta - zeta_lo) / width));
    sz[b] += s.zeta;
    sc[b] += s.cp;
    ++n[b];
  }
  CpProfile p;
  for (std::size_t b = 0; b < nbins; ++b)
    if (n[b] >= min_count && n[b] > 0) {
      p.zeta.push_back(sz[b] / n[b]);
      p.cp.push_back(sc[b] / n[b]);
      p.count.push_back(n[b]);
    }
  return p;
}

BinSpread bin_spread_over_time(const std::vector<CpSample>& samples, double zeta, double t_lo,
                               double t_hi, int windows, double zeta_lo, double width) {
  if (!(width > 0.0) || !(t_hi > t_lo) || windows < 1)
    throw std::invalid_argument("bin_spread_over_time: needs width > 0, t_hi > t_lo, windows >= 1");
  const double bin = std::floor((zeta - zeta_lo) / width);
  const double span = (t_hi - t_lo) / windows;
  std::vector<double> sum(static_cast<std::size_t>(windows), 0.0);
  std::vector<int> n(static_cast<std::size_t>(windows), 0);
  for (const CpSample& s : samples) {
    if (s.t < t_lo || s.t > t_hi || std::floor((s.zeta - zeta_lo) / width) != bin) continue;
    const auto w = std::min(windows - 1, static_cast<int>((s.t - t_lo) / span));
    sum[static_cast<std::size_t>(w)] += s.cp;
    ++n[static_cast<std::size_t>(w)];
  }
  std::vector<double> means;
  for (int w = 0; w < windows; ++w)
    if (n[static_cast<std::size_t>(w)] > 0)
      means.push_back(sum[static_cast<std::size_t>(w)] / n[static_cast<std::size_t>(w)]);
  BinSpread b;
  b.count = static_cast<int>(means.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (means.empty()) return {nan, nan, nan, nan, 0};
  double mean = 0.0;
  for (double v : means) mean += v;
  mean /= static_cast<double>(means.size());
  double ss = 0.0;
  for (double v : means) ss += (v - mean) * (v - mean);
  b.mean = mean;
  b.min = *std::min_element(means.begin(), means.end());
  b.max = *std::max_element(means.begin(), means.end());
  b.std_error = means.size() < 2 ? nan
                                 : std::sqrt(ss / static_cast<double>(means.size() - 1)) /
                                       std::sqrt(static_cast<double>(means.size()));
  return b;
}

CpProfile profile_at(const WedgeSensorData& d, double t, double min_weight) {
  CpProfile p;
  if (d.time.empty()) return p;
  std::size_t best = 0;
  for (std::size_t i = 1; i < d.time.size(); ++i)
    if (std::fabs(d.time[i] - t) < std::fabs(d.time[best] - t)) best = i;
  for (std::size_t k = 0; k < d.arc.size(); ++k) {
    if (!usable(d, k, best, min_weight)) continue;
    p.zeta.push_back(sample_zeta(d, k, best));
    p.cp.push_back(cp_of(d, d.pressure[k][best]));
    p.count.push_back(1);
  }
  return p;
}

ProfilePeak profile_peak(const CpProfile& profile, double zeta_hi) {
  std::size_t best = profile.cp.size();
  for (std::size_t i = 0; i < profile.cp.size(); ++i)
    if (profile.zeta[i] <= zeta_hi && (best == profile.cp.size() || profile.cp[i] > profile.cp[best]))
      best = i;
  if (best == profile.cp.size())
    throw std::invalid_argument("profile_peak: no point of the profile at or below the zeta limit");
  return {profile.cp[best], profile.zeta[best]};
}

double force_coefficient(const std::vector<double>& zeta, const std::vector<double>& cp,
                         double beta, double zeta_hi) {
  if (zeta.size() != cp.size())
    throw std::invalid_argument("force_coefficient: zeta and cp differ in length");
  double integral = 0.0;
  double z_prev = -1.0, c_prev = 0.0;
  bool first = true;
  for (std::size_t i = 0; i < zeta.size(); ++i) {
    if (zeta[i] > zeta_hi) break;
    if (first) {
      // The first point's value is held down to the keel (zeta = -1).
      integral += cp[i] * std::max(0.0, zeta[i] + 1.0);
      first = false;
    } else {
      integral += 0.5 * (cp[i] + c_prev) * (zeta[i] - z_prev);
    }
    z_prev = zeta[i];
    c_prev = cp[i];
  }
  return integral / std::tan(beta);
}

double collapse_spread(const std::vector<CpProfile>& profiles, double zeta_hi, int n) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (profiles.size() < 2 || n < 2) return nan;
  double lo = -std::numeric_limits<double>::infinity(), hi = zeta_hi;
  for (const CpProfile& p : profiles) {
    if (p.zeta.size() < 2) return nan;
    lo = std::max(lo, p.zeta.front());
    hi = std::min(hi, p.zeta.back());
  }
  if (!(hi > lo)) return nan;
  std::vector<Interpolant> f;
  for (const CpProfile& p : profiles)
    f.emplace_back(p.zeta, p.cp, InterpolationMethod::Linear, "profile");
  double se = 0.0, sm = 0.0;
  for (int j = 0; j < n; ++j) {
    // The end points exactly (lo + (hi - lo) can round past hi, outside a profile).
    const double z = j == n - 1 ? hi : lo + (hi - lo) * j / (n - 1);
    std::vector<double> v;
    for (const Interpolant& g : f) v.push_back(g.at(z));
    double mean = 0.0;
    for (double x : v) mean += x;
    mean /= static_cast<double>(v.size());
    for (double x : v) {
      se += (x - mean) * (x - mean);
      sm += mean * mean;
    }
  }
  return sm > 0.0 ? std::sqrt(se / sm) : nan;
}

// ---------------------------------------------------------------------------------------------
// The suite
// ---------------------------------------------------------------------------------------------

namespace {

std::string g3(double v) { return format_significant(v, 3); }
std::string g4(double v) { return format_significant(v, 4); }

std::string mm_label(double dx) { return fmt::format("{:g}mm", dx * 1000.0); }

// One run of one case at one dx, and what the suite measured on it.
struct RunMeasure {
  double dx = 0.0;
  std::string label;  // "6mm"
  std::string run_file;
  bool completed = false, reused = false;
  std::string failure, diagnosis;
  double wall = 0.0, threads = 0.0, particles = 0.0, steps = 0.0;
  double largest_speed = 0.0;  // the fastest fluid particle of the recorded series
  std::string code_version;

  CpProfile pooled;  // Cp(zeta) over the pooling window
  std::size_t pooled_samples = 0;
  ProfilePeak peak;
  BinSpread peak_spread;  // the peak bin over 0.05 T sub-windows (ringing)
  double cf = 0.0;         // (1/tan b) int Cp dzeta of the pooled profile
  double cf_pair = 0.0;    // mean F_y / (rho V^3 t) of the pair forces over the window
  double cf_sensor = 0.0;  // mean of the instantaneous sensor-integrated coefficient
  std::vector<double> cf_t, cf_sensor_t, cf_pair_t;  // time series for the figure
  std::optional<CurveComparison> cmp;                // against the case's own digitised curve
  double mlm_lower = 0.0;           // relative L2 against the MLM over zeta in [-1, 0]
  double contact = 0.0;             // mean Shepard weight of the lower-face readings
  // The same pooling of the other reading of the sensors, where the run file has it (not judged).
  std::string other_name;
  std::optional<CpProfile> pooled_other;
  ProfilePeak peak_other;
  std::optional<CurveComparison> cmp_other;
  double mlm_lower_other = 0.0;
  std::vector<CpProfile> at_times;  // instantaneous profiles at kCollapseTimes
  double collapse = 0.0;
  double collapse_hi = 0.0;
  double spike_cp = 0.0, spike_t = 0.0;
};

struct CaseResult {
  const ZhaoFaltinsenCase* c = nullptr;
  double beta = 0.0, V = 1.0, rho0 = 1000.0, c0 = 0.0, T = 0.0;
  double keel_x = 0.0;
  double H = 1.0;                       // still-water depth [m]
  std::optional<ReferenceCurve> curve;  // own (or, for 35.6, the 30 deg one shown beside)
  std::string curve_missing;            // the not-available message
  std::optional<double> table_cp, table_zeta;
  double zeta_cut = 0.0;         // upper end of the compared window (jet left out); from the curve
  std::vector<RunMeasure> runs;  // coarse to fine
};

constexpr double kCollapseTimes[] = {0.5, 0.7, 0.9};  // fractions of T
constexpr double kSpikeEnd = 0.1;                     // first-contact spike window, fraction of T
constexpr double kJetFraction =
    0.1;  // the jet starts where the reference falls below 10 % of its peak

double similarity_window(const Scene& s) {
  return s.wedge.breadth * std::tan(degrees(s.wedge.deadrise_deg)) / (pi * s.motion.velocity);
}

// Where, beyond its peak, the reference first falls below kJetFraction of the peak.
double jet_start(const ReferenceCurve& curve) {
  const FunctionSamples f = merge_duplicate_abscissae(curve.x, curve.y);
  std::size_t ip = 0;
  for (std::size_t i = 1; i < f.y.size(); ++i)
    if (f.y[i] > f.y[ip]) ip = i;
  for (std::size_t i = ip; i < f.y.size(); ++i)
    if (f.y[i] < kJetFraction * f.y[ip]) return f.x[i];
  return f.x.back();
}

// How sharp the reference peak is: the zeta distance from the peak to where, past it, the curve
// has fallen to half the peak.
double peak_fall_width(const ReferenceCurve& curve) {
  const FunctionSamples f = merge_duplicate_abscissae(curve.x, curve.y);
  std::size_t ip = 0;
  for (std::size_t i = 1; i < f.y.size(); ++i)
    if (f.y[i] > f.y[ip]) ip = i;
  std::size_t hi = ip;
  while (hi + 1 < f.y.size() && f.y[hi] > 0.5 * f.y[ip]) ++hi;
  return f.x[hi] - f.x[ip];
}

// Relative L2 of the pooled profile over zeta in [-1, 0] against the MLM of the deadrise.
double lower_face_against_mlm(const CpProfile& pooled, double beta) {
  std::vector<double> e, r;
  for (std::size_t i = 0; i < pooled.zeta.size(); ++i)
    if (pooled.zeta[i] <= 0.0) {
      const double ref = mlm_cp(beta, std::max(-1.0, pooled.zeta[i]));
      e.push_back(pooled.cp[i] - ref);
      r.push_back(ref);
    }
  return r.empty() ? std::numeric_limits<double>::quiet_NaN() : norms_of(e).l2 / norms_of(r).l2;
}

void measure_run(const CaseResult& cr, RunMeasure& m) {
  const WedgeSensorData d = read_wedge_sensor_data(m.run_file, cr.beta, cr.V, cr.rho0);
  const double T = cr.T;
  const std::vector<CpSample> s = similarity_samples(d, kPoolStart * T, kPoolEnd * T);
  m.pooled_samples = s.size();
  m.contact = mean_face_weight(d, kPoolStart * T, kPoolEnd * T, kContactZetaLo, kContactZetaHi);
  m.pooled = bin_by_zeta(s, -1.0, 2.0);
  if (m.pooled.cp.empty()) throw std::runtime_error(m.run_file + ": no usable sensor reading");
  m.peak = profile_peak(m.pooled, kPeakZetaMax);
  m.peak_spread = bin_spread_over_time(s, m.peak.zeta, kPoolStart * T, kPoolEnd * T, kSpreadWindows);
  m.cf = force_coefficient(m.pooled.zeta, m.pooled.cp, cr.beta);

  // Force time series and their means over the pooling window.
  double sum_p = 0.0, sum_s = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < d.time.size(); ++i) {
    const double t = d.time[i];
    if (t < kSpikeEnd * T) continue;
    const CpProfile p = profile_at(d, t);
    const double cs = force_coefficient(p.zeta, p.cp, cr.beta);
    const double cpair = d.force_y[i] / (cr.rho0 * cr.V * cr.V * cr.V * t);
    m.cf_t.push_back(t / T);
    m.cf_sensor_t.push_back(cs);
    m.cf_pair_t.push_back(cpair);
    if (t >= kPoolStart * T && t <= kPoolEnd * T) {
      sum_p += cpair;
      sum_s += cs;
      ++n;
    }
  }
  m.cf_pair = n ? sum_p / n : std::numeric_limits<double>::quiet_NaN();
  m.cf_sensor = n ? sum_s / n : std::numeric_limits<double>::quiet_NaN();

  m.mlm_lower = lower_face_against_mlm(m.pooled, cr.beta);

  // Against the case's own digitised curve, over [-1, zeta_cut].
  auto against_curve = [&](const CpProfile& pooled) {
    std::vector<double> z, c;
    for (std::size_t i = 0; i < pooled.zeta.size(); ++i)
      if (pooled.zeta[i] <= cr.zeta_cut) {
        z.push_back(pooled.zeta[i]);
        c.push_back(pooled.cp[i]);
      }
    const Interpolant ref(*cr.curve, InterpolationMethod::Steffen);
    return compare_to_reference(z, c, ref);
  };
  const bool own_curve = cr.curve && cr.c->own_reference;
  if (own_curve) m.cmp = against_curve(m.pooled);

  // The other reading of the same run, for the report (not judged).
  m.pooled_other.reset();
  m.cmp_other.reset();
  m.other_name = d.other_name;
  if (!d.other.empty()) {
    WedgeSensorData ds = d;
    ds.pressure = d.other;
    m.pooled_other = bin_by_zeta(similarity_samples(ds, kPoolStart * T, kPoolEnd * T), -1.0, 2.0);
    if (m.pooled_other->cp.empty()) {
      m.pooled_other.reset();
    } else {
      m.peak_other = profile_peak(*m.pooled_other, kPeakZetaMax);
      if (own_curve) m.cmp_other = against_curve(*m.pooled_other);
      m.mlm_lower_other = lower_face_against_mlm(*m.pooled_other, cr.beta);
    }
  }

  // Collapse: instantaneous profiles at fractions of T, from the keel to the pooled peak.
  m.at_times.clear();
  for (double f : kCollapseTimes) m.at_times.push_back(profile_at(d, f * T));
  m.collapse_hi = m.peak.zeta;
  m.collapse = collapse_spread(m.at_times, m.collapse_hi);

  // The first-contact spike.
  m.spike_cp = 0.0;
  m.spike_t = 0.0;
  for (std::size_t i = 0; i < d.time.size(); ++i) {
    if (d.time[i] <= 0.0 || d.time[i] > kSpikeEnd * T) continue;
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

// Pressure field of the last snapshot near the wedge, in the body's frame (x from the keel line,
// y from the still surface), fluid particles only.
struct FieldPoints {
  std::vector<double> x, y, cp;
  double time = 0.0;
  double keel_y = 0.0;  // keel height above the still surface at that time
};

FieldPoints read_field(const CaseResult& cr, const RunMeasure& m) {
  FieldPoints f;
  const std::vector<std::string> groups = RunFileReader::snapshot_groups(m.run_file);
  if (groups.empty()) return f;
  const std::string& g = groups.back();
  f.time = RunFileReader::snapshot_time(m.run_file, g);
  const double surface = RunFileReader::double_attribute(m.run_file, "still_surface_y");
  const std::vector<double> x = RunFileReader::snapshot_dataset(m.run_file, g, "x");
  const std::vector<double> y = RunFileReader::snapshot_dataset(m.run_file, g, "y");
  const std::vector<double> p = RunFileReader::snapshot_dataset(m.run_file, g, "p");
  const std::vector<double> phase = RunFileReader::snapshot_dataset(m.run_file, g, "phase");
  f.keel_y = -cr.V * f.time;
  const double half = 0.55;  // [m] either side of the keel line
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (phase[i] != 0.0) continue;
    const double xr = x[i] - cr.keel_x, yr = y[i] - surface;
    if (std::fabs(xr) > half || yr < -0.35 || yr > 0.25) continue;
    f.x.push_back(xr);
    f.y.push_back(yr);
    f.cp.push_back(p[i] / (0.5 * cr.rho0 * cr.V * cr.V));
  }
  return f;
}

std::vector<std::pair<double, double>> wedge_outline_points(const CaseResult& cr, double keel_y,
                                                            double breadth, double height) {
  const double half = 0.5 * breadth;
  const double knuckle = half * std::tan(cr.beta);
  const double top = std::max(height, knuckle);
  return {{-half, keel_y + top},
          {-half, keel_y + knuckle},
          {0.0, keel_y},
          {half, keel_y + knuckle},
          {half, keel_y + top}};
}

// Writes <dir>/<stem>.dat and <stem>.gp (a palette-coloured scatter) and runs gnuplot on it.
// Returns a sentence for the notes.
std::string write_field_plot(const fs::path& dir, const std::string& stem, const FieldPoints& f,
                             const std::vector<std::pair<double, double>>& outline,
                             const std::string& title, double cp_top) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  const fs::path dat = dir / (stem + ".dat"), gp = dir / (stem + ".gp"),
                 png = dir / (stem + ".png");
  const fs::path wedge = dir / (stem + "_wedge.dat");
  {
    std::ofstream out(dat);
    out << "# x - keel_x [m], y - still surface [m], Cp\n";
    for (std::size_t i = 0; i < f.x.size(); ++i)
      out << fmt::format("{:.6g} {:.6g} {:.5g}\n", f.x[i], f.y[i], f.cp[i]);
    std::ofstream w(wedge);
    for (const auto& [x, y] : outline) w << fmt::format("{:.6g} {:.6g}\n", x, y);
    if (!out || !w) return "pressure-field scatter: cannot write " + dat.string();
  }
  {
    std::ofstream out(gp);
    out << "# Pressure field near the wedge, coloured by Cp (written by the Zhao-Faltinsen "
           "suite).\n"
        << "set terminal pngcairo size 1100,600 noenhanced\n"
        << "set output '" << png.string() << "'\n"
        << "set title '" << title << "'\n"
        << "set xlabel 'x - keel [m]'\nset ylabel 'y - still surface [m]'\n"
        << "set size ratio -1\nset palette rgb 33,13,10\n"
        << fmt::format("set cbrange [0:{:.3g}]\n", cp_top) << "set cblabel 'Cp'\n"
        << "plot '" << dat.string()
        << "' using 1:2:3 with points pt 7 ps 0.35 lc palette notitle, \\\n"
        << "     '" << wedge.string()
        << "' using 1:2 with lines lw 2 lc rgb 'black' title 'wedge'\n";
    if (!out) return "pressure-field scatter: cannot write " + gp.string();
  }
  const std::string cmd = "gnuplot '" + gp.string() + "' > /dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  if (rc != 0 || !fs::exists(png, ec))
    return fmt::format("pressure-field scatter: gnuplot did not render {} (the script is {})",
                       png.string(), gp.string());
  return fmt::format("[{}]({}) (gnuplot script `{}`, data `{}`)", png.filename().string(),
                     png.string(), gp.string(), dat.string());
}

}  // namespace

SuiteResults run_zhao_faltinsen_suite(const ZhaoFaltinsenOptions& opt) {
  const suites::WallClock clock;
  SuiteResults res;
  res.suite = !opt.suite_name.empty()
                  ? opt.suite_name
                  : (opt.variant == "acceptance" ? std::string("zhao_faltinsen")
                                                 : "zhao_faltinsen_" + opt.variant);
  res.title = fmt::format("Constant-velocity wedge entry against Zhao & Faltinsen (1993) ({})",
                          opt.variant);
  res.code_version = code_version();
  if (opt.run_dir.empty())
    throw std::invalid_argument("run_zhao_faltinsen_suite: run_dir is empty");
  if (opt.resolutions.empty())
    throw std::invalid_argument("run_zhao_faltinsen_suite: no resolution");

  const fs::path cases_dir =
      opt.cases_dir.empty() ? verification_cases_dir() / "zhao_faltinsen" : opt.cases_dir;
  const fs::path metrics_file =
      opt.metrics_file.empty() ? cases_dir / "metrics.toml" : opt.metrics_file;
  suites::MetricBook book(metrics_file, opt.variant);
  const ReferenceSearchPath refs =
      opt.references ? *opt.references : ReferenceSearchPath::standard();

  std::vector<double> dxs = opt.resolutions;
  std::sort(dxs.begin(), dxs.end(), std::greater<double>());  // coarse to fine

  // The peak table (the project's own reference_data/).
  const std::string table_file = "zhao_faltinsen_1993_similarity_peaks.csv";
  std::optional<ReferenceTable> table;
  if (const auto path = refs.find(table_file))
    table = read_reference_table(*path);
  else
    res.notes.push_back(refs.not_available_message(table_file));

  std::vector<CaseResult> cases;
  std::vector<std::string> provenance_notes;
  for (double deadrise : opt.deadrises) {
    const auto it = std::find_if(
        zhao_faltinsen_cases().begin(), zhao_faltinsen_cases().end(),
        [&](const ZhaoFaltinsenCase& c) { return std::fabs(c.deadrise_deg - deadrise) < 1e-9; });
    if (it == zhao_faltinsen_cases().end())
      throw std::invalid_argument(
          fmt::format("run_zhao_faltinsen_suite: no case for {} deg", deadrise));
    CaseResult cr;
    cr.c = &*it;
    if (table && it->table_deadrise) {
      const auto& d = table->column("deadrise_deg");
      for (std::size_t i = 0; i < d.size(); ++i)
        if (std::fabs(d[i] - *it->table_deadrise) < 1e-9) {
          cr.table_cp = table->column("Cp_max")[i];
          cr.table_zeta = table->column("zeta_max")[i];
        }
    }
    if (const auto path = refs.find(it->reference_curve)) {
      cr.curve = read_reference_curve(*path);
      if (it->own_reference) {
        cr.zeta_cut = jet_start(*cr.curve);
        std::string prov;
        for (const std::string& line : cr.curve->provenance)
          prov += (prov.empty() ? "" : " / ") + line;
        provenance_notes.push_back(fmt::format("Digitised curve for {} deg: `{}` ({}).",
                                               it->deadrise_deg, path->string(), prov));
      }
    } else {
      cr.curve_missing = refs.not_available_message(it->reference_curve);
      res.notes.push_back(
          fmt::format("{}: {}; the checks that need the curve are skipped, every "
                      "other check runs.",
                      it->name, cr.curve_missing));
    }

    for (double dx : dxs) {
      RunMeasure m;
      m.dx = dx;
      m.label = mm_label(dx);
      std::vector<std::string> ov = {fmt::format("geometry.dx={}", dx),
                                     fmt::format("scene.name=\"zf_{}_dx_{}\"", it->name, m.label)};
      ov.insert(ov.end(), opt.overrides.begin(), opt.overrides.end());
      const Scene scene = load_scene((cases_dir / it->case_file).string(), ov);
      cr.beta = degrees(scene.wedge.deadrise_deg);
      cr.V = scene.motion.velocity;
      cr.rho0 = scene.fluid.rho0;
      cr.c0 = scene.sound_speed();
      cr.T = similarity_window(scene);
      cr.keel_x = scene.wedge_keel_x();
      cr.H = scene.tank.water_depth;
      if (scene.run.end_time < cr.T * (1.0 - 1e-4))
        throw std::runtime_error(
            fmt::format("{}: run.end_time {} s ends before the similarity "
                        "window T = {} s",
                        it->case_file, scene.run.end_time, cr.T));
      const std::string file = (opt.run_dir / (scene.name + ".h5")).string();
      if (opt.reuse_runs && reusable_run_file(file, scene)) {
        m.reused = true;
        m.completed = true;
        m.run_file = file;
        if (opt.progress) *opt.progress << "zhao_faltinsen: reusing " << file << "\n" << std::flush;
      } else {
        if (opt.progress)
          *opt.progress << "zhao_faltinsen: " << it->name << " dx = " << m.label << " ...\n"
                        << std::flush;
        RunOptions ro;
        ro.out_dir = opt.run_dir.string();
        ro.threads = opt.threads;
        ro.progress = opt.progress;
        const RunResult rr = run_scene(scene, ro);
        m.run_file = rr.run_file;
        m.completed = rr.completed;
        m.failure = rr.failure;
        m.diagnosis = rr.diagnosis;
        if (opt.progress)
          *opt.progress << fmt::format(
                               "zhao_faltinsen: {} dx = {}: {} steps, {} particles, {:.1f} s "
                               "on {} threads{}\n",
                               it->name, m.label, rr.steps, rr.particles, rr.wall_seconds,
                               rr.threads, rr.completed ? "" : " FAILED: " + rr.diagnosis)
                        << std::flush;
      }
      m.wall = RunFileReader::double_attribute(m.run_file, "wall_time_s");
      m.threads = RunFileReader::double_attribute(m.run_file, "threads");
      m.particles = RunFileReader::double_attribute(m.run_file, "particles");
      m.steps = RunFileReader::double_attribute(m.run_file, "steps");
      m.code_version = RunFileReader::string_attribute(m.run_file, "code_version");
      for (double u : RunFileReader::series(m.run_file, "max_speed"))
        m.largest_speed = std::max(m.largest_speed, u);
      if (m.completed) {
        try {
          measure_run(cr, m);
        } catch (const std::exception& e) {
          // A run that completed but left nothing to measure (no wetted sensor, say) is judged
          // like a failed run, with the reason.
          m.completed = false;
          m.failure = "analysis";
          m.diagnosis = e.what();
        }
      }
      cr.runs.push_back(std::move(m));
    }
    cases.push_back(std::move(cr));
  }

  // ---- verdicts -------------------------------------------------------------------------
  const std::vector<std::string> curve_metrics = {"cp_l1_rel", "cp_l2_rel", "cp_linf_rel",
                                                  "force_rel_error"};
  for (const CaseResult& cr : cases) {
    const std::string cname = cr.c->name;
    const double cap = 2.0 * cr.c0 / cr.V;
    for (const RunMeasure& m : cr.runs) {
      const std::string base = opt.variant + "." + cname + ".dx_" + m.label + ".";
      const std::string case_name = cname + "/dx_" + m.label;
      const auto rec = [&](const std::string& what, double v, const std::string& extra = "") {
        if (book.wants(base + what)) book.record(case_name, base + what, v, extra);
      };
      if (!m.completed) {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        for (const char* what :
             {"cp_max", "zeta_max", "face_contact_weight", "cp_l1_rel", "cp_l2_rel", "cp_linf_rel",
              "force_rel_error", "lower_face_mlm_l2_rel", "collapse_spread",
              "contact_spike_over_cap", "cp_max_over_mlm_peak"})
          rec(what, nan, "run failed: " + m.failure + ": " + m.diagnosis);
        continue;
      }
      const std::string peak_note = fmt::format(
          "pooled peak Cp {} at zeta {} ({} readings, t in [{}, {}] T, weight >= {})",
          g4(m.peak.cp), g3(m.peak.zeta), m.pooled_samples, kPoolStart, kPoolEnd, kMinSensorWeight);
      std::string cp_extra = peak_note;
      if (std::isfinite(m.peak_spread.std_error))
        cp_extra += fmt::format(
            "; ringing: the peak bin read over {} sub-windows of {} T ranges {} to {}, standard "
            "error of the pooled mean {}",
            m.peak_spread.count, (kPoolEnd - kPoolStart) / kSpreadWindows, g3(m.peak_spread.min),
            g3(m.peak_spread.max), g3(m.peak_spread.std_error));
      if (cr.table_cp)
        cp_extra +=
            fmt::format("; {:+.1f} % from the similarity peak {} at zeta {}",
                        100.0 * (m.peak.cp / *cr.table_cp - 1.0), g4(*cr.table_cp), *cr.table_zeta);
      rec("cp_max", m.peak.cp, cp_extra);
      rec("zeta_max", m.peak.zeta,
          cr.table_zeta ? fmt::format("similarity: {}", *cr.table_zeta) : "");
      rec("lower_face_mlm_l2_rel", m.mlm_lower, "pooled points with zeta <= 0 against the MLM");
      rec("face_contact_weight", m.contact,
          fmt::format("mean Shepard weight of every reading with zeta in [{}, {}], t in [{}, {}] T",
                      kContactZetaLo, kContactZetaHi, kPoolStart, kPoolEnd));
      rec("collapse_spread", m.collapse,
          fmt::format("profiles at t = 0.5, 0.7, 0.9 T over zeta up to {}", g3(m.collapse_hi)));
      rec("contact_spike_over_cap", m.spike_cp / cap,
          fmt::format("largest Cp {} at t = {} s (t <= {} T) against 2 c0 / V = {}", g4(m.spike_cp),
                      g3(m.spike_t), kSpikeEnd, g3(cap)));
      rec("cp_max_over_mlm_peak", m.peak.cp / mlm_peak(cr.beta).cp,
          fmt::format("MLM peak {}", g4(mlm_peak(cr.beta).cp)));
      if (m.cmp) {
        const std::string w = fmt::format("zeta in [{}, {}], {} points", g3(m.cmp->overlap_min),
                                          g3(m.cmp->overlap_max), m.cmp->n_used);
        rec("cp_l1_rel", m.cmp->rel_l1, w);
        rec("cp_l2_rel", m.cmp->rel_l2, w);
        rec("cp_linf_rel", m.cmp->rel_linf,
            w + fmt::format(", largest error at zeta {}", g3(m.cmp->x_at_linf)));
        const double cf_ref = force_coefficient(cr.curve->x, cr.curve->y, cr.beta);
        rec("force_rel_error", m.cf / cf_ref - 1.0,
            fmt::format("SPH {} against the reference's {}", g4(m.cf), g4(cf_ref)));
      } else if (cr.c->own_reference) {
        for (const std::string& what : curve_metrics) book.skip(base + what, cr.curve_missing);
      }
    }
  }

  // ---- figures ------------------------------------------------------------------------------
  for (const CaseResult& cr : cases) {
    const std::string cname = cr.c->name;
    const double deg = cr.c->deadrise_deg;
    Figure fig;
    fig.name = "cp_" + cname;
    fig.title = fmt::format("Cp(zeta), deadrise {} deg, V = {} m/s, c0 = {} m/s", deg, cr.V, cr.c0);
    fig.xlabel = "zeta = z / (V t)";
    fig.ylabel = "Cp = p / (0.5 rho V^2)";
    for (const RunMeasure& m : cr.runs)
      if (m.completed)
        fig.series.push_back({"SPH dx = " + m.label + " (t in [0.5, 1] T)", m.pooled.zeta,
                              m.pooled.cp, "linespoints"});
    // The finest run's other reading of its sensors, to show what the reading changes.
    for (auto it = cr.runs.rbegin(); it != cr.runs.rend(); ++it)
      if (it->completed) {
        if (it->pooled_other)
          fig.series.push_back({"SPH dx = " + it->label + ", " + it->other_name + " reading",
                                it->pooled_other->zeta, it->pooled_other->cp, "lines"});
        break;
      }
    if (cr.curve)
      fig.series.push_back({cr.c->own_reference ? "Zhao-Faltinsen similarity (digitised)"
                                                : "Zhao-Faltinsen similarity, 30 deg (digitised)",
                            cr.curve->x, cr.curve->y, "lines"});
    if (cr.table_cp)
      fig.series.push_back({"similarity peak (table)", {*cr.table_zeta}, {*cr.table_cp}, "points"});
    {
      Series mlm{fmt::format("MLM {} deg", deg), {}, {}, "lines"};
      Series wag{fmt::format("Wagner outer {} deg", deg), {}, {}, "lines"};
      const double top = 1.6 * (cr.table_cp ? *cr.table_cp : mlm_peak(cr.beta).cp);
      for (int i = 0; i <= 400; ++i) {
        const double z = -1.0 + 2.0 * i / 400.0;
        mlm.x.push_back(z);
        mlm.y.push_back(mlm_cp(cr.beta, z));
        const double w = wagner_cp(cr.beta, z);
        if (std::isfinite(w) && w <= top && xi_from_zeta(z) < 1.0) {
          wag.x.push_back(z);
          wag.y.push_back(w);
        }
      }
      fig.series.push_back(mlm);
      fig.series.push_back(wag);
    }
    fig.caption = fmt::format(
        "Sensor readings with Shepard weight >= {} pooled over t in [0.5, 1] T (T = {} s) and "
        "averaged in zeta bins of {}; the similarity solution, Wagner's outer solution (cut at 1.6 "
        "x "
        "the peak) and the MLM. Look for the rise towards the spray root and its peak.",
        kMinSensorWeight, g4(cr.T), kZetaBinWidth);
    res.figures.push_back(fig);

    const RunMeasure* fine = nullptr;
    for (const RunMeasure& m : cr.runs)
      if (m.completed) fine = &m;
    if (!fine) continue;

    Figure col;
    col.name = "collapse_" + cname;
    col.title = fmt::format("Similarity collapse, deadrise {} deg, dx = {}", deg, fine->label);
    col.xlabel = fig.xlabel;
    col.ylabel = fig.ylabel;
    for (std::size_t j = 0; j < fine->at_times.size(); ++j)
      col.series.push_back({fmt::format("t = {} T", kCollapseTimes[j]), fine->at_times[j].zeta,
                            fine->at_times[j].cp, "linespoints"});
    if (cr.curve)
      col.series.push_back({cr.c->own_reference ? "similarity (digitised)" : "similarity 30 deg",
                            cr.curve->x, cr.curve->y, "lines"});
    col.caption = fmt::format(
        "The 25 sensors at three instants (no time averaging); a self-similar flow puts them on "
        "one "
        "curve. Spread (rms about the mean over zeta up to the pooled peak {}): {}.",
        g3(fine->collapse_hi), g3(fine->collapse));
    res.figures.push_back(col);

    Figure force;
    force.name = "force_" + cname;
    force.title =
        fmt::format("Vertical force coefficient, deadrise {} deg, dx = {}", deg, fine->label);
    force.xlabel = "t / T";
    force.ylabel = "F / (rho V^3 t)";
    force.series.push_back(
        {"SPH, integrated sensor pressure", fine->cf_t, fine->cf_sensor_t, "lines"});
    force.series.push_back({"SPH, pair forces on the body", fine->cf_t, fine->cf_pair_t, "lines"});
    const auto level = [&](const std::string& label, double v) {
      force.series.push_back({label, {kSpikeEnd, 1.0}, {v, v}, "lines"});
    };
    if (cr.curve && cr.c->own_reference)
      level("similarity (digitised curve integrated)",
            force_coefficient(cr.curve->x, cr.curve->y, cr.beta));
    level("MLM", mlm_force_coefficient(cr.beta));
    level("Wagner", wagner_force_coefficient(cr.beta));
    force.caption =
        "F / (rho V^3 t) is constant in a self-similar entry. The sensor integral is (1/tan beta) "
        "int Cp dzeta over the used sensors; the pair force is the fluid force on all body "
        "particles (it includes the vertical sides once they are wetted).";
    res.figures.push_back(force);

    // Pressure field.
    const FieldPoints f = read_field(cr, *fine);
    if (!f.x.empty()) {
      const double top = cr.table_cp ? *cr.table_cp : mlm_peak(cr.beta).cp;
      const Scene s0 = load_scene((cases_dir / cr.c->case_file).string());
      const auto outline = wedge_outline_points(cr, f.keel_y, s0.wedge.breadth, s0.wedge.height);
      Figure pf;
      pf.name = "pressure_field_" + cname;
      pf.title = fmt::format("Pressure field, deadrise {} deg, dx = {}, t = {} s", deg, fine->label,
                             g3(f.time));
      pf.xlabel = "x - keel [m]";
      pf.ylabel = "y - still surface [m]";
      const std::vector<double> edges = {-1e300,     0.0,       0.1 * top,  0.25 * top, 0.4 * top,
                                         0.55 * top, 0.7 * top, 0.85 * top, 1e300};
      // The report's figure shows at most about 4000 particles (every stride-th); the palette
      // rendering below shows all of them.
      const std::size_t stride = std::max<std::size_t>(1, (f.x.size() + 3999) / 4000);
      for (std::size_t b = 0; b + 1 < edges.size(); ++b) {
        Series band;
        band.style = "points";
        band.label = b == 0 ? "Cp < 0"
                     : b + 2 == edges.size()
                         ? fmt::format("Cp >= {}", g3(edges[b]))
                         : fmt::format("{} <= Cp < {}", g3(edges[b]), g3(edges[b + 1]));
        for (std::size_t i = 0; i < f.x.size(); i += stride)
          if (f.cp[i] >= edges[b] && f.cp[i] < edges[b + 1]) {
            band.x.push_back(f.x[i]);
            band.y.push_back(f.y[i]);
          }
        if (!band.x.empty()) pf.series.push_back(band);
      }
      Series w{"wedge", {}, {}, "lines"};
      for (const auto& [x, y] : outline) {
        w.x.push_back(x);
        w.y.push_back(y);
      }
      pf.series.push_back(w);
      std::string extra;
      if (!opt.figure_dir.empty())
        extra = " A palette-coloured rendering of the same particles: " +
                write_field_plot(opt.figure_dir, res.suite + "_pressure_palette_" + cname, f,
                                 outline, pf.title, 1.1 * top) +
                ".";
      pf.caption = fmt::format(
          "Fluid particles of the last snapshot near the wedge{}, one series per band of Cp (the "
          "report's renderer draws series, not a colour map, so the bands stand in for one).{}",
          stride > 1 ? fmt::format(" (one particle in {})", stride) : std::string(), extra);
      res.figures.push_back(pf);
    }
  }

  // Convergence, work-precision and cost.
  Table runs_table;
  runs_table.title = "Runs and measured metrics";
  runs_table.header = {"case",
                       "dx",
                       "particles",
                       "steps",
                       "threads",
                       "wall [s]",
                       "wall/step [s]",
                       "Cp_max",
                       "zeta_max",
                       "peak bin over 0.05 T sub-windows: range, std error",
                       "rel L1",
                       "rel L2",
                       "rel Linf",
                       "CF pooled",
                       "CF sensors (mean)",
                       "CF pairs (mean)",
                       "CF reference",
                       "MLM lower-face L2",
                       "face contact weight",
                       "collapse",
                       "spike Cp (t)",
                       "c0 / fastest fluid particle (thesis: at least 10)",
                       "other reading: Cp_max (zeta), rel L2, lower face vs MLM",
                       "reused"};
  Figure conv;
  conv.name = "convergence";
  conv.title = "Error against dx";
  conv.xlabel = "dx [m]";
  conv.ylabel = "relative error";
  conv.logx = conv.logy = true;
  Figure wp;
  wp.name = "work_precision";
  wp.title = "Work-precision: error against wall time";
  wp.xlabel = fmt::format("wall time [s] ({} threads)", opt.threads);
  wp.ylabel = "relative error";
  wp.logx = wp.logy = true;
  Table ctab;
  ctab.title = "Convergence over the sweep (Richardson, GCI with Fs = 1.25, three finest grids)";
  ctab.header = {"case",           "quantity",   "values (coarse to fine)",
                 "kind",           "observed p", "extrapolated",
                 "GCI fine (rel)", "reference",  "fitted order of |error|"};
  for (const CaseResult& cr : cases) {
    const std::string cname = cr.c->name;
    std::vector<double> dx, cpm, cf, e_cp, e_l2, e_cf, wall;
    const double cf_ref = (cr.curve && cr.c->own_reference)
                              ? force_coefficient(cr.curve->x, cr.curve->y, cr.beta)
                              : std::numeric_limits<double>::quiet_NaN();
    for (const RunMeasure& m : cr.runs) {
      if (!m.completed) {
        runs_table.rows.push_back({cname, m.label, g4(m.particles), g4(m.steps), g3(m.threads),
                                   g3(m.wall), "", "failed: " + m.failure, m.diagnosis});
        continue;
      }
      runs_table.rows.push_back({cname,
                                 m.label,
                                 fmt::format("{:.0f}", m.particles),
                                 fmt::format("{:.0f}", m.steps),
                                 fmt::format("{:.0f}", m.threads),
                                 g3(m.wall),
                                 g3(m.wall / std::max(1.0, m.steps)),
                                 g4(m.peak.cp),
                                 g3(m.peak.zeta),
                                 std::isfinite(m.peak_spread.std_error)
                                     ? fmt::format("{} to {}, {}", g3(m.peak_spread.min),
                                                   g3(m.peak_spread.max),
                                                   g3(m.peak_spread.std_error))
                                     : "-",
                                 m.cmp ? g3(m.cmp->rel_l1) : "-",
                                 m.cmp ? g3(m.cmp->rel_l2) : "-",
                                 m.cmp ? g3(m.cmp->rel_linf) : "-",
                                 g4(m.cf),
                                 g4(m.cf_sensor),
                                 g4(m.cf_pair),
                                 std::isfinite(cf_ref) ? g4(cf_ref) : "-",
                                 g3(m.mlm_lower),
                                 g3(m.contact),
                                 g3(m.collapse),
                                 fmt::format("{} ({} s)", g3(m.spike_cp), g3(m.spike_t)),
                                 m.largest_speed > 0.0
                                     ? g3(sound_speed_margin(cr.c0, m.largest_speed))
                                     : "-",
                                 m.pooled_other
                                     ? fmt::format("{}: {} ({}), {}, {}", m.other_name,
                                                   g4(m.peak_other.cp), g3(m.peak_other.zeta),
                                                   m.cmp_other ? g3(m.cmp_other->rel_l2) : "-",
                                                   g3(m.mlm_lower_other))
                                     : "-",
                                 m.reused ? "yes (" + m.code_version + ")" : "no"});
      dx.push_back(m.dx);
      cpm.push_back(m.peak.cp);
      cf.push_back(m.cf);
      wall.push_back(m.wall);
      const double ref_peak = cr.table_cp ? *cr.table_cp : std::numeric_limits<double>::quiet_NaN();
      e_cp.push_back(std::fabs(m.peak.cp / ref_peak - 1.0));
      e_l2.push_back(m.cmp ? m.cmp->rel_l2 : std::numeric_limits<double>::quiet_NaN());
      e_cf.push_back(std::fabs(m.cf / cf_ref - 1.0));
    }
    const auto add = [&](Figure& f, const std::vector<double>& x, const std::vector<double>& y,
                         const std::string& what) {
      bool any = false;
      for (double v : y) any = any || std::isfinite(v);
      if (any) f.series.push_back({cname + ": " + what, x, y, "linespoints"});
    };
    add(conv, dx, e_cp, "|Cp_max / similarity - 1|");
    add(conv, dx, e_l2, "rel L2 of Cp(zeta)");
    add(conv, dx, e_cf, "|CF / similarity - 1|");
    add(wp, wall, e_cp, "|Cp_max / similarity - 1|");
    add(wp, wall, e_l2, "rel L2 of Cp(zeta)");

    if (dx.size() >= 3) {
      const std::size_t n = dx.size();
      const auto conv_row = [&](const std::string& q, const std::vector<double>& f,
                                const std::vector<double>& err, double ref) {
        const RichardsonResult r = richardson_three_grid(
            {dx[n - 1], f[n - 1]}, {dx[n - 2], f[n - 2]}, {dx[n - 3], f[n - 3]});
        std::string vals;
        for (double v : f) vals += (vals.empty() ? "" : ", ") + g4(v);
        std::string fit = "-";
        bool ok = true;
        for (double e : err) ok = ok && std::isfinite(e) && e > 0.0;
        if (ok) {
          const OrderFit of = fit_observed_order(dx, err);
          fit = fmt::format("{} (r^2 {})", g3(of.order), g3(of.r_squared));
        }
        ctab.rows.push_back({cname, q, vals, to_string(r.kind), g3(r.order), g4(r.extrapolated),
                             g3(r.gci_fine_rel) + (r.note.empty() ? "" : " (" + r.note + ")"),
                             std::isfinite(ref) ? g4(ref) : "-", fit});
      };
      conv_row("Cp_max", cpm, e_cp,
               cr.table_cp ? *cr.table_cp : std::numeric_limits<double>::quiet_NaN());
      conv_row("CF = F/(rho V^3 t)", cf, e_cf, cf_ref);
    }
  }
  conv.caption =
      "Relative errors against the similarity solution (peak table; digitised curve) "
      "against dx, log-log; the fitted orders are in the convergence table.";
  wp.caption =
      "The same errors against the wall time of each run (threads as labelled): the cost "
      "of a digit of accuracy.";
  res.tables.push_back(runs_table);
  if (!ctab.rows.empty()) res.tables.push_back(ctab);
  if (!conv.series.empty()) res.figures.push_back(conv);
  if (!wp.series.empty()) res.figures.push_back(wp);

  // The thesis's own cost (Table 4.1) beside the project's cost per step.
  {
    Table cost;
    cost.title = "Cost per step against the thesis's Table 4.1 (time per cycle)";
    cost.header = {"dx",
                   "thesis time per cycle [s]",
                   "case",
                   "particles",
                   "threads",
                   "wall/step [s]",
                   "thesis / project",
                   "particle-steps per second"};
    const std::map<std::string, double> thesis = {{"6mm", 9.162}, {"8mm", 3.450}, {"10mm", 1.638}};
    for (const CaseResult& cr : cases)
      for (const RunMeasure& m : cr.runs) {
        const auto it = thesis.find(m.label);
        const double ws = m.wall / std::max(1.0, m.steps);
        cost.rows.push_back({m.label, it != thesis.end() ? g4(it->second) : "-", cr.c->name,
                             fmt::format("{:.0f}", m.particles), fmt::format("{:.0f}", m.threads),
                             g3(ws), it != thesis.end() ? g3(it->second / ws) : "-",
                             g3(m.particles * m.steps / std::max(1e-9, m.wall))});
      }
    res.tables.push_back(cost);
  }

  // ---- notes -------------------------------------------------------------------------------
  {
    std::string dxl;
    for (double d : dxs) dxl += (dxl.empty() ? "" : ", ") + mm_label(d);
    std::string cl;
    for (const CaseResult& cr : cases)
      cl += fmt::format(
          "{}{} deg (water {} m deep, c0 = {} m/s, acoustic cap Cp <= 2 c0/V = {}, T = {} s)",
          cl.empty() ? "" : "; ", cr.c->deadrise_deg, g3(cr.H), cr.c0, g3(2.0 * cr.c0 / cr.V),
          g4(cr.T));
    res.notes.insert(
        res.notes.begin(),
        fmt::format(
            "The thesis wedge (breadth 0.718 m, height 0.267 m) driven at V = 1 m/s into the "
            "tank of each case file (the thesis tank: 2.8 m x 1.62 m, water 1.0 m deep), gravity "
            "off, keel at the still surface at t = 0; cases from `verification/cases/zhao_faltinsen/`: {}; dx = {}; {} OpenMP "
            "threads. The similarity window T = B tan(beta) / (pi V) is the time when Wagner's "
            "wetted half-width reaches the knuckle.",
            cl, dxl, opt.threads));
    res.notes.insert(
        res.notes.begin() + 1,
        fmt::format(
            "From sensors to Cp(zeta): zeta = (body_z + s sin beta) / (V t), Cp = p / (0.5 rho0 "
            "V^2). Each sensor reads on the face the way its case file says (sensors.reading; the "
            "cases here: Shepard, a convex average of the fluid pressures in reach). The run "
            "files also carry the linear reading (the weighted least-squares plane through the "
            "same pressures, evaluated on the face; Shepard where the fluid fills less than 80 % "
            "of a one-sided support); its pooled peak, L2 and lower-face figure stand beside the "
            "judged ones in the runs table and the Cp figure, not judged: on a wall moving at "
            "constant speed the true normal gradient of p is zero, so what the plane "
            "extrapolates is the particles' own gradient next to the wall. "
            "A reading is used only where its Shepard weight is >= {} (half of the ~0.5 of full "
            "one-sided support: below it the sensor is in the thin jet or in air). Readings in "
            "t in [{}, {}] T are pooled and averaged in zeta bins of {} (time averaging at fixed "
            "zeta "
            "removes the acoustic ringing of the weakly compressible fluid, which the self-similar "
            "flow does not have). Left out: t < {} T, which holds the first-contact acoustic spike "
            "(measured below, over t <= {} T) and the time when the wetted face spans only a few "
            "particles. Compared window: zeta from the keel to where the digitised curve, past its "
            "peak, falls below {} % of the peak (zeta {} at 30 deg, {} at 20 deg): beyond it lies "
            "the "
            "thin jet, thinner than one particle at every dx here, where both curves are near "
            "zero. "
            "Peak: the largest bin of the pooled profile. Force: F / (rho V^3 t) = (1 / tan beta) "
            "int Cp dzeta (both faces; on a face dx = V t dzeta / tan beta), the first bin held "
            "down to the keel. Collapse: instantaneous sensor profiles at t = 0.5, 0.7, 0.9 T, "
            "rms of their differences from their mean over the common zeta range up to the pooled "
            "peak, divided by the rms of the mean.",
            kMinSensorWeight, kPoolStart, kPoolEnd, kZetaBinWidth, kPoolStart, kSpikeEnd,
            100.0 * kJetFraction,
            [&] {
              for (const CaseResult& cr : cases)
                if (cr.c->deadrise_deg == 30.0 && cr.curve) return g3(cr.zeta_cut);
              return std::string("-");
            }(),
            [&] {
              for (const CaseResult& cr : cases)
                if (cr.c->deadrise_deg == 20.0 && cr.curve) return g3(cr.zeta_cut);
              return std::string("-");
            }()));
    res.notes.push_back(
        "References: peak table `reference_data/zhao_faltinsen_1993_similarity_peaks.csv` "
        "(Zhao & Faltinsen 1993, J. Fluid Mech. 246, as tabulated by Iafrati 2013, Table 1); "
        "digitised Cp(zeta) curves found on the reference search path (not carried by the "
        "project); "
        "Wagner's outer solution and the MLM (Korobkin 2004) computed by "
        "`verification/theory/wedge_theory.cpp`.");
    for (const std::string& p : provenance_notes) res.notes.push_back(p);
    bool any_reused = false;
    for (const CaseResult& cr : cases)
      for (const RunMeasure& m : cr.runs) any_reused = any_reused || m.reused;
    if (any_reused)
      res.notes.push_back(
          "Some runs were reused from earlier run files with the same resolved "
          "options (the runs table names their code version); their wall times are "
          "those recorded in the files, and the suite's wall time includes them.");
  }

  // Explain every failed verdict, metric by metric, with the numbers behind the likely cause.
  res.verdicts = book.finish();
  for (const CaseResult& cr : cases) {
    for (const RunMeasure& m : cr.runs) {
      if (!m.completed) continue;
      std::vector<std::string> failed;
      for (const Verdict& v : res.verdicts)
        if (!v.passed && v.case_name == cr.c->name + "/dx_" + m.label) {
          const std::string& n = v.metric;
          failed.push_back(n.substr(n.rfind('.') + 1));
        }
      if (failed.empty()) continue;
      const auto has = [&](const char* what) {
        return std::find(failed.begin(), failed.end(), what) != failed.end();
      };
      std::string list;
      for (const std::string& f : failed) list += (list.empty() ? "" : ", ") + f;
      std::string text =
          fmt::format("**{} at dx = {}: verdicts fail ({}).**", cr.c->name, m.label, list);
      if (cr.table_cp)
        text += fmt::format(
            " Pooled Cp_max {} is {:+.1f} % from the similarity peak {}, at zeta {} "
            "against {}{}.",
            g4(m.peak.cp), 100.0 * (m.peak.cp / *cr.table_cp - 1.0), g4(*cr.table_cp),
            g3(m.peak.zeta), g4(*cr.table_zeta),
            m.cmp ? fmt::format("; relative L2 of Cp(zeta) {}", g3(m.cmp->rel_l2)) : std::string());
      if (cr.table_cp && std::isfinite(m.peak_spread.std_error) && m.peak_spread.std_error > 0.0)
        text += fmt::format(
            " How well the pooled peak is known: read over {} sub-windows of {} T the peak bin "
            "ranges {} to {} (acoustic ringing); the standard error of the pooled mean is {} "
            "({:.1f} % of the similarity peak), so the deviation is {:.1f} standard errors.",
            m.peak_spread.count, (kPoolEnd - kPoolStart) / kSpreadWindows, g3(m.peak_spread.min),
            g3(m.peak_spread.max), g3(m.peak_spread.std_error),
            100.0 * m.peak_spread.std_error / *cr.table_cp,
            std::fabs(m.peak.cp - *cr.table_cp) / m.peak_spread.std_error);
      if (sound_speed_margin(cr.c0, m.largest_speed) < kSoundSpeedOverFlowSpeed)
        text += fmt::format(
            " Speed of sound: c0 = {} m/s is {} times the fastest fluid particle ({} m/s, in the "
            "jet); the thesis asks for at least {} (after (3.33)). What meeting it does (with "
            "deeper water as well) is in the case README, verification/cases/zhao_faltinsen.",
            g3(cr.c0), g3(sound_speed_margin(cr.c0, m.largest_speed)), g3(m.largest_speed),
            kSoundSpeedOverFlowSpeed);
      if (has("cp_max") || has("zeta_max") || has("cp_l2_rel")) {
        const double t_mid = 0.5 * (kPoolStart + kPoolEnd) * cr.T;
        const double h = 1.33 * m.dx;
        const double kernel_dzeta = 3.0 * h * std::sin(cr.beta) / (cr.V * t_mid);
        const std::string width =
            (cr.curve && cr.c->own_reference) ? g3(peak_fall_width(*cr.curve)) : std::string("-");
        text += fmt::format(
            " Peak and profile: the kernel support 3h = {} m along the face spans delta zeta = "
            "3h sin(beta) / (V t) = {} at the middle of the pooling window, against a similarity "
            "peak that falls to half its height within delta zeta = {} past it: the kernel averages "
            "the peak with the lower pressures around it along the face, and the jet root holds "
            "fewer particles than the support. (The acoustic cap 2 c0 / V = {} is {:.1f} x "
            "the peak: not the limit.)",
            g3(3.0 * h), g3(kernel_dzeta), width, g3(2.0 * cr.c0 / cr.V),
            2.0 * cr.c0 / cr.V / (cr.table_cp ? *cr.table_cp : mlm_peak(cr.beta).cp));
      }
      if (has("collapse_spread") || has("cp_max") || has("cp_l2_rel")) {
        // The instantaneous keel readings show the drift; the finite depth is the suspect.
        std::string keel;
        const bool rises = m.at_times.size() >= 2 && !m.at_times.front().cp.empty() &&
                           !m.at_times.back().cp.empty() &&
                           m.at_times.back().cp.front() > 1.05 * m.at_times.front().cp.front();
        for (std::size_t j = 0; j < m.at_times.size(); ++j)
          keel += fmt::format(
              "{}{} at {} T", j ? ", " : "",
              m.at_times[j].cp.empty() ? std::string("-") : g3(m.at_times[j].cp.front()),
              kCollapseTimes[j]);
        // Image of the wetted plate's far-field dipole in the tank bottom: extra pressure on the
        // body rho V c dc/dt / (2 H), i.e. delta Cp = c dc/dt / (H V^2) = pi^2 V t / (4 tan^2 b H).
        const auto depth_dcp = [&](double f) {
          return pi * pi * cr.V * f * cr.T / (4.0 * std::tan(cr.beta) * std::tan(cr.beta) * cr.H);
        };
        text += fmt::format(
            " Self-similarity: the keel sensor reads Cp {} (the similarity solution is constant in "
            "time){}. A suspect is the finite depth "
            "H = {} m of the tank, which the similarity solution takes as infinite: the "
            "image of the wetted plate's far-field dipole in the bottom adds about delta Cp = "
            "pi^2 V t / (4 tan^2(beta) H) to the face, {} at 0.5 T and {} at T (it grows as t, "
            "so it breaks the similarity), and with c0 = {} m/s it reaches the body only after "
            "the acoustic round trip 2 H / c0 = {} T.",
            keel, rises ? ": the pressures rise through the window" : "", g3(cr.H),
            g3(depth_dcp(0.5)), g3(depth_dcp(1.0)), g3(cr.c0), g3(2.0 * cr.H / cr.c0 / cr.T));
      }
      res.notes.push_back(text);
    }
  }
  // Fluid off the face: say how far, from the one-sided weight of the quintic kernel.
  for (const CaseResult& cr : cases)
    for (const RunMeasure& m : cr.runs) {
      if (!m.completed || !(m.contact < 0.30)) continue;
      // One-sided Shepard weight of the quintic kernel (h = 1.33 dx) against the distance of the
      // fluid's edge from the face, in dx (2-D quadrature of the kernel over the half-plane).
      const double gap[] = {0.0, 0.5, 1.0, 1.5, 2.0};
      const double weight[] = {0.500, 0.300, 0.143, 0.053, 0.014};
      double g = 2.0;
      for (int i = 0; i + 1 < 5; ++i)
        if (m.contact <= weight[i] && m.contact >= weight[i + 1])
          g = gap[i] +
              (gap[i + 1] - gap[i]) * (weight[i] - m.contact) / (weight[i] - weight[i + 1]);
      res.notes.push_back(fmt::format(
          "**{} at dx = {}: the fluid is off the wedge face.** The mean Shepard weight of the "
          "lower-face readings (zeta in [{}, {}], t in [{}, {}] T) is {}; a face in contact with "
          "the "
          "fluid gives 0.5 (0.30 with the fluid's edge dx/2 away, 0.14 at 1 dx), so the fluid's "
          "edge sits about {:.1f} dx = {:.0f} mm off the face. The face sensors then read the "
          "pressure of a fluid layer that does not touch the body, and the suite's Cp(zeta) and "
          "force from them are not the body's. This is a solver (boundary) defect, not a tolerance "
          "question: look at the pressure of the body particles on the face.",
          cr.c->name, m.label, kContactZetaLo, kContactZetaHi, kPoolStart, kPoolEnd, g3(m.contact),
          g, g * m.dx * 1000.0));
    }

  // Where a pooled peak is far from the similarity peak, say where it is.
  for (const CaseResult& cr : cases) {
    if (!cr.table_zeta) continue;
    for (const RunMeasure& m : cr.runs) {
      if (!m.completed || std::fabs(m.peak.zeta - *cr.table_zeta) <= 0.1) continue;
      const bool in_jet = cr.curve && cr.c->own_reference && m.peak.zeta > cr.zeta_cut;
      res.notes.push_back(fmt::format(
          "{} at dx = {}: the pooled peak (Cp {}) lies at zeta {}, {:+.3f} from the similarity "
          "peak "
          "at {}{}. Its Cp_max is the largest pressure of the profile wherever it is, so a verdict "
          "on Cp_max alone can pass with the peak in the wrong place; the zeta_max verdict (6 mm) "
          "and the profile figure show it.",
          cr.c->name, m.label, g4(m.peak.cp), g3(m.peak.zeta), m.peak.zeta - *cr.table_zeta,
          *cr.table_zeta,
          in_jet
              ? fmt::format(", beyond the compared window (zeta <= {}): in the jet region of the "
                            "similarity solution, where its Cp is near zero and the particle "
                            "jet is a few particles thick at most",
                            g3(cr.zeta_cut))
              : ""));
    }
  }
  if (!book.skipped().empty()) {
    std::string s = "Skipped for a missing reference (not verdicts, not failures):";
    for (const std::string& k : book.skipped()) s += "\n- `" + k + "`";
    res.notes.push_back(s);
  }
  // What the suite cost: this call, plus the recorded wall time of every run it reused.
  res.wall_seconds = clock.seconds();
  for (const CaseResult& cr : cases)
    for (const RunMeasure& m : cr.runs)
      if (m.reused) res.wall_seconds += m.wall;
  return res;
}

}  // namespace slamsph::verification
