#pragma once
// The case schema as one table: for every key of a case file its table, its name, the Scene member
// it sets, the values it takes (with the words an error message uses), its default (the Scene's
// initial value) and a one-line doc. Reading, the resolved-options writer and `slamsph keys` all
// go through this table, so a key is spelled here and nowhere else.
#include <functional>
#include <string>
#include <vector>

#include "solver/scene.hpp"
#include "solver/scene_physics.hpp"
#include "solver/toml_reader.hpp"

namespace slamsph::scene_schema {

// The tables of a case file, in reading and writing order.
inline constexpr const char* kTables[] = {"scene",   "geometry", "wedge", "motion", "sensors",
                                          "physics", "scheme",   "run",   "health", "output"};
// The array of tables that holds the probes.
inline constexpr const char* kProbes = "probes";

// One key of the schema, over the record it fills (Scene, or Probe for a [[probes]] table).
template <class Record>
struct Option {
  std::string table;  // "geometry"; empty for the fields of a [[probes]] table
  std::string key;    // "dx"
  std::string doc;    // one line: what it is, with its unit
  std::string takes;  // the values it takes, in words: "a positive number of metres"
  bool required = false;
  bool wedge_only = false;  // read and written only in a scene of kind = "wedge"
  // The default when it is a rule resolved before writing ("the tank's centre"); empty when the
  // default is the record's initial value as it stands.
  std::string default_rule;
  // Reads the key from its table into the record; false when absent or invalid (the error is
  // recorded with the Section's loader).
  std::function<bool(toml_reader::Section&, Record&)> read;
  // The member's value as TOML text.
  std::function<std::string(const Record&)> text;
  // The member itself, by address (null for a key that sets no single member, scene.kind).
  std::function<const void*(const Record&)> address;
  // The value the resolved options record, when it differs from `text` (c0, h_over_dx, keel_x).
  std::function<std::string(const Record&, const DerivedQuantities&)> resolved;

  std::string dotted() const { return table.empty() ? std::string(kProbes) + "[]." + key : table + "." + key; }
};

using SceneOption = Option<Scene>;
using ProbeOption = Option<Probe>;

// Every key of the tables in kTables, in order.
const std::vector<SceneOption>& scene_options();
// The keys of one [[probes]] table.
const std::vector<ProbeOption>& probe_options();

// The dotted key of the option that sets `member`, a member of `scene` (or of its wedge): how the
// checks and notes name a key without spelling it a second time. Throws std::logic_error for a
// member that no key sets.
std::string key_of(const Scene& scene, const void* member);
// The same for a member of the probe `index` of `scene`: "probes[2].x".
std::string probe_key_of(const Scene& scene, std::size_t index, const void* member);

// A name that is also used as a file or dataset name: non-empty, one line, no path separator.
bool valid_name(const std::string& s);

}  // namespace slamsph::scene_schema
