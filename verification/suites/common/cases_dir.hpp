#pragma once
// Where the verification cases live in the source tree (verification/cases), fixed at configure
// time: the default for callers that run a suite without being told where its metrics file is.
#include <filesystem>

namespace slamsph::verification {

std::filesystem::path verification_cases_dir();

}  // namespace slamsph::verification
