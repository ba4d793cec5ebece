#pragma once
// Neighbour lists built from the cell grid once per time step, with a skin: every pair closer than
// support + skin at the start of the step, self excluded. All passes of both evaluations of the
// step reuse it, so the cell search (about three candidates per real neighbour with cells one
// support wide) is paid once per step instead of six times. Within a step no particle moves
// further than the skin relative to another (checked by the caller), and pairs the list holds
// beyond the support get W = 0 and grad W = 0 from the kernels themselves.
#include <cstdint>
#include <vector>

#include "solver/cell_grid.hpp"
#include "solver/particles.hpp"

namespace slamsph {

class NeighbourList {
 public:
  void build(const Particles& P, const CellGrid& grid, double radius);
  const std::uint32_t* begin(std::uint32_t i) const { return index_.data() + offset_[i]; }
  const std::uint32_t* end(std::uint32_t i) const { return index_.data() + offset_[i + 1]; }
  std::size_t pairs() const { return index_.size(); }
  double radius() const { return radius_; }
  // Bytes the lists hold (capacities), for the memory per particle of bench_scheme.
  std::size_t bytes() const {
    return offset_.capacity() * sizeof(std::uint64_t) +
           (index_.capacity() + count_.capacity()) * sizeof(std::uint32_t);
  }

 private:
  std::vector<std::uint64_t> offset_;
  std::vector<std::uint32_t> index_;
  std::vector<std::uint32_t> count_;
  double radius_ = 0.0;
};

}  // namespace slamsph
