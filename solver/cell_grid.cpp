#include "solver/cell_grid.hpp"

#include <stdexcept>

namespace slamsph {

CellGrid::CellGrid(const Box& box, double cell_size) : box_(box), cell_(cell_size) {
  if (!(cell_size > 0.0)) throw std::invalid_argument("CellGrid: cell size must be positive");
  inv_cell_ = 1.0 / cell_;
  nx_ = std::max(1, static_cast<int>(std::ceil((box.x_max - box.x_min) * inv_cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil((box.y_max - box.y_min) * inv_cell_)));
  cell_start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
}

void CellGrid::sort(Particles& particles, bool mid_step) {
  const std::size_t n = particles.size();
  cell_of_.resize(n);
  const std::size_t ncell = static_cast<std::size_t>(nx_) * ny_;
  counts_.assign(ncell + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<std::uint32_t>(cell_y(particles.y[i]) * nx_ + cell_x(particles.x[i]));
    cell_of_[i] = c;
    ++counts_[c + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) counts_[c + 1] += counts_[c];
  cell_start_ = counts_;
  // Counting sort, stable: particles keep their relative order inside a cell.
  order_.resize(n);
  for (std::size_t i = 0; i < n; ++i) order_[counts_[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
  bool identity = true;
  for (std::size_t k = 0; k < n && identity; ++k) identity = order_[k] == k;
  if (!identity) particles.permute(order_, mid_step);
  for (std::size_t k = 0; k < n; ++k) cell_of_[k] = static_cast<std::uint32_t>(
      cell_y(particles.y[k]) * nx_ + cell_x(particles.x[k]));
}

std::vector<std::uint32_t> brute_force_neighbours(const Particles& p, std::uint32_t i,
                                                  double radius) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t j = 0; j < p.size(); ++j) {
    if (j == i) continue;
    const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
    if (dx * dx + dy * dy < radius * radius) out.push_back(j);
  }
  return out;
}

}  // namespace slamsph
