// run_scene on a small still tank and a short wedge entry: what the run file says about the run,
// its declared attributes and columns against README.md, and when a run file is reused.
#include "solver/run.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "solver/run_attributes.hpp"
#include "solver/run_file.hpp"
#include "solver/run_record.hpp"
#include "solver/scene.hpp"
#include "solver/scene_physics.hpp"
#include "solver/series_columns.hpp"
#include "solver/simulation.hpp"

#ifndef SLAMSPH_SOURCE_DIR
#error "SLAMSPH_SOURCE_DIR must name the repository root"
#endif

using namespace slamsph;
namespace fs = std::filesystem;

TEST(RunScene, RecordsTheFastestParticleAndTheLargestDensityDeviation) {
  const double dx = 0.05, H = 0.5, g = 9.81;
  const Scene scene = load_scene(std::string(SLAMSPH_SOURCE_DIR) + "/cases/still_water_tank.toml",
                                 {"scene.name=run_summary", "geometry.dx=0.05",
                                  "geometry.tank_width=1.0", "geometry.tank_height=1.0",
                                  "geometry.water_depth=0.5", "run.end_time=0.05",
                                  "output.snapshot_interval=0", "output.series_every=3",
                                  "probes=[]"});
  RunOptions options;
  options.out_dir = (fs::path(::testing::TempDir()) / "slamsph_run_summary").string();
  const RunResult r = run_scene(scene, options);
  ASSERT_TRUE(r.completed) << r.diagnosis;

  // The summary is the extreme of the recorded rows, exactly.
  const std::vector<double> speed = RunFileReader::series(r.run_file, "max_speed");
  const std::vector<double> dev = RunFileReader::series(r.run_file, "max_density_deviation");
  EXPECT_EQ(r.largest_fluid_speed, *std::max_element(speed.begin(), speed.end()));
  EXPECT_EQ(r.largest_density_deviation, *std::max_element(dev.begin(), dev.end()));
  EXPECT_EQ(RunFileReader::double_attribute(r.run_file, "largest_fluid_speed"), r.largest_fluid_speed);
  EXPECT_EQ(RunFileReader::double_attribute(r.run_file, "largest_density_deviation"),
            r.largest_density_deviation);
  EXPECT_EQ(r.sound_speed, resolve(scene).sound_speed);
  EXPECT_EQ(RunFileReader::double_attribute(r.run_file, "sound_speed_over_largest_speed"),
            r.sound_speed / r.largest_fluid_speed);

  // Still water starts hydrostatic (Tait, |rho / rho0 - 1| = p / (rho0 c0^2) to first order): the
  // deepest fluid particle, dx/2 above the floor, deviates by g (H - dx/2) / c0^2, and the deepest
  // of the four wall layers, whose pressure is extrapolated with the hydrostatic head, by at most
  // g (H + 4 dx) / c0^2. 5 % either way for the second-order Tait term and the start-up motion.
  const double c2 = resolve(scene).sound_speed * resolve(scene).sound_speed;
  EXPECT_GE(r.largest_density_deviation, 0.95 * g * (H - 0.5 * dx) / c2);
  EXPECT_LE(r.largest_density_deviation, 1.05 * g * (H + 4.0 * dx) / c2);
  // The water hardly moves: the thesis's c0 rule holds many times over.
  EXPECT_GT(sound_speed_margin(r), 10.0 * kSoundSpeedOverFlowSpeed);
  fs::remove_all(options.out_dir);
}

TEST(RunScene, SoundSpeedMarginWithoutMotionIsInfinite) {
  RunResult r;
  r.sound_speed = 20.0;
  EXPECT_EQ(sound_speed_margin(r), std::numeric_limits<double>::infinity());
  r.largest_fluid_speed = 4.0;
  EXPECT_EQ(sound_speed_margin(r), 5.0);
}

TEST(RunScene, EstimatedParticlesMatchWhatTheSceneBuilds) {
  // The tank's lattice is counted exactly; a full wedge is its outline's area in dx^2, against
  // rings of particles about dx apart: within 2 % of the body's count at 20 mm, and the body is
  // a few percent of the whole.
  const std::string dir = std::string(SLAMSPH_SOURCE_DIR);
  const Scene tank = load_scene(dir + "/cases/still_water_tank.toml", {"geometry.dx=0.02"});
  EXPECT_EQ(estimated_particles(tank), static_cast<double>(Simulation(tank).particles().size()));
  for (const char* deadrise : {"wedge.deadrise_deg=30", "wedge.deadrise_deg=10", "wedge.deadrise_deg=70"}) {
    const Scene wedge = load_scene(dir + "/verification/cases/zhao_faltinsen/wedge_30deg.toml",
                                   {"geometry.dx=0.02", deadrise});
    const Simulation sim(wedge);
    const auto built = static_cast<double>(sim.particles().size());
    const auto body = static_cast<double>(sim.particles().count(Phase::Solid));
    EXPECT_NEAR(estimated_particles(wedge), built, 0.02 * body + 1.0) << deadrise;
  }
}

namespace {

const std::string kSource = SLAMSPH_SOURCE_DIR;

// A still tank of a few hundred particles, run for a few steps.
Scene small_tank(const std::string& name, std::vector<std::string> extra = {}) {
  std::vector<std::string> sets{"scene.name=" + name, "geometry.dx=0.05",
                                "geometry.tank_width=1.0", "geometry.tank_height=1.0",
                                "geometry.water_depth=0.5", "run.end_time=0.01",
                                "output.snapshot_interval=0",
                                "probes=[{name = \"floor\", x = 0.5, y = 0.1}]"};
  sets.insert(sets.end(), extra.begin(), extra.end());
  return load_scene(kSource + "/cases/still_water_tank.toml", sets);
}

std::string temp_dir(const std::string& name) {
  return (fs::path(::testing::TempDir()) / ("slamsph_" + name)).string();
}

// The (name, unit) rows of the README table that follows the line starting with `intro`.
std::vector<std::pair<std::string, std::string>> readme_table(const std::string& intro) {
  std::ifstream in(kSource + "/README.md");
  std::string line;
  while (std::getline(in, line) && line.rfind(intro, 0) != 0) {
  }
  std::vector<std::pair<std::string, std::string>> rows;
  const std::regex row(R"(^\| `([^`]+)` \| ([^|]*?) *\|)");
  bool in_table = false;
  while (std::getline(in, line)) {
    if (line.rfind("|", 0) != 0) {
      if (in_table) break;
      continue;
    }
    in_table = true;
    std::smatch m;
    if (std::regex_search(line, m, row)) rows.emplace_back(m[1], m[2]);
  }
  return rows;
}

// Every attribute the declarations name for a run (with or without a body), as a set.
std::set<std::string> declared_attributes(bool body) {
  std::set<std::string> names;
  for (const RunAttribute& a : run_attributes())
    if ((body && a.scope == RunAttribute::Scope::WithBody) || a.scope == RunAttribute::Scope::EveryRun)
      names.insert(a.name);
  return names;
}

}  // namespace

TEST(RunRecordLayout, ReadmeListsTheDeclaredSeriesColumns) {
  std::vector<std::pair<std::string, std::string>> declared;
  for (const ColumnFamily& f : series_families())
    for (const ColumnSpec& c : f.columns) declared.emplace_back(c.name, c.unit);
  EXPECT_EQ(readme_table("Series columns"), declared);
}

TEST(RunRecordLayout, ReadmeListsTheDeclaredRootAttributes) {
  std::vector<std::pair<std::string, std::string>> declared;
  for (const RunAttribute& a : run_attributes()) declared.emplace_back(a.name, a.unit);
  EXPECT_EQ(readme_table("Root attributes"), declared);
}

TEST(RunRecordLayout, OptionsHashIsFnv1a64) {
  // The published FNV-1a 64 values of "" (the offset basis) and "a".
  EXPECT_EQ(options_hash(""), "cbf29ce484222325");
  EXPECT_EQ(options_hash("a"), "af63dc4c8601ec8c");
}

TEST(RunRecordLayout, CaseFileIsRecordedWithoutAnAbsolutePath) {
  EXPECT_EQ(recorded_case_path("cases/still_water_tank.toml"), "cases/still_water_tank.toml");
  EXPECT_EQ(recorded_case_path((fs::current_path() / "a" / "b.toml").string()), "a/b.toml");
  EXPECT_EQ(recorded_case_path("/nowhere/else/b.toml"), fs::current_path() == "/" ? "nowhere/else/b.toml" : "b.toml");
}

TEST(RunRecordLayout, TankRunWritesTheDeclaredAttributesAndDerivedNumbers) {
  const Scene scene = small_tank("record_tank", {"output.series_every=2"});
  RunOptions options;
  options.out_dir = temp_dir("record_tank");
  const RunResult r = run_scene(scene, options);
  ASSERT_TRUE(r.completed) << r.diagnosis;
  const RunRecord run(r.run_file);
  const std::vector<std::string> names = run.attribute_names();
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()), declared_attributes(false));

  const double c0 = resolve(scene).sound_speed;
  EXPECT_EQ(run.number("sound_speed"), c0);
  EXPECT_EQ(run.number("tait_b"), scene.fluid.rho0 * c0 * c0 / scene.fluid.gamma);
  EXPECT_EQ(run.number("first_dt"), Simulation(scene).initial_dt());
  EXPECT_EQ(run.number("entry_speed"), 0.0);
  EXPECT_EQ(run.number("contact_delay_s"), 0.0);
  EXPECT_EQ(run.integer("particles"), static_cast<std::int64_t>(r.particles));
  EXPECT_FALSE(fs::path(run.text("case_file")).is_absolute());
  EXPECT_EQ(fs::path(run.text("case_file")).filename(), "still_water_tank.toml");
  EXPECT_EQ(run.text("resolved_options_hash"), resolved_options_hash(scene));

  // The probes of the case are columns after the seven of every run; rows every 2 steps and
  // at the end.
  std::vector<std::string> columns{"time", "dt", "kinetic_energy", "fluid_mass",
                                   "max_density_deviation", "max_speed", "free_surface_particles"};
  for (const Probe& p : scene.probes) columns.push_back("probe_" + p.name);
  EXPECT_EQ(run.series_columns(), columns);
  EXPECT_EQ(run.series("time").size(), static_cast<std::size_t>(1 + (r.steps + 1) / 2));

  // The scene restored from the run file is the scene that ran.
  const Scene restored = run.scene();
  EXPECT_EQ(restored.resolved_options(), scene.resolved_options());
  EXPECT_EQ(restored.source_path, r.run_file);
  fs::remove_all(options.out_dir);
}

TEST(RunRecordLayout, WedgeRunWritesBodyAttributesAndSensorColumns) {
  // A few steps of the 30 deg entry at a coarse spacing, sensors read linearly so that the
  // Shepard reading is the one beside them.
  const Scene scene = load_scene(kSource + "/verification/cases/zhao_faltinsen/wedge_30deg.toml",
                                 {"scene.name=record_wedge", "geometry.dx=0.04", "run.end_time=0.002",
                                  "output.snapshot_interval=0", "output.series_every=1",
                                  "sensors.count=4", "sensors.reading=\"linear\"", "probes=[]"});
  RunOptions options;
  options.out_dir = temp_dir("record_wedge");
  const RunResult r = run_scene(scene, options);
  ASSERT_TRUE(r.completed) << r.diagnosis;
  const RunRecord run(r.run_file);
  const std::vector<std::string> names = run.attribute_names();
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()), declared_attributes(true));

  const Simulation sim(scene);
  std::vector<double> arcs;
  for (const FaceSensor& f : sim.body()->sensors) arcs.push_back(f.arc);
  ASSERT_EQ(arcs.size(), 4u);
  EXPECT_EQ(run.numbers("sensor_arc_lengths"), arcs);
  EXPECT_EQ(RunFileReader::doubles_attribute(r.run_file, "sensor_arc_lengths"), arcs);
  EXPECT_EQ(run.number("entry_speed"), resolve(scene).entry_speed);
  EXPECT_EQ(run.number("contact_delay_s"), resolve(scene).contact_delay);

  std::vector<std::string> columns{"time", "dt", "kinetic_energy", "fluid_mass",
                                   "max_density_deviation", "max_speed", "free_surface_particles",
                                   "body_z", "body_vy", "body_force_x", "body_force_y", "body_theta"};
  for (int k = 0; k < 4; ++k) {
    const std::string c = "sensor_" + std::to_string(k);
    for (const std::string& name : {c, c + "_weight", c + "_shepard"}) columns.push_back(name);
  }
  EXPECT_EQ(run.series_columns(), columns);
  EXPECT_EQ(SeriesLayout(sim).names(), columns);
  // Constant velocity from contact: the keel is V t below the still surface, to rounding.
  const std::vector<double> t = run.series("time"), z = run.series("body_z");
  ASSERT_EQ(t.size(), z.size());
  for (std::size_t i = 0; i < t.size(); ++i)
    EXPECT_NEAR(z[i], -scene.wedge->motion.velocity * t[i], 1e-12) << "row " << i;
  fs::remove_all(options.out_dir);
}

TEST(RunReuse, KeyedOnTheHashOfTheResolvedOptions) {
  RunOptions options;
  options.out_dir = temp_dir("reuse");
  const Scene scene = small_tank("reuse");
  const RunResult r = run_scene(scene, options);
  ASSERT_TRUE(r.completed) << r.diagnosis;
  EXPECT_TRUE(reusable_run_file(r.run_file, scene));
  // The same case again with one more override that sets what it had: the same resolved options.
  EXPECT_TRUE(reusable_run_file(r.run_file, small_tank("reuse", {"run.end_time=0.01"})));
  EXPECT_FALSE(reusable_run_file(r.run_file, small_tank("reuse", {"run.end_time=0.02"})));
  EXPECT_FALSE(reusable_run_file(r.run_file, small_tank("reuse", {"scheme.cfl=0.09"})));
  EXPECT_FALSE(reusable_run_file(options.out_dir + "/missing.h5", scene));
  // Checkpoints change no result: a run that wrote them is the run that wrote none, both ways;
  // another option beside them still tells them apart.
  EXPECT_TRUE(reusable_run_file(r.run_file, small_tank("reuse", {"output.checkpoint_interval=0.004"})));
  EXPECT_FALSE(reusable_run_file(
      r.run_file, small_tank("reuse", {"output.checkpoint_interval=0.004", "scheme.cfl=0.09"})));
  const Scene checkpointed = small_tank("reuse_checkpointed", {"output.checkpoint_interval=0.004"});
  const RunResult c = run_scene(checkpointed, options);
  ASSERT_TRUE(c.completed) << c.diagnosis;
  EXPECT_TRUE(reusable_run_file(c.run_file, small_tank("reuse_checkpointed")));
  EXPECT_FALSE(reusable_run_file(c.run_file, small_tank("reuse_checkpointed", {"scheme.cfl=0.09"})));

  // A failed run of the same scene is not reused: density limit below the hydrostatic start.
  const Scene failing = small_tank("reuse_failed", {"health.max_density_deviation=1e-9"});
  const RunResult f = run_scene(failing, options);
  ASSERT_FALSE(f.completed);
  EXPECT_EQ(RunRecord(f.run_file).status(), "failed");
  EXPECT_FALSE(reusable_run_file(f.run_file, failing));

  // A completed file with the same resolved options but no hash (written before the hash was
  // recorded) is not reused.
  const std::string old = options.out_dir + "/old.h5";
  {
    slamsph::RunFile file(old);
    file.set_attribute("resolved_options", scene.resolved_options());
    file.set_status("completed");
  }
  EXPECT_FALSE(reusable_run_file(old, scene));
  fs::remove_all(options.out_dir);
}

// The observer sees the built state and then every step, with the pressure that of the density
// (3.33) though the corrector leaves it at the half step; returning false ends the run there.
TEST(RunScene, ObserverSeesEveryStepWithTheCurrentPressureAndCanStopTheRun) {
  const Scene scene = small_tank("observed", {"run.end_time=0.05"});
  const TaitEquationOfState eos(scene.fluid.rho0, resolve(scene).sound_speed, scene.fluid.gamma);
  std::vector<std::int64_t> seen;
  double worst = 0.0;
  RunOptions options;
  options.out_dir = (fs::path(::testing::TempDir()) / "slamsph_observed").string();
  options.observe = [&](const Simulation& sim) {
    seen.push_back(sim.steps());
    const Particles& P = sim.particles();
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.phase[i] == static_cast<std::uint8_t>(Phase::Fluid))
        worst = std::max(worst, std::abs(P.p[i] - eos.pressure(P.rho[i])));
    return sim.steps() < 5;
  };
  const RunResult r = run_scene(scene, options);
  EXPECT_TRUE(r.completed);
  EXPECT_EQ(r.steps, 5);
  EXPECT_EQ(seen, (std::vector<std::int64_t>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(worst, 0.0);  // the same expression on the same density: equal to the last bit
  fs::remove_all(options.out_dir);
}

// A step that fails leaves a state that is not the flow's: the observer never sees it.
TEST(RunScene, ObserverDoesNotSeeTheFailedStep) {
  // Acoustic CFL 5 (the CLI's unstable case): the run stops with a diagnosis within a few steps.
  const Scene scene = small_tank("observed_failure", {"scheme.cfl=5", "run.end_time=5.0"});
  std::int64_t last_seen = -1;
  RunOptions options;
  options.out_dir = (fs::path(::testing::TempDir()) / "slamsph_observed_failure").string();
  options.observe = [&](const Simulation& sim) {
    last_seen = sim.steps();
    return true;
  };
  const RunResult r = run_scene(scene, options);
  ASSERT_FALSE(r.completed);
  EXPECT_EQ(last_seen, r.steps - 1) << r.diagnosis;
  fs::remove_all(options.out_dir);
}

// A run leaves OpenMP's thread count as it found it, whatever count it ran on.
TEST(RunScene, SetsTheThreadCountBack) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  RunOptions options;
  options.out_dir = (fs::path(::testing::TempDir()) / "slamsph_threads").string();
  options.threads = 2;
  const RunResult r = run_scene(small_tank("threads", {"run.end_time=0.005"}), options);
  EXPECT_EQ(r.threads, 2);
  EXPECT_EQ(omp_get_max_threads(), 1);
  omp_set_num_threads(before);
  fs::remove_all(options.out_dir);
}

// A stop request (the CLI's signal flag) ends the run after the step in progress: status
// "interrupted", the signal named, and every row computed up to there in the file.
TEST(RunScene, StopRequestEndsTheRunInterruptedWithEveryRow) {
  const Scene scene = small_tank("stopped", {"run.end_time=0.05", "output.series_every=2",
                                             "output.flush_seconds=1000"});
  volatile std::sig_atomic_t stop = 0;
  RunOptions options;
  options.out_dir = temp_dir("stopped");
  options.stop_request = &stop;
  options.observe = [&](const Simulation& sim) {
    if (sim.steps() == 7) stop = SIGTERM;  // as the handler would, between two steps
    return true;
  };
  const RunResult r = run_scene(scene, options);
  EXPECT_FALSE(r.completed);
  EXPECT_EQ(r.interrupted_by, SIGTERM);
  EXPECT_EQ(r.steps, 7);
  const RunRecord run(r.run_file);
  EXPECT_EQ(run.status(), "interrupted");
  EXPECT_NE(run.text("diagnosis").find("stopped by SIGTERM"), std::string::npos);
  EXPECT_EQ(run.text("failure"), "none");
  // Rows at steps 0, 2, 4, 6 and the last step, 7.
  const std::vector<double> t = run.series("time");
  ASSERT_EQ(t.size(), 5u);
  EXPECT_EQ(t.back(), run.number("simulated_time_s"));
  fs::remove_all(options.out_dir);
}

// A request that arrives with the last step changes nothing: the run is complete.
TEST(RunScene, StopRequestAtTheEndLeavesTheRunCompleted) {
  const Scene scene = small_tank("stopped_at_end", {"run.end_time=0.005"});
  volatile std::sig_atomic_t stop = 0;
  RunOptions options;
  options.out_dir = temp_dir("stopped_at_end");
  options.stop_request = &stop;
  options.observe = [&](const Simulation& sim) {
    if (sim.time() >= scene.run.end_time * (1.0 - 1e-12)) stop = SIGINT;
    return true;
  };
  const RunResult r = run_scene(scene, options);
  EXPECT_TRUE(r.completed);
  EXPECT_EQ(r.interrupted_by, 0);
  EXPECT_EQ(RunRecord(r.run_file).status(), "completed");
  fs::remove_all(options.out_dir);
}
