#pragma once
// Particles in structure-of-arrays storage. The persistent state (what a step carries forward) is
// always there; the scratch fields of the scheme's passes are allocated only when the scene's
// FieldSet asks for them, so a scene pays only for the physics it uses.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace slamsph {

enum class Phase : std::uint8_t { Fluid = 0, Wall = 1, Solid = 2 };

// The optional fields a scene needs; derived from its scheme options.
struct FieldSet {
  bool gradient_correction = false;  // L_i of (3.38)
  bool density_filter = false;       // Shepard sum of (3.39)
  bool free_surface = false;         // detection flag and (3.40) velocity correction
  bool shifting = false;             // (3.41-3.43) shift vectors
  bool viscous_penalty = false;      // (4.1-4.3) per-particle viscosity
};

struct Particles {
  // Persistent state, permuted when the particles are re-sorted into cell order.
  std::vector<double> x, y, vx, vy, rho;
  std::vector<std::uint8_t> phase;
  std::vector<std::uint32_t> id;  // creation index: survives re-sorting
  // Body-frame position of each particle of a rigid body (zero for the others); empty in scenes
  // without a body.
  std::vector<double> body_x, body_y;

  // Always used by the scheme: values at the start of a step (predictor-corrector), rates, and
  // per-particle quantities of the current evaluation.
  std::vector<double> x_n, y_n, vx_n, vy_n, rho_n;
  std::vector<double> ax, ay, drho;
  std::vector<double> p;        // pressure from (3.33)
  std::vector<double> psi;      // number density sum_j W_ij (self included)
  std::vector<double> volume;   // V_i = 1 / psi_i
  std::vector<double> p_over_psi2;  // p_i / psi_i^2, the pair term of (3.35)
  std::vector<std::uint16_t> neighbours;  // count within the support, self included

  // Optional, allocated by allocate_scratch() according to a FieldSet.
  std::vector<double> L00, L01, L10, L11;  // gradient correction (3.38)
  std::vector<double> rho_filtered;        // (3.39)
  std::vector<std::uint8_t> free_surface;  // 1 on free-surface particles
  std::vector<double> du_x, du_y;          // (3.40) delta u, the neighbour-averaged difference
  std::vector<double> shift_x, shift_y;    // (3.41) per unit time step: delta r / dt
  std::vector<double> nu;                  // (4.3) kinematic viscosity of each particle

  FieldSet fields;

  std::size_t size() const { return x.size(); }
  std::size_t count(Phase ph) const;
  // Appends one particle with zero velocity.
  void add(double px, double py, double density, Phase ph);
  // Appends a particle of the rigid body at body-frame position (bx, by), placed at (px, py).
  void add_body(double px, double py, double bx, double by, double density);
  // Sizes every always-used array and the optional ones of `f`; frees those `f` does not need.
  void allocate_scratch(const FieldSet& f);
  // Reorders the particles by `order` (new index k takes old index order[k]): the persistent state
  // between steps, and with `mid_step` also the step-start copies and every scratch field.
  void permute(const std::vector<std::uint32_t>& order, bool mid_step = false);
};

}  // namespace slamsph
