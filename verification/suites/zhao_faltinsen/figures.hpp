#pragma once
// The Zhao-Faltinsen suite's figures: per case Cp(zeta) beside the references, the similarity
// collapse, the force coefficient against time and the pressure field of the finest run; over the
// sweep the errors against dx and against wall time.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "verification/report/results.hpp"
#include "verification/suites/zhao_faltinsen/measure.hpp"

namespace slamsph::verification::zhao_faltinsen {

// The finest completed run of the case; null when none completed.
const RunMeasure* finest_completed(const CaseResult& cr);

// Appends the case's figures to res.figures (cp_<case>, and with a completed run collapse_,
// force_ and pressure_field_<case>). figure_dir: where the palette rendering goes (empty: none).
void add_case_figures(SuiteResults& res, const CaseResult& cr,
                      const std::filesystem::path& figure_dir);

// The pressure field of a run's last snapshot near the wedge, in bands of Cp; none when the run
// file has no snapshot. With a figure_dir, a palette-coloured gnuplot rendering beside it.
std::optional<Figure> pressure_field_figure(const CaseResult& cr, const RunMeasure& m,
                                            const std::string& suite,
                                            const std::filesystem::path& figure_dir);

// Appends the convergence and work-precision figures (where they have a series).
void add_sweep_figures(SuiteResults& res, const std::vector<CaseResult>& cases, int threads);

}  // namespace slamsph::verification::zhao_faltinsen
