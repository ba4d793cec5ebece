#pragma once
// One neighbour's part of the viscous sum of (3.35): Pi_ij grad_i W_ij V_j with (3.36)
//   Pi_ij = (u_i - u_j) . r_ij / |r_ij|^2,
// shared by every momentum term (thesis, Riemann, delta-SPH), which scale the sum by their own
// factor (K nu, K nu_i of the penalty, alpha h c0 rho0 / rho_i).
#include <cstdint>

#include "solver/pair_loops.hpp"

namespace slamsph {

struct ViscousPair {
  double x, y;
};

inline ViscousPair viscous_pair(double ux, double uy, const GradientPair& q) {
  const double Pi = ((ux - q.uxj) * q.rx + (uy - q.uyj) * q.ry) * q.inv_r2 * q.vj;
  return {Pi * q.gx, Pi * q.gy};
}

}  // namespace slamsph
