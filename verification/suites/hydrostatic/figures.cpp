#include "verification/suites/hydrostatic/figures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <utility>

#include "verification/suites/hydrostatic/windows.hpp"

namespace slamsph::verification::hydrostatic {

namespace {

// Every `stride`-th sample of a time series (the figures need no more than a few hundred points).
Series thin_series(std::string label, const std::vector<double>& t, const std::vector<double>& v,
                   double scale, std::size_t max_points, std::string style = "lines") {
  Series s;
  s.label = std::move(label);
  s.style = std::move(style);
  const std::size_t stride = std::max<std::size_t>(1, (t.size() + max_points - 1) / max_points);
  for (std::size_t i = 0; i < t.size(); i += stride) {
    s.x.push_back(t[i]);
    s.y.push_back(v[i] * scale);
  }
  return s;
}

Figure figure(std::string name, std::string title, std::string xlabel, std::string ylabel) {
  Figure f;
  f.name = std::move(name);
  f.title = std::move(title);
  f.xlabel = std::move(xlabel);
  f.ylabel = std::move(ylabel);
  return f;
}

// The time-mean centreline profile of pressure and of its error, with rho0 g d and the band.
std::pair<Figure, Figure> profile_figures(const SuiteView& v) {
  const ResolutionRun& first = v.runs.front();
  Figure prof = figure("pressure_profile",
                       fmt::format("Time-mean pressure against depth at x = W/2 (t in [{}, {}] s)",
                                   v.plan.settle_time, v.end_time()),
                       "depth d = H - y [m]", "p_mean [kPa]");
  prof.caption = "Time-mean Shepard-probe pressure at 19 depths on the centreline, for every "
                 "resolution, and the hydrostatic line rho0 g d. The interior probes of the verdicts "
                 "lie a full support from the bottom and the surface; nearer, the one-sided "
                 "Shepard sum reads low (the pressure gradient over a truncated support).";
  Figure err = figure("pressure_error_profile", "Time-mean pressure error against depth at x = W/2",
                      "depth d = H - y [m]", "(p_mean - rho0 g d) / (rho0 g H)");
  err.caption = "The same profiles as error relative to rho0 g H, with the Done-when band "
                "+-0.02. The points nearest the bottom and the surface carry the Shepard "
                "truncation bias; the verdict probes are the interior ones (README).";
  Series theory;
  theory.label = "rho0 g d";
  theory.style = "lines";
  for (int k = 0; k <= kProfileDivisions; ++k) {
    const double d = first.H * k / kProfileDivisions;
    theory.x.push_back(d);
    theory.y.push_back(first.rho0 * first.g * d / 1000.0);
  }
  for (const ResolutionRun& r : v.runs) {
    Series s, e;
    s.label = e.label = run_name(r);
    s.style = e.style = "linespoints";
    for (std::size_t k = 0; k < r.profile_depth.size(); ++k) {
      const double mean = r.completed && r.profile_samples > 0
                              ? r.profile_sum[k] / static_cast<double>(r.profile_samples)
                              : kNaN;
      s.x.push_back(r.profile_depth[k]);
      s.y.push_back(mean * r.rho_g_H / 1000.0);
      e.x.push_back(r.profile_depth[k]);
      e.y.push_back(mean - r.profile_depth[k] / r.H);
    }
    prof.series.push_back(s);
    err.series.push_back(e);
  }
  prof.series.push_back(theory);
  err.series.push_back({"+0.02", {0.0, first.H}, {0.02, 0.02}, "lines"});
  err.series.push_back({"-0.02", {0.0, first.H}, {-0.02, -0.02}, "lines"});
  return {prof, err};
}

// The pressure error at the mid-depth probe: its history, and its rms per block of two periods.
std::pair<Figure, Figure> mid_probe_figures(const SuiteView& v) {
  const std::size_t mid = v.probes.size() / 2;
  const double period = v.acoustic_period(), ts = v.plan.settle_time;
  Figure hist = figure("pressure_error_history",
                       fmt::format("Instantaneous pressure error at {} (d = {} m)", v.probes[mid].name,
                                   g3(v.runs.front().H - v.probes[mid].y)),
                       "t [s]", "(p - rho0 g d) / (rho0 g H)");
  hist.caption = fmt::format(
      "The start-up pressure wave and the settled state at the mid-depth probe; the averaging "
      "window begins at t = {} s ({:.1f} acoustic periods 4 H / c0).",
      ts, ts / period);
  Figure ring = figure("pressure_ringing",
                       fmt::format("Acoustic ringing at {} (rms per {} s block)", v.probes[mid].name,
                                   g3(2.0 * period)),
                       "t [s] (block centre)", "rms (p - p_block mean) / (rho0 g H)");
  ring.logy = true;
  ring.caption = fmt::format(
      "Amplitude of the pressure oscillation at the mid-depth probe in consecutive blocks of two "
      "acoustic periods (2 x 4 H / c0 = {} s): a settling scheme shows it falling after the "
      "start-up wave, a scheme that pumps the acoustic mode shows it rising.",
      g3(2.0 * period));
  for (const ResolutionRun& r : v.runs) {
    if (r.probe_err.empty()) continue;
    hist.series.push_back(thin_series(run_name(r), r.t, r.probe_err[mid], 1.0, 800));
    Series rs;
    rs.label = run_name(r);
    rs.style = "linespoints";
    const double block = 2.0 * period;
    for (double lo = 0.0; lo + block <= r.reached + 1e-9; lo += block) {
      rs.x.push_back(lo + 0.5 * block);
      rs.y.push_back(window_rms(r.t, r.probe_err[mid], lo, lo + block));
    }
    ring.series.push_back(rs);
  }
  return {hist, ring};
}

Figure kinetic_energy_figure(const SuiteView& v) {
  const double T = v.end_time();
  Figure ke = figure("kinetic_energy", "Kinetic energy per unit mass against time", "t [s]",
                     "KE / (M g H)");
  ke.logy = true;
  ke.caption = fmt::format(
      "Kinetic energy of the fluid over its mass M and g H. The start-up acoustic wave (period "
      "4 H / c0 = {} s) rings down first; the growth verdict compares the mean over the last quarter "
      "[{}, {}] s with the quarter before.",
      g3(v.acoustic_period()), 0.75 * T, T);
  for (const ResolutionRun& r : v.runs)
    ke.series.push_back(thin_series(run_name(r), r.t, r.ke, 1.0 / (r.mass0 * r.g * r.H), 400));
  return ke;
}

// Surface level change and particle drift against time, in particle spacings.
std::pair<Figure, Figure> displacement_figures(const SuiteView& v) {
  Figure surf = figure("surface_level", "Free-surface level change against time", "t [s]",
                       "(level - level at t = 0) / dx");
  surf.caption = "Surface level: the mean over the interior columns (width dx, a support from the "
                 "side walls) of the highest fluid particle, in particle spacings; still water "
                 "keeps it at zero.";
  Figure drift = figure("particle_drift", "Particle drift against time", "t [s]",
                        "rms |r_i(t) - r_i(0)| / dx");
  drift.caption = "Root-mean-square displacement of the fluid particles from their start "
                  "positions (matched by id), in particle spacings.";
  for (const ResolutionRun& r : v.runs) {
    std::vector<double> lv;
    for (double l : r.level) lv.push_back((l - r.level.front()) / r.dx);
    surf.series.push_back(thin_series(run_name(r), r.t, lv, 1.0, 400));
    drift.series.push_back(thin_series(run_name(r), r.t, r.drift, 1.0, 400));
  }
  return {surf, drift};
}

Figure convergence_figure(const SuiteView& v) {
  Figure conv = figure("pressure_error_convergence", "Time-mean interior pressure error against dx",
                       "dx [m]", "|p_mean - rho0 g d| / (rho0 g H)");
  conv.logx = conv.logy = true;
  conv.caption = fmt::format(
      "Time-mean error at each interior probe over t in [{}, {}] s against dx, with the fitted "
      "order in each label; the Done-when bound 0.02 is the horizontal line. An order above zero "
      "means the error falls with resolution.",
      v.plan.settle_time, v.end_time());
  std::vector<double> dx;
  for (const ResolutionRun& r : v.runs) dx.push_back(r.dx);
  for (const ProbeOrder& o : v.orders)
    conv.series.push_back(
        {fmt::format("{} (d = {} m, p = {:.2f})", o.probe, g3(o.depth), o.order), dx, o.errors,
         "linespoints"});
  conv.series.push_back({"bound 0.02", {dx.back(), dx.front()}, {0.02, 0.02}, "lines"});
  return conv;
}

}  // namespace

std::vector<Figure> figures(const SuiteView& v) {
  const auto [prof, prof_err] = profile_figures(v);
  const auto [hist, ring] = mid_probe_figures(v);
  const auto [surf, drift] = displacement_figures(v);
  return {prof, prof_err, kinetic_energy_figure(v), hist, ring, surf, drift, convergence_figure(v)};
}

}  // namespace slamsph::verification::hydrostatic
