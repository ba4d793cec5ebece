#pragma once
// The figures and notes of the rigid-body suite.
#include <string>

#include "verification/report/results.hpp"
#include "verification/suites/rigid_body/judge.hpp"

namespace slamsph::verification::rigid_body {

Figure free_fall_figure(const FreeFallMeasure& m);
Figure floating_figure(const FloatingMeasure& m);
// The floating wedge's numbers: Archimedes's draft and settled depth, the SPH mean and the decay.
std::string floating_note(const FloatingMeasure& m, const FloatingValues& v);

}  // namespace slamsph::verification::rigid_body
