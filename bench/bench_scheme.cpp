// Cost of the scheme on the thesis tank (2.8 m x 1.0 m water, four wall layers), by pass and for a
// full predictor-corrector step. Reported per directed neighbour pair (each ordered pair (i, j),
// i != j, with r_ij inside the support, counted once; fluid and wall particles alike, as the force
// pass visits both) and per core, and as particle-steps per second.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <memory>

#include "solver/scene.hpp"
#include "solver/simulation.hpp"

using namespace slamsph;

namespace {

Scene thesis_tank(double dx) {
  Scene s;
  s.name = "bench_tank";
  s.dx = dx;
  return s;  // every scheme option at its thesis default
}

// One settled simulation per resolution, shared by the benchmarks (building it is not measured).
Simulation& tank(double dx) {
  static std::unique_ptr<Simulation> sim10, sim20;
  auto& sim = dx < 0.015 ? sim10 : sim20;
  if (!sim) {
    sim = std::make_unique<Simulation>(thesis_tank(dx));
    for (int k = 0; k < 20; ++k) sim->step();  // leave the perfect lattice
  }
  return *sim;
}

void set_pair_counters(benchmark::State& state, const Simulation& sim, int threads) {
  const double pairs = static_cast<double>(sim.count_pairs());
  state.counters["pairs"] = pairs;
  state.counters["particles"] = static_cast<double>(sim.particles().size());
  state.counters["neighbours"] = pairs / static_cast<double>(sim.particles().size());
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
  const double dx = static_cast<double>(state.range(1)) / 1000.0;
  omp_set_num_threads(threads);
  Simulation& sim = tank(dx);
  for (auto _ : state) benchmark::DoNotOptimize(sim.step());
  state.counters["particle_steps_per_s"] = benchmark::Counter(
      static_cast<double>(sim.particles().size()), benchmark::Counter::kIsIterationInvariantRate);
  set_pair_counters(state, sim, threads);
}

}  // namespace

BENCHMARK(BM_ForcePass)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_KernelSums)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GradientCorrection)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NeighbourUpdate)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FullStep)
    ->Args({1, 10})
    ->Args({2, 10})
    ->Args({1, 20})
    ->Args({2, 20})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
