#include "solver/particles.hpp"

#include <algorithm>

namespace slamsph {

std::size_t Particles::count(Phase ph) const {
  return static_cast<std::size_t>(
      std::count(phase.begin(), phase.end(), static_cast<std::uint8_t>(ph)));
}

void Particles::add(double px, double py, double density, Phase ph) {
  x.push_back(px);
  y.push_back(py);
  vx.push_back(0.0);
  vy.push_back(0.0);
  rho.push_back(density);
  phase.push_back(static_cast<std::uint8_t>(ph));
  id.push_back(static_cast<std::uint32_t>(id.size()));
}

void Particles::add_body(double px, double py, double bx, double by, double density) {
  body_x.resize(size(), 0.0);
  body_y.resize(size(), 0.0);
  add(px, py, density, Phase::Solid);
  body_x.push_back(bx);
  body_y.push_back(by);
}

namespace {
template <class T>
void size_if(std::vector<T>& v, bool needed, std::size_t n) {
  if (needed) {
    v.assign(n, T{});
  } else {
    std::vector<T>().swap(v);
  }
}

template <class T>
void apply_order(std::vector<T>& v, const std::vector<std::uint32_t>& order, std::vector<T>& tmp) {
  tmp.resize(v.size());
  for (std::size_t k = 0; k < order.size(); ++k) tmp[k] = v[order[k]];
  v.swap(tmp);
}
}  // namespace

void Particles::allocate_scratch(const FieldSet& f) {
  fields = f;
  const std::size_t n = size();
  for (auto* v : {&x_n, &y_n, &vx_n, &vy_n, &rho_n, &ax, &ay, &drho, &p, &psi, &volume,
                  &p_over_psi2})
    v->assign(n, 0.0);
  neighbours.assign(n, 0);
  for (auto* v : {&L00, &L01, &L10, &L11}) size_if(*v, f.gradient_correction, n);
  size_if(rho_filtered, f.density_filter, n);
  size_if(free_surface, f.free_surface, n);
  // The shift magnitude (3.43) is |delta u|, so shifting needs the (3.40) average too.
  size_if(du_x, f.free_surface || f.shifting, n);
  size_if(du_y, f.free_surface || f.shifting, n);
  size_if(shift_x, f.shifting, n);
  size_if(shift_y, f.shifting, n);
  size_if(nu, f.viscous_penalty, n);
}

void Particles::permute(const std::vector<std::uint32_t>& order, bool mid_step) {
  std::vector<double> td;
  for (auto* v : {&x, &y, &vx, &vy, &rho}) apply_order(*v, order, td);
  if (!body_x.empty()) {
    body_x.resize(size(), 0.0);  // particles added after the body carry no offset
    body_y.resize(size(), 0.0);
    apply_order(body_x, order, td);
    apply_order(body_y, order, td);
  }
  std::vector<std::uint8_t> t8;
  apply_order(phase, order, t8);
  if (!free_surface.empty()) apply_order(free_surface, order, t8);
  std::vector<std::uint32_t> t32;
  apply_order(id, order, t32);
  if (!mid_step) return;
  for (auto* v : {&x_n, &y_n, &vx_n, &vy_n, &rho_n, &ax, &ay, &drho, &p, &psi, &volume,
                  &p_over_psi2, &L00, &L01, &L10, &L11, &rho_filtered, &du_x, &du_y, &shift_x,
                  &shift_y})
    if (!v->empty()) apply_order(*v, order, td);
  std::vector<std::uint16_t> t16;
  apply_order(neighbours, order, t16);
}

}  // namespace slamsph
