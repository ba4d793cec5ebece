#pragma once
// The body on its own (issue: fluid-solid interaction): free fall in an empty tank, a spinning
// body keeping its shape, the fluid-body force balance, and a light body floating at its
// Archimedes draft. Every tolerance comes from verification/cases/rigid_body/metrics.toml.
#include <filesystem>

#include "verification/report/results.hpp"

namespace slamsph::verification {

SuiteResults run_rigid_body_suite(const std::filesystem::path& metrics_file);

}  // namespace slamsph::verification
