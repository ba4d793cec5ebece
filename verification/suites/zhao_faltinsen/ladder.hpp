#pragma once
// The Zhao-Faltinsen suite's run lists and scheme presets, as plan.toml in the case folder gives
// them (one place): the acceptance's resolution ladder in delta/dx and the fine acceptance's, each
// with its deadrises, the coarse variant's spacing and deadrises, the scheme presets (a name and
// its scene overrides) and the presets run by default.
//
// Resolution in delta/dx: Wagner's jet-root thickness delta = V t tan(beta) / 4 per particle
// spacing, taken at t = T = B tan(beta) / (pi V), the end of the similarity window, so
// delta(T) = B tan^2(beta) / (4 pi): the same step of the ladder is the same difficulty at every
// deadrise (README.md beside the case files, "Resolution ladder").
#include <filesystem>
#include <string>
#include <vector>

namespace slamsph::verification::zhao_faltinsen {

struct SchemePreset {
  std::string name;                    // "thesis", "riemann", "delta_plus"
  std::vector<std::string> overrides;  // scene overrides (key=value); none for "thesis"
};

// A ladder of the plan: delta/dx coarse to fine (increasing), the deadrises it judges and the
// presets it runs when none is named (empty: the plan's default presets).
struct PlanLadder {
  std::vector<double> delta_over_dx;
  std::vector<double> deadrises;
  std::vector<std::string> presets;
};

struct PlanFile {
  PlanLadder ladder;                   // [ladder]: the acceptance
  PlanLadder fine_ladder;              // [fine_ladder]: the fine acceptance, one octave finer
  double coarse_dx = 0.0;              // [m], the coarse variant's one step
  std::vector<double> coarse_deadrises;
  std::vector<SchemePreset> presets;   // every preset the suite knows
  std::vector<std::string> default_presets;
};

// Reads plan.toml (throws toml_reader::InputError naming the file, key and line on any error:
// an unknown key, a ladder not increasing, no deadrise, a preset named that is not defined).
PlanFile read_plan_file(const std::filesystem::path& path);

// The preset of that name (throws std::invalid_argument naming the known ones).
const SchemePreset& find_preset(const PlanFile& plan, const std::string& name);

// Wagner's jet-root thickness delta = V t tan(beta) / 4 [m].
double jet_root_thickness(double V, double t, double beta);
// The similarity window T = B tan(beta) / (pi V) [s].
double similarity_window(double breadth, double beta, double V);
// The spacing of a ladder step: delta(T) / (delta/dx), rounded to 3 significant digits in mm so
// that the run is named by it and a command line can give the same double ("9.52mm" is
// --set geometry.dx=9.52e-3).
double ladder_spacing(double breadth, double beta, double V, double delta_over_dx);

}  // namespace slamsph::verification::zhao_faltinsen
