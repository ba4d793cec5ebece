#include "verification/suites/free_fall_suite.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "solver/run.hpp"
#include "solver/run_file.hpp"
#include "solver/scene.hpp"
#include "solver/version.hpp"
#include "solver/wedge_geometry.hpp"
#include "verification/theory/momentum_theory.hpp"
#include "verification/metrics/norms.hpp"
#include "verification/references/reference_curve.hpp"
#include "verification/references/search_path.hpp"
#include "verification/suites/common/suite_support.hpp"

namespace slamsph::verification {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kWindow = 0.02;  // the first 20 ms after contact

struct FallRun {
  std::string name;
  double density = 0.0, mass = 0.0;
  std::vector<double> t, z, v;            // keel height above the still surface, downward speed
  std::vector<std::vector<double>> p;     // sensors
  double wall = 0.0;
  std::int64_t steps = 0, particles = 0;
};

double at_time(const std::vector<double>& t, const std::vector<double>& y, double when) {
  for (std::size_t k = 1; k < t.size(); ++k)
    if (t[k] >= when) {
      const double f = (when - t[k - 1]) / (t[k] - t[k - 1]);
      return y[k - 1] + f * (y[k] - y[k - 1]);
    }
  return std::nan("");
}

FallRun run_variant(const FreeFallOptions& o, const std::string& name, double density) {
  std::vector<std::string> sets = o.overrides;
  char buf[64];
  std::snprintf(buf, sizeof buf, "motion.body_density=%.17g", density);
  sets.push_back(buf);
  sets.push_back("scene.name=\"free_fall_" + name + o.label + "\"");
  const Scene scene = load_scene(o.case_file.string(), sets);
  RunOptions ro;
  ro.out_dir = o.run_dir.string();
  ro.threads = o.threads;
  const RunResult rr = run_scene(scene, ro);
  FallRun f;
  f.name = name;
  f.density = density;
  f.wall = rr.wall_seconds;
  f.steps = rr.steps;
  f.particles = static_cast<std::int64_t>(rr.particles);
  f.mass = RunFileReader::double_attribute(rr.run_file, "body_mass");
  f.t = RunFileReader::series(rr.run_file, "time");
  f.z = RunFileReader::series(rr.run_file, "body_z");
  for (double vy : RunFileReader::series(rr.run_file, "body_vy")) f.v.push_back(-vy);
  for (int k = 0; k < scene.sensors.count; ++k)
    f.p.push_back(RunFileReader::series(rr.run_file, "sensor_" + std::to_string(k)));
  if (!rr.completed) f.t.clear();  // a failed run gives no kinematics to judge
  return f;
}

// The fluid's share of the speed change: V0 + g t - V(t) (gravity's part removed).
double fluid_speed_loss(double v0, double g, double t, double v) { return v0 + g * t - v; }

}  // namespace

std::vector<std::string> zhirong_reference_files(double deadrise_deg) {
  char d[32];
  std::snprintf(d, sizeof d, "%.1fdeg", deadrise_deg);
  std::vector<std::string> out;
  for (const char* q : {"displacement", "velocity", "p1", "p2", "p3"})
    out.push_back(std::string("zhirong_2016_") + d + "_" + q + ".csv");
  return out;
}

SuiteResults run_free_fall_suite(const std::filesystem::path& metrics_file,
                                 const FreeFallOptions& o) {
  suites::WallClock clock;
  suites::MetricBook book(metrics_file);
  SuiteResults r;
  r.suite = "free_fall";
  r.title = "Free fall with fluid-solid interaction: wedge of 37.3 degrees into 0.5 m of water";
  r.code_version = code_version();

  const Scene base = load_scene(o.case_file.string(), o.overrides);
  const double rho = base.fluid.rho0, g = std::abs(base.gravity);
  const double beta = base.wedge.deadrise_deg * kPi / 180.0;
  const WedgeOutline outline = wedge_outline(base.wedge);
  r.notes.push_back(
      "Case " + o.case_file.filename().string() + ": deadrise " +
      format_significant(base.wedge.deadrise_deg) + "°, breadth " +
      format_significant(base.wedge.breadth) + " m, water " +
      format_significant(base.tank.water_depth) + " m deep, entry speed " +
      format_significant(base.motion.velocity) + " m/s (a 0.324 m drop), dx = " +
      format_significant(base.dx) + " m. Two runs: the body at the water's density, as the "
      "thesis has it, and at its true density " + format_significant(o.true_density) +
      " kg/m^3; both vertical only.");

  const FallRun thesis = run_variant(o, "thesis_density", rho);
  const FallRun truth = run_variant(o, "true_mass", o.true_density);

  // Momentum theory for each mass: Wagner's wetted width (an upper bound on the force of the
  // exact similarity solution) and von Kármán's (a lower bound).
  auto theory = [&](double mass, WettedWidth w) {
    FreeFallParameters p;
    p.width = w;
    p.mass = mass;
    p.deadrise = beta;
    p.rho = rho;
    p.entry_speed = base.motion.velocity;
    p.gravity = g;
    p.half_breadth = outline.right_knuckle.x;
    return momentum_theory_free_fall(p, base.run.end_time, 2e-4);
  };
  Figure vel;
  vel.name = "velocity";
  vel.title = "Downward speed of the falling wedge";
  vel.xlabel = "t since contact [s]";
  vel.ylabel = "V [m/s]";
  Figure disp;
  disp.name = "displacement";
  disp.title = "Keel height above the still surface";
  disp.xlabel = "t since contact [s]";
  disp.ylabel = "z_keel [m]";
  Figure close;
  close.name = "velocity_closeup";
  close.title = "The first 20 ms: fluid share of the speed change, V0 + g t - V";
  close.xlabel = "t since contact [s]";
  close.ylabel = "V0 + g t - V [m/s]";
  Table cost;
  cost.title = "Runs";
  cost.header = {"run", "body density [kg/m^3]", "mass [kg/m]", "particles", "steps", "wall [s]"};

  std::vector<double> ratio_sph, ratio_theory;
  for (const FallRun* f : {&thesis, &truth}) {
    const std::string c = f->name;
    if (f->t.size() < 3) {
      if (o.judge_decay) book.record(c, "decay_within_momentum_bounds", std::nan(""));
      continue;
    }
    cost.rows.push_back({c, format_significant(f->density), format_significant(f->mass),
                         std::to_string(f->particles), std::to_string(f->steps),
                         format_significant(f->wall)});
    const auto wag = theory(f->mass, WettedWidth::Wagner);
    const auto vk = theory(f->mass, WettedWidth::VonKarman);
    auto series_of = [](const std::vector<FreeFallState>& s, bool velocity) {
      Series out;
      for (const auto& x : s) {
        out.x.push_back(x.t);
        out.y.push_back(velocity ? x.velocity : -x.penetration);
      }
      out.style = "lines";
      return out;
    };
    Series sv{"SPH, " + c, f->t, f->v, "lines"};
    vel.series.push_back(sv);
    Series sw = series_of(wag, true);
    sw.label = "momentum theory (Wagner), " + c;
    vel.series.push_back(sw);
    Series sk = series_of(vk, true);
    sk.label = "momentum theory (von Kármán), " + c;
    vel.series.push_back(sk);
    disp.series.push_back({"SPH, " + c, f->t, f->z, "lines"});
    Series dw = series_of(wag, false);
    dw.label = "momentum theory (Wagner), " + c;
    disp.series.push_back(dw);

    const double v0 = f->v.front();
    const double loss_sph = fluid_speed_loss(v0, g, kWindow, at_time(f->t, f->v, kWindow));
    auto theory_loss = [&](const std::vector<FreeFallState>& s) {
      std::vector<double> tt, vv;
      for (const auto& x : s) tt.push_back(x.t), vv.push_back(x.velocity);
      return fluid_speed_loss(base.motion.velocity, g, kWindow, at_time(tt, vv, kWindow));
    };
    const double loss_w = theory_loss(wag), loss_k = theory_loss(vk);
    // Where the SPH speed loss falls in the band von Kármán (0) .. Wagner (1).
    const double band = (loss_sph - loss_k) / (loss_w - loss_k);
    if (o.judge_decay) book.record(c, "decay_within_momentum_bounds", band);
    else
      r.notes.push_back(c + ": not judged at this resolution (dx = " + format_significant(base.dx) +
                        " m: the keel is only " + format_significant(base.motion.velocity * kWindow / base.dx) +
                        " spacings deep after 20 ms, and the first-contact impulse of a few "
                        "particles dominates); band position " + format_significant(band) +
                        " (0 von Kármán, 1 Wagner).");
    r.notes.push_back(c + ": speed lost to the water in the first 20 ms (V0 + g t - V): SPH " +
                      format_significant(loss_sph) + " m/s; momentum theory " +
                      format_significant(loss_k) + " (von Kármán) to " +
                      format_significant(loss_w) + " m/s (Wagner).");
    ratio_sph.push_back(loss_sph);
    ratio_theory.push_back(loss_w);
    Series cl{"SPH, " + c, {}, {}, "lines"};
    for (std::size_t k = 0; k < f->t.size() && f->t[k] <= kWindow; ++k) {
      cl.x.push_back(f->t[k]);
      cl.y.push_back(fluid_speed_loss(v0, g, f->t[k], f->v[k]));
    }
    close.series.push_back(cl);
    Series cw{"Wagner, " + c, {}, {}, "lines"}, ck{"von Kármán, " + c, {}, {}, "lines"};
    for (std::size_t k = 0; k < wag.size() && wag[k].t <= kWindow; ++k) {
      cw.x.push_back(wag[k].t);
      cw.y.push_back(fluid_speed_loss(base.motion.velocity, g, wag[k].t, wag[k].velocity));
      ck.x.push_back(vk[k].t);
      ck.y.push_back(fluid_speed_loss(base.motion.velocity, g, vk[k].t, vk[k].velocity));
    }
    close.series.push_back(cw);
    close.series.push_back(ck);
  }
  // The lighter (thesis) body loses more speed; momentum theory says by about the mass ratio.
  if (ratio_sph.size() == 2) {
    const double sph = ratio_sph[0] / ratio_sph[1], th = ratio_theory[0] / ratio_theory[1];
    book.record("thesis density against true mass", "mass_effect_ratio_error", std::abs(sph / th - 1.0));
    r.notes.push_back("Speed loss of the water-density body over the true-mass body: SPH " +
                      format_significant(sph) + ", momentum theory " + format_significant(th) +
                      ": the thesis' density assumption spoils the kinematics by that factor.");
  } else {
    book.record("thesis density against true mass", "mass_effect_ratio_error", std::nan(""));
  }
  vel.caption = "SPH against momentum theory for both masses; the exact similarity solution's "
                "force lies between von Kármán's and Wagner's.";
  disp.caption = "Keel height; negative below the still surface.";
  close.caption = "The water's share of the speed change in the first 20 ms, which the verdicts judge.";
  r.figures = {vel, disp, close};

  Figure pr;
  pr.name = "sensors";
  pr.title = "Pressure at the sensors P1-P3 (true mass)";
  pr.xlabel = "t since contact [s]";
  pr.ylabel = "p [kPa]";
  for (std::size_t k = 0; k < truth.p.size(); ++k) {
    Series s{"P" + std::to_string(k + 1), truth.t, {}, "lines"};
    for (double p : truth.p[k]) s.y.push_back(p / 1000.0);
    pr.series.push_back(s);
  }
  pr.caption = "Shepard-interpolated fluid pressure at three points on the face (1/6, 3/6, 5/6 of "
               "its length from the keel).";
  r.figures.push_back(pr);
  r.tables.push_back(cost);

  // Zhirong et al. (2016): compared when the user supplies digitised curves (time [s], value).
  ReferenceSearchPath path = ReferenceSearchPath::standard();
  for (const auto& d : o.reference_dirs) path.add_directory(d);
  Table zt;
  zt.title = "Zhirong et al. (2016) drop test (user-supplied curves)";
  zt.header = {"file", "quantity", "points used", "L2 [abs]", "L2 [rel]", "Linf [abs]"};
  const auto files = zhirong_reference_files(base.wedge.deadrise_deg);
  const std::vector<std::string> quantities = {"displacement", "velocity", "p1", "p2", "p3"};
  for (std::size_t q = 0; q < files.size(); ++q) {
    const auto found = path.find(files[q]);
    if (!found) {
      r.notes.push_back(path.not_available_message(files[q]));
      continue;
    }
    const ReferenceCurve ref = read_reference_curve(*found);
    std::vector<double> y;
    if (q == 0) y = truth.z;
    else if (q == 1) y = truth.v;
    else if (q - 2 < truth.p.size()) y = truth.p[q - 2];
    if (y.empty()) continue;
    const CurveComparison cmp = compare_to_reference(truth.t, y, ref);
    zt.rows.push_back({files[q], quantities[q], std::to_string(cmp.n_used),
                       format_significant(cmp.l2), format_significant(cmp.rel_l2),
                       format_significant(cmp.linf)});
  }
  if (!zt.rows.empty()) r.tables.push_back(zt);

  r.verdicts = book.finish();
  r.wall_seconds = clock.seconds();
  return r;
}

}  // namespace slamsph::verification
