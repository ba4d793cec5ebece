#pragma once
// The rectangular tank of the thesis: water on a dx lattice, and fixed wall particles in layers at
// dx spacing on the bottom and both sides (four layers cover the quintic's 3h = 4 dx support).
// Densities start hydrostatic, p = rho0 |g| (H - y) inverted through (3.33); wall particles below
// the bottom continue the same profile, those above the water start at rho0.
#include "solver/cell_grid.hpp"
#include "solver/equation_of_state.hpp"
#include "solver/particles.hpp"
#include "solver/scene.hpp"

namespace slamsph {

void build_tank(const Scene& scene, const TaitEquationOfState& eos, Particles& P);
// The region particles may occupy: the tank with its walls, open above up to the tank top, plus
// the health margin on every side.
Box tank_domain(const Scene& scene);
// The still surface of the particle lattice: the depth rounded to whole particle layers.
double lattice_surface(const Scene& scene);
// The hydrostatic density at height y for still water of depth H.
double hydrostatic_density(const TaitEquationOfState& eos, double gravity, double H, double y);

}  // namespace slamsph
