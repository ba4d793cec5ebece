#pragma once
// The body on its own (fluid-solid interaction): free fall in an empty tank, a spinning body
// keeping its shape, the fluid-body force balance, and a light body floating at its Archimedes
// draft. The method of each check: verification/cases/rigid_body/README.md; every tolerance:
// its metrics.toml.
//
// The suite in pieces: plan (the four scenes and prepared starts: plan.hpp), measure (each run
// through run_scene with an observer: measure.hpp), judge (numbers -> verdicts: judge.hpp),
// figures (figures and notes: figures.hpp); rigid_body_suite.cpp joins them.
#include <filesystem>

#include "verification/report/results.hpp"

namespace slamsph::verification {

// Runs the four checks; their run files go into run_dir (rigid_body_<check>.h5).
SuiteResults run_rigid_body_suite(const std::filesystem::path& metrics_file,
                                  const std::filesystem::path& run_dir);

}  // namespace slamsph::verification
