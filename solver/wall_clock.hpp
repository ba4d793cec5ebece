#pragma once
// Wall time since construction, for a run's timing and progress and a suite's cost.
#include <chrono>

namespace slamsph {

class WallClock {
 public:
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace slamsph
