#pragma once
// What a face sensor's Shepard weight says about the fluid's contact with the face, for the
// kernel the run used: the weight sum_j W_ij V_j at a point of a flat face, with the fluid filling
// the half-plane beyond a gap, is the integral of W over that half-plane (0.5 with no gap, for
// every kernel). The suite's notes turn a measured mean weight into a gap with it.
#include "solver/kernel.hpp"

namespace slamsph::verification::zhao_faltinsen {

// The integral of the kernel (h = h_over_dx dx) over the half-plane at distance gap_dx (in dx,
// negative: the point inside the fluid) from the point: 2-D midpoint quadrature, accurate to
// about 1e-5.
double one_sided_weight(KernelType kernel, double h_over_dx, double gap_dx);

// The gap (in dx) whose one-sided weight is `weight`: one_sided_weight inverted by bisection over
// [0, support]; 0 for a weight of 0.5 or more, the support for a weight of 0 or less.
double gap_for_weight(KernelType kernel, double h_over_dx, double weight);

}  // namespace slamsph::verification::zhao_faltinsen
