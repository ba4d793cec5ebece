#include "verification/suites/rigid_body/figures.hpp"

namespace slamsph::verification::rigid_body {

Figure free_fall_figure(const FreeFallMeasure& m) {
  Figure f;
  f.name = "free_fall_error";
  f.title = "Free fall in an empty tank: keel position against g t^2 / 2";
  f.xlabel = "t [s]";
  f.ylabel = "error / dx";
  f.logy = true;
  f.series.push_back({"|y - (y0 - g t^2/2)| / dx", m.t, m.error_dx, "lines"});
  f.caption = "The body's position error stays at round-off: the predictor-corrector integrates "
              "a constant acceleration exactly.";
  return f;
}

Figure floating_figure(const FloatingMeasure& m) {
  Series z{"SPH keel depth below the initial level", {}, {}, "lines"};
  Series zt{"Archimedes: d - A_sub / W", {}, {}, "lines"};
  for (std::size_t k = 0; k < m.t.size(); k += 3) {
    z.x.push_back(m.t[k]);
    z.y.push_back(m.depth[k]);
    zt.x.push_back(m.t[k]);
    zt.y.push_back(m.settled);
  }
  Figure f;
  f.name = "archimedes_draft";
  f.title = "A wedge of 300 kg/m^3 released at the surface: draft against Archimedes";
  f.xlabel = "t [s]";
  f.ylabel = "draft [m]";
  f.series = {z, zt};
  f.caption = "The keel's depth below the initial still level; it should oscillate about, and "
              "settle at, the depth where the displaced water weighs as much as the body.";
  return f;
}

std::string floating_note(const FloatingMeasure& m, const FloatingValues& v) {
  return "Floating wedge: Archimedes draft " + format_significant(m.draft) +
         " m below the risen level, keel " + format_significant(m.settled) +
         " m below the initial level; SPH mean over the last 1.5 s " +
         format_significant(v.mean_depth) + " m; heave rms about it, last second against first: " +
         format_significant(v.last_rms / v.first_rms) + ".";
}

}  // namespace slamsph::verification::rigid_body
