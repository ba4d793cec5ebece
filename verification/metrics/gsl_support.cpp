#include "verification/metrics/gsl_support.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace slamsph::verification {

void check_gsl(int status, const std::string& what) {
  if (status == GSL_SUCCESS) return;
  throw std::runtime_error(fmt::format("{}: GSL error {} ({})", what, status, gsl_strerror(status)));
}

}  // namespace slamsph::verification
