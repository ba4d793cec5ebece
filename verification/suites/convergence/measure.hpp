#pragma once
// Particles -> numbers: the SPH operators and the solver's rates on one lattice, as error norms
// over the error window against the exact fields (fields.hpp).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <string>

#include "solver/kernel.hpp"

namespace slamsph::verification::suites::convergence {

// Relative error norms of a scalar or 2-vector quantity over the window's particles, and the
// projection sum(computed . exact) / sum(|exact|^2): 1 for a correct operator, -1 for a sign error.
struct ErrorNorm {
  double se = 0.0, sr = 0.0, emax = 0.0, rmax = 0.0, dot = 0.0;
  void add(double cx, double cy, double ex, double ey) {
    const double dx = cx - ex, dy = cy - ey;
    const double e2 = dx * dx + dy * dy, r2 = ex * ex + ey * ey;
    se += e2;
    sr += r2;
    emax = std::max(emax, std::sqrt(e2));
    rmax = std::max(rmax, std::sqrt(r2));
    dot += cx * ex + cy * ey;
  }
  double l2() const { return std::sqrt(se / sr); }
  double linf() const { return emax / rmax; }
  double projection() const { return dot / sr; }
};

// |a - b| over |exact|: how far an uncorrected operator sits from its corrected twin, relative
// to the exact value (on a uniform lattice: the discretisation floor, resolution independent).
struct Gap {
  double sd = 0.0, sr = 0.0;
  void add(double ax, double ay, double bx, double by, double ex, double ey) {
    sd += (ax - bx) * (ax - bx) + (ay - by) * (ay - by);
    sr += ex * ex + ey * ey;
  }
  double l2() const { return std::sqrt(sd / sr); }
};

struct LevelResult {
  int n = 0;
  double dx = 0.0;
  std::size_t interior = 0;               // particles in the error window
  std::map<std::string, ErrorNorm> ops;   // by operator name (plan.hpp)
  std::map<std::string, Gap> gaps;        // plain operators against their corrected twins
  double linear_corrected = 0.0;  // max relative error of the corrected gradient of a linear field
  ErrorNorm linear_plain;         // the difference gradient of the linear field without L
};

// One lattice of n x n particles with the given jitter (in dx), the kernel at its default h/dx.
// Throws std::logic_error when the error window is not two supports from the lattice edge.
LevelResult measure_level(KernelType type, int n, double jitter);

}  // namespace slamsph::verification::suites::convergence
