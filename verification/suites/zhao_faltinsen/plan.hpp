#pragma once
// The Zhao-Faltinsen suite's plan: which runs (presets x deadrises x ladder steps, each a scene
// from its case file with the preset's and the suite's overrides). What they are compared with:
// similarity_reference.hpp.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "solver/scene.hpp"
#include "verification/references/reference_curve.hpp"
#include "verification/references/search_path.hpp"
#include "verification/suites/zhao_faltinsen/ladder.hpp"
#include "verification/suites/zhao_faltinsen/measure.hpp"
#include "verification/suites/zhao_faltinsen/zhao_faltinsen_suite.hpp"

namespace slamsph::verification::zhao_faltinsen {

struct Plan {
  std::string suite;  // the results' name
  std::filesystem::path cases_dir, metrics_file;
  ReferenceSearchPath refs;
  PlanFile file;                                // plan.toml
  std::vector<double> dxs;                      // explicit spacings, coarse to fine; empty: ladder
  std::vector<double> ladder;                   // delta/dx, coarse to fine (when dxs is empty)
  std::vector<const ZhaoFaltinsenCase*> cases;  // in the options' order
  std::vector<const SchemePreset*> presets;     // in the options' order
};

// One run of the plan for one case: its spacing and its delta/dx.
struct PlannedStep {
  double dx = 0.0, delta_over_dx = 0.0;
};

// Resolves the options' defaults from plan.toml (the coarse variant: [coarse]'s dx and deadrises;
// the acceptance: [ladder]'s, or [fine_ladder]'s with fine_ladder, delta/dx, deadrises and
// presets); throws std::invalid_argument for an empty run_dir, a deadrise with no case, an unknown
// preset or the fine ladder asked of the coarse variant.
Plan plan_suite(const ZhaoFaltinsenOptions& options);

std::string mm_label(double dx);  // "6mm"

// The steps of a case, coarse to fine: the explicit spacings, or the ladder's delta/dx turned
// into spacings by ladder_spacing with the case file's wedge.
std::vector<PlannedStep> planned_steps(const Plan& plan, const ZhaoFaltinsenCase& c);

// The scene of one run: the case file at dx with the preset's overrides, then the extra ones,
// named zf_<case>_dx_<mm> ("thesis", today's names, so its run files are reused) or
// zf_<case>_<preset>_dx_<mm>. Throws when its run would end before the similarity window.
Scene planned_scene(const Plan& plan, const ZhaoFaltinsenCase& c, const SchemePreset& preset,
                    double dx, const std::vector<std::string>& overrides);

}  // namespace slamsph::verification::zhao_faltinsen
