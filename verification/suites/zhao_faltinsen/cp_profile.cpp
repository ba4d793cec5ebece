#include "verification/suites/zhao_faltinsen/cp_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/run_record.hpp"
#include "verification/references/interpolation.hpp"

namespace slamsph::verification {

WedgeSensorData read_wedge_sensor_data(const std::string& run_file, double beta, double V,
                                       double rho0) {
  const RunRecord run(run_file);  // opened once for every column
  WedgeSensorData d;
  d.beta = beta;
  d.V = V;
  d.rho0 = rho0;
  d.arc = run.numbers("sensor_arc_lengths");
  d.time = run.series("time");
  d.body_z = run.series("body_z");
  d.force_y = run.series("body_force_y");
  for (std::size_t k = 0; k < d.arc.size(); ++k) {
    d.pressure.push_back(run.series("sensor_" + std::to_string(k)));
    d.weight.push_back(run.series("sensor_" + std::to_string(k) + "_weight"));
    // A wall_fit run carries both: the Shepard reading (the default) is the one shown beside it.
    for (const char* name : {"shepard", "linear"}) {
      const std::string column = "sensor_" + std::to_string(k) + "_" + name;
      if (!run.has_series(column)) continue;
      d.other.push_back(run.series(column));
      d.other_name = name;
      break;
    }
  }
  if (!d.other.empty() && d.other.size() != d.arc.size())
    throw std::runtime_error(run_file + ": a second reading for some sensors only");
  return d;
}

double sample_zeta(const WedgeSensorData& d, std::size_t k, std::size_t i) {
  return (d.body_z[i] + d.arc[k] * std::sin(d.beta)) / (d.V * d.time[i]);
}

double cp_of(const WedgeSensorData& d, double p) { return p / (0.5 * d.rho0 * d.V * d.V); }

bool usable(const WedgeSensorData& d, std::size_t k, std::size_t i, double min_weight) {
  return d.time[i] > 0.0 && std::isfinite(d.pressure[k][i]) && std::isfinite(d.weight[k][i]) &&
         d.weight[k][i] >= min_weight;
}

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

namespace {

// Mean, extremes and the standard error of the mean of independent values.
BinSpread spread_of(const std::vector<double>& means) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (means.empty()) return {nan, nan, nan, nan, 0};
  BinSpread b;
  b.count = static_cast<int>(means.size());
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

}  // namespace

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
  return spread_of(means);
}

BinSpread functional_spread_over_time(const std::vector<CpSample>& samples, double t_lo,
                                      double t_hi, int windows,
                                      const std::function<double(const CpProfile&)>& functional) {
  if (!(t_hi > t_lo) || windows < 1)
    throw std::invalid_argument("functional_spread_over_time: needs t_hi > t_lo, windows >= 1");
  const double span = (t_hi - t_lo) / windows;
  std::vector<std::vector<CpSample>> in(static_cast<std::size_t>(windows));
  for (const CpSample& s : samples) {
    if (s.t < t_lo || s.t > t_hi) continue;
    in[static_cast<std::size_t>(std::min(windows - 1, static_cast<int>((s.t - t_lo) / span)))]
        .push_back(s);
  }
  std::vector<double> values;
  for (const std::vector<CpSample>& w : in) {
    const CpProfile p = bin_by_zeta(w, -1.0, 2.0);
    if (p.zeta.empty()) continue;
    const double v = functional(p);
    if (std::isfinite(v)) values.push_back(v);
  }
  return spread_of(values);
}

BinSpread series_spread_over_time(const std::vector<double>& t, const std::vector<double>& v,
                                  double t_lo, double t_hi, int windows) {
  if (!(t_hi > t_lo) || windows < 1 || t.size() != v.size())
    throw std::invalid_argument("series_spread_over_time: needs t_hi > t_lo, windows >= 1, |t| = |v|");
  const double span = (t_hi - t_lo) / windows;
  std::vector<double> sum(static_cast<std::size_t>(windows), 0.0), n(sum.size(), 0.0);
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t_lo || t[i] > t_hi || !std::isfinite(v[i])) continue;
    const auto w = static_cast<std::size_t>(std::min(windows - 1, static_cast<int>((t[i] - t_lo) / span)));
    sum[w] += v[i];
    n[w] += 1.0;
  }
  std::vector<double> means;
  for (std::size_t w = 0; w < sum.size(); ++w)
    if (n[w] > 0.0) means.push_back(sum[w] / n[w]);
  return spread_of(means);
}

double band_mean(const CpProfile& p, double lo, double hi) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (p.zeta.empty() || !(hi > lo)) return nan;
  // The interpolant at z, held at its end values outside the profile.
  const auto value = [&](double z) {
    if (z <= p.zeta.front()) return p.cp.front();
    if (z >= p.zeta.back()) return p.cp.back();
    const auto it = std::upper_bound(p.zeta.begin(), p.zeta.end(), z);
    const std::size_t j = static_cast<std::size_t>(it - p.zeta.begin());
    const double w = (z - p.zeta[j - 1]) / (p.zeta[j] - p.zeta[j - 1]);
    return p.cp[j - 1] + w * (p.cp[j] - p.cp[j - 1]);
  };
  // Exact for the piecewise-linear interpolant: trapezoids between the band's ends and every
  // profile point inside it.
  std::vector<double> knots = {lo};
  for (double z : p.zeta)
    if (z > lo && z < hi) knots.push_back(z);
  knots.push_back(hi);
  double integral = 0.0;
  for (std::size_t i = 0; i + 1 < knots.size(); ++i)
    integral += 0.5 * (value(knots[i]) + value(knots[i + 1])) * (knots[i + 1] - knots[i]);
  return integral / (hi - lo);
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
    if (profile.zeta[i] <= zeta_hi &&
        (best == profile.cp.size() || profile.cp[i] > profile.cp[best]))
      best = i;
  if (best == profile.cp.size())
    throw std::invalid_argument("profile_peak: no point of the profile at or below the zeta limit");
  return {profile.cp[best], profile.zeta[best]};
}

ProfilePeak pooled_peak(const CpProfile& pooled, const std::vector<CpSample>& samples, double t_lo,
                        double t_hi, int windows, int min_windows, double zeta_hi) {
  std::size_t best = pooled.cp.size();
  for (std::size_t i = 0; i < pooled.cp.size(); ++i) {
    if (!(pooled.zeta[i] <= zeta_hi) || (best < pooled.cp.size() && pooled.cp[i] <= pooled.cp[best]))
      continue;
    if (bin_spread_over_time(samples, pooled.zeta[i], t_lo, t_hi, windows).count >= min_windows)
      best = i;
  }
  if (best == pooled.cp.size())
    throw std::invalid_argument(
        "pooled_peak: no bin at or below the zeta limit holds readings in enough sub-windows");
  return {pooled.cp[best], pooled.zeta[best]};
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

}  // namespace slamsph::verification
