#include "solver/version.hpp"

namespace slamsph {
const char* code_version() { return SLAMSPH_CODE_VERSION; }
}  // namespace slamsph
