#include "verification/suites/common/cases_dir.hpp"

namespace slamsph::verification {

std::filesystem::path verification_cases_dir() { return SLAMSPH_CASES_DIR; }

}  // namespace slamsph::verification
