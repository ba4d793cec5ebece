#pragma once
// The four checks of the rigid-body suite: each a scene and, for the body-alone ones, the
// particles it starts from in a domain of its own.
#include <cstdint>
#include <optional>

#include "solver/run.hpp"
#include "solver/scene.hpp"

namespace slamsph::verification::rigid_body {

struct CheckPlan {
  Scene scene;
  std::optional<PreparedStart> prepared;  // none: the scene's own tank and wedge
};

// Steps of the checks that are defined by a step count (their runs end by the observer).
inline constexpr std::int64_t kFreeFallSteps = 1500;
inline constexpr std::int64_t kSpinSteps = 1000;

inline constexpr double kFreeFallStartY = 1.5;   // keel height of the falling body [m]
inline constexpr double kSpinRate = 3.0;         // angular velocity of the spinning body [rad/s]

// The wedge alone falling from rest under gravity, no fluid.
CheckPlan free_fall_in_empty_tank();
// The wedge alone spinning at kSpinRate without gravity.
CheckPlan spinning_body();
// A block of water with a disturbed density and the keel dipped into it, no gravity, walls,
// viscosity or gradient correction: judged at the first evaluation, before any step.
CheckPlan force_balance();
// A 300 kg/m^3 wedge released at rest with its keel at the surface of a 1.0 m x 0.4 m tank, 3 s.
CheckPlan floating_wedge();

}  // namespace slamsph::verification::rigid_body
