#pragma once
// The Zhao-Faltinsen suite's plan: which runs (deadrises x spacings, each a scene from its case
// file with the suite's overrides) and what they are compared with (the peak table and the
// digitised curves on the reference search path).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "solver/scene.hpp"
#include "verification/references/reference_curve.hpp"
#include "verification/references/search_path.hpp"
#include "verification/suites/zhao_faltinsen/measure.hpp"
#include "verification/suites/zhao_faltinsen/zhao_faltinsen_suite.hpp"

namespace slamsph::verification::zhao_faltinsen {

struct Plan {
  std::string suite;  // the results' name
  std::filesystem::path cases_dir, metrics_file;
  ReferenceSearchPath refs;
  std::vector<double> dxs;                      // coarse to fine
  std::vector<const ZhaoFaltinsenCase*> cases;  // in the options' order
};

// Resolves the options' defaults; throws std::invalid_argument for an empty run_dir or run list
// or a deadrise with no case.
Plan plan_suite(const ZhaoFaltinsenOptions& options);

std::string mm_label(double dx);  // "6mm"

// The scene of one run: the case file at dx, named zf_<case>_dx_<mm>, with the extra overrides.
// Throws when its run would end before the similarity window.
Scene planned_scene(const Plan& plan, const ZhaoFaltinsenCase& c, double dx,
                    const std::vector<std::string>& overrides);

// What the references left for the notes: the not-available messages (in the order met) and the
// provenance of each digitised curve used.
struct ReferenceNotes {
  std::vector<std::string> missing, provenance;
};

// The similarity peaks table (the project's reference_data/); empty, with a note, when missing.
std::optional<ReferenceTable> load_peak_table(const Plan& plan, ReferenceNotes& notes);

// A case with its references filled in (table row, digitised curve, compared window); no runs.
CaseResult case_with_references(const ZhaoFaltinsenCase& c,
                                const std::optional<ReferenceTable>& table, const Plan& plan,
                                ReferenceNotes& notes);

}  // namespace slamsph::verification::zhao_faltinsen
