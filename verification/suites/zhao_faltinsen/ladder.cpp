#include "verification/suites/zhao_faltinsen/ladder.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/toml_reader.hpp"
#include "verification/theory/wedge_theory.hpp"

namespace slamsph::verification::zhao_faltinsen {

namespace {

using toml_reader::Section;

bool positive(double v) { return v > 0.0; }

std::vector<SchemePreset> read_presets(Section& doc) {
  std::vector<SchemePreset> out;
  for (Section& t : doc.tables("preset")) {
    SchemePreset p;
    if (!t.string("name", p.name)) t.missing("name", "a preset name");
    t.strings("overrides", p.overrides);
    out.push_back(std::move(p));
  }
  return out;
}

void read_deadrises(Section& t, std::vector<double>& out) {
  if (!t.numbers("deadrises", out) || out.empty())
    t.missing("deadrises", "a list of deadrise angles in degrees");
}

void read_ladder(Section& t, PlanLadder& out) {
  if (!t.numbers("delta_over_dx", out.delta_over_dx) || out.delta_over_dx.empty())
    t.missing("delta_over_dx", "a list of delta/dx, coarse to fine");
  for (std::size_t i = 0; i < out.delta_over_dx.size(); ++i)
    if (!(out.delta_over_dx[i] > 0.0) ||
        (i > 0 && !(out.delta_over_dx[i] > out.delta_over_dx[i - 1])))
      t.fail("delta_over_dx", "expected positive values increasing from coarse to fine");
  read_deadrises(t, out.deadrises);
  t.strings("presets", out.presets);
}

}  // namespace

PlanFile read_plan_file(const std::filesystem::path& path) {
  const auto text = toml_reader::read_text_file(path.string());
  if (!text) throw toml_reader::InputError(path.string(), "", "cannot open for reading");
  const toml_reader::Value root = toml_reader::parse(*text, path.string());
  toml_reader::Loader L(path.string());
  Section doc(L, "", &root);
  PlanFile p;
  Section ladder = doc.table("ladder");
  read_ladder(ladder, p.ladder);
  Section fine = doc.table("fine_ladder");
  read_ladder(fine, p.fine_ladder);
  Section coarse = doc.table("coarse");
  coarse.number("dx", p.coarse_dx, {positive, "a positive spacing in metres"});
  read_deadrises(coarse, p.coarse_deadrises);
  p.presets = read_presets(doc);
  Section presets = doc.table("presets");
  presets.strings("default", p.default_presets);
  L.finish(root);
  const auto check_known = [&](const std::vector<std::string>& names, const char* key) {
    for (const std::string& name : names) {
      bool known = false;
      for (const SchemePreset& s : p.presets) known = known || s.name == name;
      if (!known)
        throw toml_reader::InputError(path.string(), key,
                                      "preset \"" + name + "\" has no [[preset]] table");
    }
  };
  check_known(p.default_presets, "presets.default");
  check_known(p.ladder.presets, "ladder.presets");
  check_known(p.fine_ladder.presets, "fine_ladder.presets");
  return p;
}

const SchemePreset& find_preset(const PlanFile& plan, const std::string& name) {
  std::string known;
  for (const SchemePreset& p : plan.presets) {
    if (p.name == name) return p;
    known += (known.empty() ? "" : ", ") + p.name;
  }
  throw std::invalid_argument(
      fmt::format("zhao_faltinsen: unknown scheme preset \"{}\" (plan.toml has: {})", name, known));
}

double jet_root_thickness(double V, double t, double beta) { return V * t * std::tan(beta) / 4.0; }

double similarity_window(double breadth, double beta, double V) {
  return breadth * std::tan(beta) / (pi * V);
}

double ladder_spacing(double breadth, double beta, double V, double delta_over_dx) {
  const double delta = jet_root_thickness(V, similarity_window(breadth, beta, V), beta);
  // Through text, so that the double is the one "--set geometry.dx=<mm>e-3" gives.
  return std::stod(fmt::format("{:.3g}e-3", 1000.0 * delta / delta_over_dx));
}

}  // namespace slamsph::verification::zhao_faltinsen
