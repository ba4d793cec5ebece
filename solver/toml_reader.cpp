// Loader and Section of the TOML reading layer: typed reads with ranges, unknown keys rejected
// with a spelling suggestion, the first value error deferred to the end of reading.
#include "solver/toml_reader.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>

namespace slamsph::toml_reader {
namespace {

std::string dotted_name(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

// `key` is `above` or lies under it ("a.b" under "a", "p[0].x" under "p[0]" and under "p").
bool is_under(const std::string& key, const std::string& above) {
  return key == above || (key.size() > above.size() && key.compare(0, above.size(), above) == 0 &&
                          (key[above.size()] == '.' || key[above.size()] == '['));
}

}  // namespace

// ---- Loader

bool Loader::from_override(const std::string& key) const {
  return std::any_of(override_keys_.begin(), override_keys_.end(),
                     [&](const std::string& o) { return is_under(key, o); });
}

// The message with the context of the innermost table around `key` that has one.
std::string Loader::with_context(const std::string& key, const std::string& msg) const {
  const std::string* best = nullptr;
  std::size_t best_size = 0;
  for (const auto& [prefix, text] : contexts_)
    if (is_under(key, prefix) && (!best || prefix.size() >= best_size))
      best = &text, best_size = prefix.size();
  return best ? *best + ": " + msg : msg;
}

InputError Loader::error(const std::string& key, const std::string& msg) const {
  return InputError(from_override(key) ? kOverrideSource : path_, key,
                    flatten(with_context(key, msg)));
}

void Loader::fail(const std::string& key, const std::string& msg) {
  if (!first_) first_ = error(key, msg);
}

void Loader::known(const std::string& prefix, const std::string& key) {
  auto& v = known_[prefix];
  if (std::find(v.begin(), v.end(), key) == v.end()) v.push_back(key);
}

void Loader::finish(const Value& doc) {
  check_unknown("", doc);
  finish_values();
}

void Loader::finish_values() const {
  if (first_) throw *first_;
}

void Loader::check_unknown(const std::string& prefix, const Value& table) const {
  std::vector<std::string> keys;
  for (const auto& kv : table.as_table()) keys.push_back(kv.first);
  std::sort(keys.begin(), keys.end());
  for (const auto& key : keys) {
    const Value& v = table.as_table().at(key);
    const std::string dotted = dotted_name(prefix, key);
    if (!consumed_.count(dotted)) report_unknown(prefix, key, dotted, v);
    if (v.is_table() && descended_.count(dotted)) {
      check_unknown(dotted, v);
    } else if (v.is_array()) {
      const auto& arr = v.as_array();
      for (std::size_t i = 0; i < arr.size(); ++i) {
        const std::string item = dotted + "[" + std::to_string(i) + "]";
        if (arr[i].is_table() && descended_.count(item)) check_unknown(item, arr[i]);
      }
    }
  }
}

void Loader::report_unknown(const std::string& prefix, const std::string& key,
                            const std::string& dotted, const Value& v) const {
  std::string file = path_, where = dotted;
  if (from_override(dotted)) {
    file = kOverrideSource;
  } else {
    // An override inside an unknown table: name the override, not the table.
    for (const auto& o : override_keys_)
      if (o.size() > dotted.size() && is_under(o, dotted)) {
        file = kOverrideSource, where = o;
        break;
      }
  }
  std::string msg = v.is_table() ? "unknown table [" + dotted + "]" : "unknown key";
  const auto it = known_.find(prefix);
  const std::vector<std::string> candidates =
      it == known_.end() ? std::vector<std::string>{} : it->second;
  if (const auto best = closest(key, candidates)) {
    msg += "; did you mean " + quote(dotted_name(prefix, *best)) + "?";
  } else if (!candidates.empty()) {
    msg += prefix.empty() ? "; known tables: " : "; known keys in [" + prefix + "]: ";
    msg += join(candidates);
  }
  throw InputError(file, where, with_context(dotted, msg));
}

// ---- Section

Section::Section(Loader& loader, std::string prefix, const Value* table)
    : L_(loader), prefix_(std::move(prefix)), table_(table) {
  if (table_) L_.descended(prefix_);
}

std::string Section::key_name(const std::string& key) const { return dotted_name(prefix_, key); }

std::size_t Section::line() const { return table_ ? table_->location().line() : 0; }

const Value* Section::find(const std::string& key) {
  L_.known(prefix_, key);
  if (!table_ || !table_->contains(key)) return nullptr;
  L_.consumed(key_name(key));
  return &table_->as_table().at(key);
}

Section Section::table(const std::string& key) {
  const Value* v = find(key);
  if (v && !v->is_table()) {
    fail(key, "expected a table [" + key_name(key) + "], got " + describe(*v));
    v = nullptr;
  }
  return Section(L_, key_name(key), v);
}

const Value* Section::array(const std::string& key) {
  const Value* v = find(key);
  if (v && !v->is_array()) {
    fail(key, "expected an array, got " + describe(*v));
    return nullptr;
  }
  return v;
}

std::vector<Section> Section::tables(const std::string& key) {
  std::vector<Section> out;
  const Value* v = find(key);
  if (!v) return out;
  if (!v->is_array()) {
    fail(key, "expected an array of tables ([[" + key + "]]), got " + describe(*v));
    return out;
  }
  const auto& arr = v->as_array();
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const std::string item = key_name(key) + "[" + std::to_string(i) + "]";
    if (arr[i].is_table())
      out.emplace_back(L_, item, &arr[i]);
    else
      L_.fail(item, "expected a table ([[" + key + "]]), got " + describe(arr[i]));
  }
  return out;
}

void Section::missing(const std::string& key, const std::string& expected) {
  fail(key, "missing required key; expected " + expected);
}

bool Section::number(const std::string& key, double& out, Range<double> range) {
  double x = 0.0;
  if (!any_number(key, x)) return false;
  if (!std::isfinite(x) || !range.ok(x)) {
    fail(key, std::string("expected ") + range.expected + ", got " + show(x));
    return false;
  }
  out = x;
  return true;
}

bool Section::any_number(const std::string& key, double& out) {
  const Value* v = find(key);
  if (!v) return false;
  if (v->is_floating()) {
    out = v->as_floating();
  } else if (v->is_integer()) {
    out = static_cast<double>(v->as_integer());
  } else {
    fail(key, "expected a number, got " + describe(*v));
    return false;
  }
  return true;
}

bool Section::integer(const std::string& key, int& out, Range<int> range) {
  const Value* v = find(key);
  if (!v) return false;
  if (!v->is_integer()) {
    fail(key, "expected an integer, got " + describe(*v));
    return false;
  }
  const std::int64_t x = v->as_integer();
  if (x < INT_MIN || x > INT_MAX || !range.ok(static_cast<int>(x))) {
    fail(key, std::string("expected ") + range.expected + ", got " + std::to_string(x));
    return false;
  }
  out = static_cast<int>(x);
  return true;
}

bool Section::boolean(const std::string& key, bool& out) {
  const Value* v = find(key);
  if (!v) return false;
  if (!v->is_boolean()) {
    fail(key, "expected a boolean (true or false), got " + describe(*v));
    return false;
  }
  out = v->as_boolean();
  return true;
}

bool Section::string(const std::string& key, std::string& out) {
  const Value* v = find(key);
  if (!v) return false;
  if (!v->is_string()) {
    fail(key, "expected a string, got " + describe(*v));
    return false;
  }
  out = v->as_string().str;
  return true;
}

bool Section::choice(const std::string& key, std::size_t& out, const std::string& what,
                     const std::vector<std::string>& names, bool at_once) {
  std::string name;
  if (!string(key, name)) return false;
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    const std::string msg = "unknown " + what + " " + quote(name) + "; expected one of " + join(names);
    if (at_once) throw L_.error(key_name(key), msg);
    fail(key, msg);
    return false;
  }
  out = static_cast<std::size_t>(it - names.begin());
  return true;
}

bool Section::strings(const std::string& key, std::vector<std::string>& out) {
  const Value* v = array(key);
  if (!v) return false;
  const auto& arr = v->as_array();
  std::vector<std::string> got;
  for (std::size_t i = 0; i < arr.size(); ++i) {
    if (!arr[i].is_string()) {
      L_.fail(key_name(key) + "[" + std::to_string(i) + "]",
              "expected a string, got " + describe(arr[i]));
      return false;
    }
    got.push_back(arr[i].as_string().str);
  }
  out = std::move(got);
  return true;
}

bool Section::numbers(const std::string& key, std::vector<double>& out) {
  const Value* v = array(key);
  if (!v) return false;
  const auto& arr = v->as_array();
  std::vector<double> got;
  got.reserve(arr.size());
  for (std::size_t i = 0; i < arr.size(); ++i) {
    if (arr[i].is_floating()) {
      got.push_back(arr[i].as_floating());
    } else if (arr[i].is_integer()) {
      got.push_back(static_cast<double>(arr[i].as_integer()));
    } else {
      L_.fail(key_name(key) + "[" + std::to_string(i) + "]",
              "expected a number, got " + describe(arr[i]));
      return false;
    }
  }
  out = std::move(got);
  return true;
}

bool Section::string_rows(const std::string& key, std::vector<std::vector<std::string>>& out) {
  const Value* v = array(key);
  if (!v) return false;
  const auto& rows = v->as_array();
  std::vector<std::vector<std::string>> got;
  for (std::size_t j = 0; j < rows.size(); ++j) {
    const std::string row_key = key_name(key) + "[" + std::to_string(j) + "]";
    if (!rows[j].is_array()) {
      L_.fail(row_key, "expected an array of strings, got " + describe(rows[j]));
      return false;
    }
    std::vector<std::string> row;
    for (std::size_t k = 0; k < rows[j].as_array().size(); ++k) {
      const Value& cell = rows[j].as_array()[k];
      if (!cell.is_string()) {
        L_.fail(row_key + "[" + std::to_string(k) + "]", "expected a string, got " + describe(cell));
        return false;
      }
      row.push_back(cell.as_string().str);
    }
    got.push_back(std::move(row));
  }
  out = std::move(got);
  return true;
}

}  // namespace slamsph::toml_reader
