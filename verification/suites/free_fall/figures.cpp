#include "verification/suites/free_fall/figures.hpp"

#include <cmath>
#include <string>
#include <utility>

namespace slamsph::verification::free_fall {

namespace {

Figure figure(std::string name, std::string title, std::string xlabel, std::string ylabel,
              std::string caption) {
  Figure f;
  f.name = std::move(name);
  f.title = std::move(title);
  f.xlabel = std::move(xlabel);
  f.ylabel = std::move(ylabel);
  f.caption = std::move(caption);
  return f;
}

Series theory_series(std::string label, const std::vector<FreeFallState>& s, bool velocity) {
  Series out;
  out.label = std::move(label);
  for (const auto& x : s) {
    out.x.push_back(x.t);
    out.y.push_back(velocity ? x.velocity : -x.penetration);
  }
  out.style = "lines";
  return out;
}

// V0 + g t - V over the first 20 ms of the SPH run.
Series loss_series(std::string label, const std::vector<double>& t, const std::vector<double>& v,
                   double v0, double g) {
  Series s{std::move(label), {}, {}, "lines"};
  for (std::size_t k = 0; k < t.size() && t[k] <= kWindow; ++k) {
    s.x.push_back(t[k]);
    s.y.push_back(fluid_speed_loss(v0, g, t[k], v[k]));
  }
  return s;
}

Figure sensors_figure(const FallRun& truth) {
  Figure pr = figure("sensors", "Pressure at the sensors P1-P3 (true mass)", "t since contact [s]",
                     "p [kPa]",
                     "Shepard-interpolated fluid pressure at three points on the face (1/6, 3/6, "
                     "5/6 of its length from the keel).");
  for (std::size_t k = 0; k < truth.p.size(); ++k) {
    Series s{"P" + std::to_string(k + 1), truth.t, {}, "lines"};
    for (double p : truth.p[k]) s.y.push_back(p / 1000.0);
    pr.series.push_back(s);
  }
  return pr;
}

}  // namespace

std::vector<Figure> figures(const Scene& base, const std::vector<TheoryComparison>& compared,
                            const FallRun& true_mass) {
  const double g = std::abs(base.gravity), V = base.wedge->motion.velocity;
  Figure vel = figure("velocity", "Downward speed of the falling wedge", "t since contact [s]",
                      "V [m/s]",
                      "SPH against momentum theory for both masses; the exact similarity "
                      "solution's force lies between von Kármán's and Wagner's.");
  Figure disp = figure("displacement", "Keel height above the still surface", "t since contact [s]",
                       "z_keel [m]", "Keel height; negative below the still surface.");
  Figure close = figure("velocity_closeup",
                        "The first 20 ms: fluid share of the speed change, V0 + g t - V",
                        "t since contact [s]", "V0 + g t - V [m/s]",
                        "The water's share of the speed change in the first 20 ms, which the "
                        "verdicts judge.");
  for (const TheoryComparison& c : compared) {
    const FallRun& f = *c.run;
    vel.series.push_back({"SPH, " + f.name, f.t, f.v, "lines"});
    vel.series.push_back(theory_series("momentum theory (Wagner), " + f.name, c.wagner, true));
    vel.series.push_back(theory_series("momentum theory (von Kármán), " + f.name, c.von_karman, true));
    disp.series.push_back({"SPH, " + f.name, f.t, f.z, "lines"});
    disp.series.push_back(theory_series("momentum theory (Wagner), " + f.name, c.wagner, false));
    close.series.push_back(loss_series("SPH, " + f.name, f.t, f.v, c.v0, g));
    Series cw{"Wagner, " + f.name, {}, {}, "lines"}, ck{"von Kármán, " + f.name, {}, {}, "lines"};
    // Both theories share their output times; the window is Wagner's.
    for (std::size_t k = 0; k < c.wagner.size() && c.wagner[k].t <= kWindow; ++k) {
      cw.x.push_back(c.wagner[k].t);
      cw.y.push_back(fluid_speed_loss(V, g, c.wagner[k].t, c.wagner[k].velocity));
      ck.x.push_back(c.von_karman[k].t);
      ck.y.push_back(fluid_speed_loss(V, g, c.von_karman[k].t, c.von_karman[k].velocity));
    }
    close.series.push_back(cw);
    close.series.push_back(ck);
  }
  return {vel, disp, close, sensors_figure(true_mass)};
}

Table runs_table(const std::vector<TheoryComparison>& compared) {
  Table cost;
  cost.title = "Runs";
  cost.header = {"run", "body density [kg/m^3]", "mass [kg/m]", "particles", "steps", "wall [s]"};
  for (const TheoryComparison& c : compared) {
    const FallRun& f = *c.run;
    cost.rows.push_back({f.name, format_significant(f.density), format_significant(f.mass),
                         std::to_string(f.particles), std::to_string(f.steps),
                         format_significant(f.wall)});
  }
  return cost;
}

std::vector<std::string> notes(const FreeFallOptions& o, const Scene& base,
                               const std::vector<TheoryComparison>& compared) {
  std::vector<std::string> out;
  out.push_back(
      "Case " + o.case_file.filename().string() + ": deadrise " +
      format_significant(base.wedge->geometry.deadrise_deg) + "°, breadth " +
      format_significant(base.wedge->geometry.breadth) + " m, water " +
      format_significant(base.tank.water_depth) + " m deep, entry speed " +
      format_significant(base.wedge->motion.velocity) + " m/s (a " +
      format_significant(base.wedge->motion.velocity * base.wedge->motion.velocity / (2.0 * std::abs(base.gravity))) +
      " m drop), dx = " +
      format_significant(base.dx) + " m. Two runs: the body at the water's density, as the "
      "thesis has it, and at its true density " + format_significant(o.true_density) +
      " kg/m^3; both vertical only.");
  for (const TheoryComparison& c : compared) {
    const std::string& name = c.run->name;
    if (!o.judge_decay)
      out.push_back(name + ": not judged at this resolution (dx = " + format_significant(base.dx) +
                    " m: the keel is only " +
                    format_significant(base.wedge->motion.velocity * kWindow / base.dx) +
                    " spacings deep after 20 ms, and the first-contact impulse of a few "
                    "particles dominates); band position " + format_significant(c.band) +
                    " (0 von Kármán, 1 Wagner).");
    out.push_back(name + ": speed lost to the water in the first 20 ms (V0 + g t - V): SPH " +
                  format_significant(c.loss_sph) + " m/s; momentum theory " +
                  format_significant(c.loss_von_karman) + " (von Kármán) to " +
                  format_significant(c.loss_wagner) + " m/s (Wagner).");
  }
  if (compared.size() == 2) {
    const MassEffect m = mass_effect(compared);
    out.push_back("Speed loss of the water-density body over the true-mass body: SPH " +
                  format_significant(m.sph) + ", momentum theory " + format_significant(m.theory) +
                  ": the thesis' density assumption spoils the kinematics by that factor.");
  }
  return out;
}

}  // namespace slamsph::verification::free_fall
