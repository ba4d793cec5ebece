// run_scene on a small still tank: what the run file says about the run as a whole.
#include "solver/run.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "solver/run_file.hpp"
#include "solver/scene.hpp"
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
  EXPECT_EQ(r.sound_speed, scene.sound_speed());
  EXPECT_EQ(RunFileReader::double_attribute(r.run_file, "sound_speed_over_largest_speed"),
            r.sound_speed / r.largest_fluid_speed);

  // Still water starts hydrostatic (Tait, |rho / rho0 - 1| = p / (rho0 c0^2) to first order): the
  // deepest fluid particle, dx/2 above the floor, deviates by g (H - dx/2) / c0^2, and the deepest
  // of the four wall layers, whose pressure is extrapolated with the hydrostatic head, by at most
  // g (H + 4 dx) / c0^2. 5 % either way for the second-order Tait term and the start-up motion.
  const double c2 = scene.sound_speed() * scene.sound_speed();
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
