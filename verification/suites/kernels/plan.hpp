#pragma once
// What the kernel suite evaluates: every kernel of the solver (shapes.hpp) at its default h/dx on
// a lattice of spacing kSpacing, and the sample counts of each measurement. The method is in
// verification/cases/kernels/README.md.
namespace slamsph::verification::suites::kernels {

// Lattice spacing; h = (h/dx) kSpacing, deliberately not 1 so that a wrong power of h shows.
inline constexpr double kSpacing = 0.01;
// W and dW/dr against the shape at kShapeSamples + 1 points over [0, R) and at these offsets
// about every knot.
inline constexpr int kShapeSamples = 3000;
inline constexpr double kKnotOffsets[] = {-1e-6, -1e-9, 0.0, 1e-9, 1e-6};
// Points of the shape figures, over [0, R + 1/2].
inline constexpr int kFigureSamples = 120;
// Beyond the support: from R h (1 + kBeyondGap) to 3 R h, kBeyondSamples + 1 points.
inline constexpr double kBeyondGap = 1e-12;
inline constexpr int kBeyondSamples = 4000;
// Lattice sums at kLatticeOffsets^2 offsets in the lattice cell.
inline constexpr int kLatticeOffsets = 8;
// The solver's number density pass on an n x n lattice of the unit square.
inline constexpr int kSolverLattice = 48;
// Zeroth lattice sum against h/dx (figure only): kSweepFrom + kSweepStep k, k = 0 ... kSweepSteps,
// at kSweepOffsets^2 offsets.
inline constexpr double kSweepFrom = 1.0, kSweepStep = 0.05;
inline constexpr int kSweepSteps = 32, kSweepOffsets = 4;

}  // namespace slamsph::verification::suites::kernels
