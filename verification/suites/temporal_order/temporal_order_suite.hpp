#pragma once
// The temporal order of the predictor-corrector integrators (thesis section 3.7): the fluid's
// (solver/time_integration.hpp) and the free body's (solver/rigid_body.hpp), each on a manufactured
// problem with a known solution (manufactured.hpp), at dt = T/N, T/2N, T/4N; the observed orders of
// the errors at t = T are judged against verification/cases/temporal_order/metrics.toml, whose
// README.md derives the expected order.
#include <filesystem>

#include "verification/report/results.hpp"

namespace slamsph::verification {

SuiteResults run_temporal_order_suite(const std::filesystem::path& metrics_file);

}  // namespace slamsph::verification
