#pragma once
namespace slamsph {
// "<project version>+<git describe>", fixed at configure time; recorded in every run file.
const char* code_version();
}  // namespace slamsph
