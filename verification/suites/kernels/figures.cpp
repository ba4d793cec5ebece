#include "verification/suites/kernels/figures.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iterator>

#include "verification/suites/kernels/plan.hpp"

namespace slamsph::verification::suites::kernels {
namespace {

std::string g4(double v) { return format_significant(v, 4); }
std::string g15(double v) { return fmt::format("{:.15g}", v); }

// "quintic 1.33, cubic 1.3, ...": each kernel's default h/dx.
std::string h_over_dx_list(const std::vector<KernelMeasurement>& kernels) {
  std::string s;
  for (const KernelMeasurement& k : kernels)
    s += fmt::format("{}{} {}", s.empty() ? "" : ", ", k.name, g4(k.h_over_dx));
  return s;
}

}  // namespace

Table kernel_table(const std::vector<KernelMeasurement>& kernels) {
  Table t;
  t.title = "Kernels: constants, integrals and lattice sums";
  t.header = {"kernel", "h/dx", "alpha h^2 derived", "alpha h^2 solver",
              "int W dA (radial)", "|radial - expected|", "|Cartesian - expected|",
              "max |sum V W - int W|", "max |M - I| (lattice)", "solver max |dx^2 psi - int W|"};
  for (const KernelMeasurement& r : kernels)
    t.rows.push_back({r.name, g4(r.h_over_dx), g15(r.alpha_h2_derived), g15(r.alpha_h2_impl),
                      g15(r.integral_radial), g4(std::fabs(r.integral_radial - r.expected_integral)),
                      g4(std::fabs(r.integral_cartesian - r.expected_integral)),
                      g4(r.lattice.sum_error), g4(r.lattice.moment_error), g4(r.solver_psi_error)});
  return t;
}

std::vector<Figure> kernel_figures(const std::vector<KernelMeasurement>& kernels) {
  Figure shapes;
  shapes.name = "kernel_shapes";
  shapes.title = "Kernels W(q) h^2";
  shapes.xlabel = "q = r / h";
  shapes.ylabel = "W h^2";
  shapes.caption = "The solver's kernels as implemented; each falls to zero at its support (the "
                   "Gaussian is cut at q = 3, where it is e^-9 / pi).";
  Figure grads = shapes;
  grads.name = "kernel_gradients";
  grads.title = "Kernel derivatives dW/dr h^3";
  grads.ylabel = "dW/dr h^3";
  grads.caption = "dW/dr = r F(r) as implemented; zero at the origin and beyond the support.";
  Figure sweep;
  sweep.name = "lattice_sum_error";
  sweep.title = "Lattice-sum error against h/dx";
  sweep.xlabel = "h / dx";
  sweep.ylabel = "max over offsets |sum_j dx^2 W - int W dA|";
  sweep.logy = true;
  sweep.caption = fmt::format(
      "Error of the zeroth lattice sum on a perfect lattice, maximum over {} x {} offsets in the "
      "cell. Defaults: {}.",
      kSweepOffsets, kSweepOffsets, h_over_dx_list(kernels));
  for (const KernelMeasurement& r : kernels) {
    shapes.series.push_back({r.name, r.q, r.W_h2, "lines"});
    grads.series.push_back({r.name, r.q, r.dWdr_h3, "lines"});
    sweep.series.push_back({r.name, r.hdx_sweep, r.lattice_sweep, "linespoints"});
  }
  return {shapes, grads, sweep};
}

std::vector<std::string> kernel_notes(const std::vector<KernelMeasurement>& kernels) {
  std::vector<std::string> notes;
  notes.push_back(fmt::format(
      "Method and expected values: verification/cases/kernels/README.md. dx = {}, h = (h/dx) dx "
      "with h/dx {}; shapes compared at {} points and {} about each knot; lattice sums at {} x {} "
      "offsets; the solver's number density on a {} x {} lattice; h/dx sweep {} to {} in steps of "
      "{} at {} x {} offsets.",
      g4(kSpacing), h_over_dx_list(kernels), kShapeSamples + 1, std::size(kKnotOffsets),
      kLatticeOffsets, kLatticeOffsets, kSolverLattice, kSolverLattice, g4(kSweepFrom),
      g4(kSweepFrom + kSweepStep * kSweepSteps), g4(kSweepStep), kSweepOffsets, kSweepOffsets));
  for (const KernelMeasurement& r : kernels)
    for (const std::string& n : r.quadrature_notes) notes.push_back("Quadrature: " + n);
  return notes;
}

}  // namespace slamsph::verification::suites::kernels
