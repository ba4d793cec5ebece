#include "verification/suites/free_fall/measure.hpp"

#include <cmath>

#include "solver/run.hpp"
#include "solver/run_record.hpp"

namespace slamsph::verification::free_fall {

FallRun run_body(const FreeFallOptions& o, const FallingBody& body) {
  const Scene scene = body_scene(o, body);
  RunOptions ro;
  ro.out_dir = o.run_dir.string();
  ro.threads = o.threads;
  const RunResult rr = run_scene(scene, ro);
  FallRun f;
  f.name = body.name;
  f.density = body.density;
  f.wall = rr.wall_seconds;
  f.steps = rr.steps;
  f.particles = static_cast<std::int64_t>(rr.particles);
  const RunRecord run(rr.run_file);
  f.mass = run.number("body_mass");
  f.t = run.series("time");
  f.z = run.series("body_z");
  for (double vy : run.series("body_vy")) f.v.push_back(-vy);
  for (int k = 0; k < scene.wedge->sensors.count; ++k)
    f.p.push_back(run.series("sensor_" + std::to_string(k)));
  if (!rr.completed) f.t.clear();
  return f;
}

double at_time(const std::vector<double>& t, const std::vector<double>& y, double when) {
  for (std::size_t k = 1; k < t.size(); ++k)
    if (t[k] >= when) {
      const double f = (when - t[k - 1]) / (t[k] - t[k - 1]);
      return y[k - 1] + f * (y[k] - y[k - 1]);
    }
  return std::nan("");
}

}  // namespace slamsph::verification::free_fall
