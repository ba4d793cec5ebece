// Cost of the scheme on the thesis tank (2.8 m x 1.0 m water, four wall layers), by pass and for a
// full predictor-corrector step. Reported per directed neighbour pair (each ordered pair (i, j),
// i != j, with r_ij inside the support, counted once; fluid and wall particles alike, as the force
// pass visits both) and per core, and as particle-steps per second. BM_FullStep also sweeps the
// particle count (dx = 20, 10, 5, 2.5 mm: about 8 k, 30 k, 120 k and 500 k particles) and reports
// the memory per particle; scripts/performance_sweep.sh runs it and writes reports/.
#include <benchmark/benchmark.h>
#include <omp.h>
#include <unistd.h>

#include <cstdio>
#include <map>
#include <memory>
#include <utility>

#include "solver/neighbour_gather.hpp"
#include "solver/particle_columns.hpp"
#include "solver/scene.hpp"
#include "solver/simulation.hpp"

using namespace slamsph;

namespace {

// Every scheme option at the preset's (thesis: the thesis defaults).
Scene thesis_tank(double dx, SchemePreset preset = SchemePreset::Thesis) {
  Scene s;
  s.name = "bench_tank";
  s.dx = dx;
  s.scheme = scheme_preset(preset);
  return s;
}

// Resident set size now, from /proc/self/statm (0 where it cannot be read).
double resident_bytes() {
  long pages_total = 0, pages_resident = 0;
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0.0;
  const int got = std::fscanf(f, "%ld %ld", &pages_total, &pages_resident);
  std::fclose(f);
  return got == 2 ? static_cast<double>(pages_resident) * static_cast<double>(sysconf(_SC_PAGESIZE))
                  : 0.0;
}

struct SettledTank {
  std::unique_ptr<Simulation> sim;
  double rss_bytes = 0.0;  // growth of the resident set while it was built and settled
};

// One settled simulation per preset and resolution (dx in units of 0.1 mm), shared by the
// benchmarks (building it is not measured).
Simulation& tank(double dx, double* rss_bytes = nullptr, SchemePreset preset = SchemePreset::Thesis) {
  static std::map<std::pair<int, long>, SettledTank> sims;
  SettledTank& t = sims[{static_cast<int>(preset), std::lround(dx * 1e4)}];
  if (!t.sim) {
    const double before = resident_bytes();
    t.sim = std::make_unique<Simulation>(thesis_tank(dx, preset));
    for (int k = 0; k < 20; ++k) t.sim->step();  // leave the perfect lattice
    t.rss_bytes = resident_bytes() - before;
  }
  if (rss_bytes) *rss_bytes = t.rss_bytes;
  return *t.sim;
}

template <class T>
double capacity_bytes(const std::vector<T>& v) {
  return static_cast<double>(v.capacity() * sizeof(T));
}

// Bytes of every particle array (solver/particle_columns.hpp, capacities), of the neighbour lists,
// of the cell table and of the pair loops' packed neighbour records (this thread's).
double state_bytes(const Simulation& sim) {
  const Particles& P = sim.particles();
  double b = 0.0;
  for_each_particle_column([&](const auto& c) { b += capacity_bytes(P.*c.member); });
  // (Sizes, not capacities: the records are shared by every tank the benchmarks step, and a run
  // of one simulation holds them at its own size.)
  const NeighbourRecords& r = neighbour_records();
  b += static_cast<double>(r.motion.size() * sizeof(MotionRecord) +
                           r.pressure.size() * sizeof(PressureRecord));
  return b + static_cast<double>(sim.neighbours().bytes() + sim.grid().bytes());
}

void set_pair_counters(benchmark::State& state, const Simulation& sim, int threads) {
  const double pairs = static_cast<double>(sim.count_pairs());
  state.counters["pairs"] = pairs;
  state.counters["particles"] = static_cast<double>(sim.particles().size());
  state.counters["neighbours"] = pairs / static_cast<double>(sim.particles().size());
  // Entries of the lists (support + skin) per pair inside the support: what the loops visit.
  state.counters["list_per_pair"] = static_cast<double>(sim.neighbours().pairs()) / pairs;
  // Seconds per pair per core: rate of pairs/threads, inverted.
  state.counters["per_pair_per_core"] =
      benchmark::Counter(pairs / threads, benchmark::Counter::kIsIterationInvariantRate |
                                              benchmark::Counter::kInvert);
}

// Continuity and momentum with the gradient correction (3.38) computed in the same pass, as a step
// runs them; BM_GradientCorrection is the correction alone (tests and the convergence suite).
void BM_ForcePass(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  omp_set_num_threads(threads);
  Simulation& sim = tank(0.01);
  Particles& P = sim.particles();
  for (auto _ : state) {
    sim.scheme().forces(P, sim.neighbours());
    benchmark::DoNotOptimize(P.ax.data());
  }
  set_pair_counters(state, sim, threads);
}

void BM_KernelSums(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  omp_set_num_threads(threads);
  Simulation& sim = tank(0.01);
  for (auto _ : state) {
    sim.scheme().kernel_sums(sim.particles(), sim.neighbours(), false);
    benchmark::DoNotOptimize(sim.particles().psi.data());
  }
  set_pair_counters(state, sim, threads);
}

void BM_GradientCorrection(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  omp_set_num_threads(threads);
  Simulation& sim = tank(0.01);
  for (auto _ : state) {
    sim.scheme().gradient_correction(sim.particles(), sim.neighbours());
    benchmark::DoNotOptimize(sim.particles().L00.data());
  }
  set_pair_counters(state, sim, threads);
}

void BM_NeighbourUpdate(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  omp_set_num_threads(threads);
  Simulation& sim = tank(0.01);
  for (auto _ : state) sim.update_neighbours();
  set_pair_counters(state, sim, threads);
}

void BM_FullStep(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const double dx = static_cast<double>(state.range(1)) / 10000.0;
  omp_set_num_threads(threads);
  double rss = 0.0;
  Simulation& sim = tank(dx, &rss);
  for (auto _ : state) benchmark::DoNotOptimize(sim.step());
  const double n = static_cast<double>(sim.particles().size());
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["state_bytes_per_particle"] = state_bytes(sim) / n;
  state.counters["rss_bytes_per_particle"] = rss / n;
  set_pair_counters(state, sim, threads);
}

// A whole step of each scheme preset (docs/presets.md) on the same tank at 10 mm: what a step of
// the riemann and delta_plus presets costs beside the thesis's. Args: preset (0 thesis,
// 1 riemann, 2 delta_plus), threads.
void BM_PresetStep(benchmark::State& state) {
  static const SchemePreset presets[] = {SchemePreset::Thesis, SchemePreset::Riemann,
                                         SchemePreset::DeltaPlus};
  const SchemePreset preset = presets[state.range(0)];
  const int threads = static_cast<int>(state.range(1));
  omp_set_num_threads(threads);
  Simulation& sim = tank(0.01, nullptr, preset);
  for (auto _ : state) benchmark::DoNotOptimize(sim.step());
  state.SetLabel(to_string(preset));
  state.counters["particle_steps_per_s"] = benchmark::Counter(
      static_cast<double>(sim.particles().size()), benchmark::Counter::kIsIterationInvariantRate);
  set_pair_counters(state, sim, threads);
}

}  // namespace

BENCHMARK(BM_ForcePass)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_KernelSums)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GradientCorrection)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NeighbourUpdate)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
// Args: threads, dx in units of 0.1 mm.
BENCHMARK(BM_FullStep)
    ->ArgsProduct({{1, 2}, {200, 100, 50, 25}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PresetStep)
    ->ArgsProduct({{0, 1, 2}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
