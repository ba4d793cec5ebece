#include "solver/tank_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace slamsph {

double hydrostatic_density(const TaitEquationOfState& eos, double gravity, double H, double y) {
  const double depth = H - y;
  if (depth <= 0.0) return eos.rho0;
  return eos.density(eos.rho0 * std::abs(gravity) * depth);
}

double lattice_surface(const Scene& scene) {
  return std::round(scene.tank.water_depth / scene.dx) * scene.dx;
}

void build_tank(const Scene& scene, const TaitEquationOfState& eos, Particles& P) {
  const double dx = scene.dx;
  const auto& t = scene.tank;
  const int nx = static_cast<int>(std::round(t.width / dx));
  const int ny_water = static_cast<int>(std::round(t.water_depth / dx));
  const int ny_wall = static_cast<int>(std::round(t.height / dx));
  const int layers = t.wall_layers;
  const double H = lattice_surface(scene);  // equals water_depth when dx divides it
  auto rho_at = [&](double y) { return hydrostatic_density(eos, scene.gravity, H, y); };

  for (int j = 0; j < ny_water; ++j)
    for (int i = 0; i < nx; ++i) {
      const double x = (i + 0.5) * dx, y = (j + 0.5) * dx;
      P.add(x, y, rho_at(y), Phase::Fluid);
    }
  // Bottom, spanning the corners, then the two sides up to the tank's height.
  for (int k = 0; k < layers; ++k)
    for (int i = -layers; i < nx + layers; ++i) {
      const double x = (i + 0.5) * dx, y = -(k + 0.5) * dx;
      P.add(x, y, rho_at(y), Phase::Wall);
    }
  for (int k = 0; k < layers; ++k)
    for (int j = 0; j < ny_wall; ++j) {
      const double y = (j + 0.5) * dx;
      P.add(-(k + 0.5) * dx, y, rho_at(y), Phase::Wall);
      P.add(nx * dx + (k + 0.5) * dx, y, rho_at(y), Phase::Wall);
    }
}

Box tank_domain(const Scene& scene) {
  const double wall = scene.tank.wall_layers * scene.dx;
  const double m = scene.health.domain_margin;
  double top = scene.tank.height;
  if (scene.wedge.has_value())
    top = std::max(top, lattice_surface(scene) + scene.wedge->geometry.drop_height + scene.wedge->geometry.height);
  return Box{-wall - m, -wall - m, scene.tank.width + wall + m, top + m};
}

}  // namespace slamsph
