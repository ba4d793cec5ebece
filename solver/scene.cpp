// The TOML case-file loader. A case file is parsed with toml11, the --set overrides are written
// into the parsed document, and only then is the document read and checked, so a value from the
// command line goes through exactly the checks a value from the file does.
//
// Reading is done by Section objects, one per TOML table, that record every key they are asked for
// (to suggest a spelling) and every key they find (to reject whatever was not read). Value errors
// are deferred: the whole document is read, then the first unknown key (if any) is reported, then
// the first value error in reading order, then the checks that relate several keys. An unknown
// key is reported first because it is usually the cause of the other errors (a misspelt [scene]
// table also makes scene.name "missing").
#include "solver/scene.hpp"

#include <toml.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "solver/wedge_geometry.hpp"

namespace slamsph {
namespace {

using Value = toml::value;

constexpr const char* kOverrideFile = "--set";

// ---------------------------------------------------------------------------------------------
// Text helpers

// Shortest decimal text that reads back to the same double, always with a '.' or an exponent so
// that TOML reads it as a float.
std::string format_double(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, res.ptr);
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

// The same for messages, where "2" reads better than "2.0".
std::string show(double v) {
  std::string s = format_double(v);
  if (s.size() > 2 && s.compare(s.size() - 2, 2, ".0") == 0) s.resize(s.size() - 2);
  return s;
}

// A TOML basic string literal; also used to quote user text in messages, where it guarantees one
// line (newlines and other control characters are escaped).
std::string quote(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (ch) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\t': out += "\\t"; break;
      case '\n': out += "\\n"; break;
      case '\f': out += "\\f"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20 || c == 0x7f) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
          out += buf;
        } else {
          out += ch;
        }
    }
  }
  return out + "\"";
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

// Joins the lines of a multi-line message into one, dropping toml11's decoration-only lines.
std::string flatten(const std::string& msg) {
  std::istringstream in(msg);
  std::string line, out;
  while (std::getline(in, line)) {
    line = trim(line);
    if (line.empty() || line == "|" || line == "...") continue;
    if (line.rfind("-->", 0) == 0) continue;  // " --> file": the file is already in the prefix
    if (line.rfind("[error]", 0) == 0) line = trim(line.substr(7));
    if (!out.empty()) out += ' ';
    out += line;
  }
  // One line, with runs of blanks (caret alignment, now meaningless) collapsed.
  std::string flat;
  for (char c : out) {
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    if (c == ' ' && !flat.empty() && flat.back() == ' ') continue;
    flat += c;
  }
  return flat;
}

// "a string (\"abc\")": what a TOML value is, for "expected X, got Y".
std::string describe(const Value& v) {
  switch (v.type()) {
    case toml::value_t::boolean: return std::string("a boolean (") + (v.as_boolean() ? "true" : "false") + ")";
    case toml::value_t::integer: return "an integer (" + std::to_string(v.as_integer()) + ")";
    case toml::value_t::floating: return "a floating-point number (" + format_double(v.as_floating()) + ")";
    case toml::value_t::string: return "a string (" + quote(v.as_string().str) + ")";
    case toml::value_t::array: return "an array";
    case toml::value_t::table: return "a table";
    case toml::value_t::offset_datetime:
    case toml::value_t::local_datetime:
    case toml::value_t::local_date:
    case toml::value_t::local_time: return "a date/time";
    case toml::value_t::empty: break;
  }
  return "an empty value";
}

// Optimal-string-alignment distance (Levenshtein plus adjacent transpositions).
std::size_t edit_distance(const std::string& a, const std::string& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::optional<std::string> closest(const std::string& key, const std::vector<std::string>& known) {
  std::optional<std::string> best;
  std::size_t best_d = SIZE_MAX;
  const std::string lk = lower(key);
  for (const auto& k : known) {
    const std::size_t d = edit_distance(lk, lower(k));
    const std::size_t limit = std::min(key.size(), k.size()) >= 5 ? 2 : 1;
    if (d <= limit && d < best_d) best = k, best_d = d;
  }
  return best;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

std::string kernel_names() {
  std::vector<std::string> names;
  for (const KernelType k :
       {KernelType::Quintic, KernelType::CubicSpline, KernelType::WendlandC2, KernelType::Gaussian})
    names.push_back(to_string(k));
  return join(names);
}

const char* motion_name(MotionKind k) {
  switch (k) {
    case MotionKind::ConstantVelocity: return "constant_velocity";
    case MotionKind::ConstantAcceleration: return "constant_acceleration";
    case MotionKind::FreeFall: return "free_fall";
  }
  return "constant_velocity";
}

const char* sensor_reading_name(SensorReading r) {
  return r == SensorReading::Shepard ? "shepard" : "linear";
}

const char* kind_name(SceneKind k) {
  switch (k) {
    case SceneKind::Tank: return "tank";
    case SceneKind::Wedge: return "wedge";
  }
  return "tank";
}

std::optional<SceneKind> kind_from_string(const std::string& s) {
  if (s == "tank") return SceneKind::Tank;
  if (s == "wedge") return SceneKind::Wedge;
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------------
// Reading

class Loader {
 public:
  Loader(std::string path, std::vector<std::string> override_keys)
      : path_(std::move(path)), override_keys_(std::move(override_keys)) {}

  // A value under `key` was set by an override (the key itself or a table above it).
  bool from_override(const std::string& key) const {
    for (const auto& o : override_keys_)
      if (key == o || (key.size() > o.size() && key.compare(0, o.size(), o) == 0 &&
                       (key[o.size()] == '.' || key[o.size()] == '[')))
        return true;
    return false;
  }
  SceneError error(const std::string& key, const std::string& msg) const {
    return SceneError(from_override(key) ? kOverrideFile : path_, key, flatten(msg));
  }
  void fail(const std::string& key, const std::string& msg) {
    if (!first_) first_ = error(key, msg);
  }

  void known(const std::string& prefix, const std::string& key) {
    auto& v = known_[prefix];
    if (std::find(v.begin(), v.end(), key) == v.end()) v.push_back(key);
  }
  void consumed(const std::string& dotted) { consumed_.insert(dotted); }
  void descended(const std::string& dotted) { descended_.insert(dotted); }

  // Throws for the first key in the document that nothing read, then for the first value error.
  void finish(const Value& doc) {
    check_unknown("", doc);
    if (first_) throw *first_;
  }

 private:
  static std::string name(const std::string& prefix, const std::string& key) {
    return prefix.empty() ? key : prefix + "." + key;
  }

  void check_unknown(const std::string& prefix, const Value& table) {
    std::vector<std::string> keys;
    for (const auto& kv : table.as_table()) keys.push_back(kv.first);
    std::sort(keys.begin(), keys.end());
    for (const auto& key : keys) {
      const Value& v = table.as_table().at(key);
      const std::string dotted = name(prefix, key);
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

  [[noreturn]] void report_unknown(const std::string& prefix, const std::string& key,
                                   const std::string& dotted, const Value& v) const {
    std::string file = path_, where = dotted;
    if (from_override(dotted)) {
      file = kOverrideFile;
    } else {
      // An override inside an unknown table: name the override, not the table.
      for (const auto& o : override_keys_)
        if (o.size() > dotted.size() && o.compare(0, dotted.size(), dotted) == 0 &&
            (o[dotted.size()] == '.' || o[dotted.size()] == '[')) {
          file = kOverrideFile, where = o;
          break;
        }
    }
    std::string msg = v.is_table() ? "unknown table [" + dotted + "]" : "unknown key";
    const auto it = known_.find(prefix);
    const std::vector<std::string> candidates = it == known_.end() ? std::vector<std::string>{} : it->second;
    if (const auto best = closest(key, candidates)) {
      msg += "; did you mean " + quote(name(prefix, *best)) + "?";
    } else if (!candidates.empty()) {
      msg += prefix.empty() ? "; known tables: " : "; known keys in [" + prefix + "]: ";
      msg += join(candidates);
    }
    throw SceneError(file, where, msg);
  }

  std::string path_;
  std::vector<std::string> override_keys_;
  std::optional<SceneError> first_;
  std::map<std::string, std::vector<std::string>> known_;
  std::set<std::string> consumed_, descended_;
};

// One TOML table being read. `table` is null when the table is absent (every key then keeps its
// default, and a required key is reported missing).
class Section {
 public:
  Section(Loader& loader, std::string prefix, const Value* table)
      : L_(loader), prefix_(std::move(prefix)), table_(table) {
    if (table_) L_.descended(prefix_);
  }

  std::string key_name(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }
  const std::string& prefix() const { return prefix_; }

  // The value under `key`, or null; records the key as known and, if present, as read.
  const Value* find(const std::string& key) {
    L_.known(prefix_, key);
    if (!table_ || !table_->contains(key)) return nullptr;
    L_.consumed(key_name(key));
    return &table_->as_table().at(key);
  }

  // A sub-table, e.g. [geometry] of the document.
  Section table(const std::string& key) {
    const Value* v = find(key);
    if (v && !v->is_table()) {
      L_.fail(key_name(key), "expected a table [" + key_name(key) + "], got " + describe(*v));
      v = nullptr;
    }
    return Section(L_, key_name(key), v);
  }

  void missing(const std::string& key, const std::string& expected) {
    L_.fail(key_name(key), "missing required key; expected " + expected);
  }

  // A finite number satisfying `ok`; integers are accepted. Returns whether a valid value was read.
  template <class Ok>
  bool number(const std::string& key, double& out, const std::string& expected, Ok ok) {
    const Value* v = find(key);
    if (!v) return false;
    double x = 0.0;
    if (v->is_floating()) {
      x = v->as_floating();
    } else if (v->is_integer()) {
      x = static_cast<double>(v->as_integer());
    } else {
      L_.fail(key_name(key), "expected a number, got " + describe(*v));
      return false;
    }
    if (!std::isfinite(x) || !ok(x)) {
      L_.fail(key_name(key), "expected " + expected + ", got " + show(x));
      return false;
    }
    out = x;
    return true;
  }

  // An integer satisfying `ok`; a float is a type error.
  template <class Ok>
  bool integer(const std::string& key, int& out, const std::string& expected, Ok ok) {
    const Value* v = find(key);
    if (!v) return false;
    if (!v->is_integer()) {
      L_.fail(key_name(key), "expected an integer, got " + describe(*v));
      return false;
    }
    const std::int64_t x = v->as_integer();
    if (x < INT_MIN || x > INT_MAX || !ok(static_cast<int>(x))) {
      L_.fail(key_name(key), "expected " + expected + ", got " + std::to_string(x));
      return false;
    }
    out = static_cast<int>(x);
    return true;
  }

  bool boolean(const std::string& key, bool& out) {
    const Value* v = find(key);
    if (!v) return false;
    if (!v->is_boolean()) {
      L_.fail(key_name(key), "expected a boolean (true or false), got " + describe(*v));
      return false;
    }
    out = v->as_boolean();
    return true;
  }

  // A string naming one of a fixed set of options: out takes the matching value; anything else is
  // reported as "unknown <what> "<s>"; expected one of <names>".
  template <class E>
  void choice(const std::string& key, E& out, const std::string& what,
              std::initializer_list<std::pair<const char*, E>> options) {
    std::string name;
    if (!string(key, name)) return;
    std::vector<std::string> names;
    for (const auto& [n, value] : options) {
      if (name == n) {
        out = value;
        return;
      }
      names.emplace_back(n);
    }
    L_.fail(key_name(key), "unknown " + what + " " + quote(name) + "; expected one of " + join(names));
  }

  bool string(const std::string& key, std::string& out) {
    const Value* v = find(key);
    if (!v) return false;
    if (!v->is_string()) {
      L_.fail(key_name(key), "expected a string, got " + describe(*v));
      return false;
    }
    out = v->as_string().str;
    return true;
  }

 private:
  Loader& L_;
  std::string prefix_;
  const Value* table_;
};

// Predicates for the ranges.
const auto positive = [](double x) { return x > 0.0; };
const auto non_negative = [](double x) { return x >= 0.0; };
const auto any_finite = [](double) { return true; };
const auto open_unit = [](double x) { return x > 0.0 && x < 1.0; };

// A name that is also used as a file or dataset name: non-empty, one line, no path separator.
bool valid_name(const std::string& s) {
  if (s.empty()) return false;
  for (const char c : s)
    if (c == '/' || c == '\\' || static_cast<unsigned char>(c) < 0x20) return false;
  return true;
}

// [geometry] of a tank: dx (every kind has it) plus the tank's dimensions.
void read_tank_geometry(Section& g, Scene& s) {
  g.number("tank_width", s.tank.width, "a positive number of metres", positive);
  g.number("tank_height", s.tank.height, "a positive number of metres", positive);
  g.number("water_depth", s.tank.water_depth, "a positive number of metres", positive);
  g.integer("wall_layers", s.tank.wall_layers, "an integer >= 1", [](int n) { return n >= 1; });
}

// [wedge], [motion] and [sensors] of a wedge scene.
void read_wedge(Section& root, Scene& s) {
  {
    Section w = root.table("wedge");
    WedgeGeometry& g = s.wedge;
    w.number("deadrise_deg", g.deadrise_deg, "a deadrise angle in degrees, 0 < angle < 90",
             [](double x) { return x > 0.0 && x < 90.0; });
    w.number("breadth", g.breadth, "a positive number of metres", positive);
    w.number("height", g.height, "a positive number of metres", positive);
    w.number("keel_x", g.keel_x, "a position in metres >= 0 (default: the tank's centre)",
             non_negative);
    w.number("drop_height", g.drop_height, "a height of the keel above the water >= 0 in metres",
             non_negative);
    w.integer("layers", g.layers, "an integer >= 0 (0 = a filled body)", [](int n) { return n >= 0; });
  }
  {
    Section m = root.table("motion");
    m.choice("kind", s.motion.kind, "motion",
             {{"constant_velocity", MotionKind::ConstantVelocity},
              {"constant_acceleration", MotionKind::ConstantAcceleration},
              {"free_fall", MotionKind::FreeFall}});
    m.number("velocity", s.motion.velocity, "a downward speed >= 0 in m/s", non_negative);
    m.number("acceleration", s.motion.acceleration, "a downward acceleration in m/s^2", any_finite);
    m.number("body_density", s.motion.body_density,
             "a density >= 0 in kg/m^3 (0 = the fluid's rho0)", non_negative);
    m.number("body_mass", s.motion.body_mass,
             "a mass per unit depth >= 0 in kg/m (0 = body_density x area)", non_negative);
    m.boolean("rotation", s.motion.rotation);
    m.number("angular_velocity", s.motion.angular_velocity,
             "a rotation rate in rad/s (counter-clockwise)", any_finite);
  }
  {
    Section t = root.table("sensors");
    t.integer("count", s.sensors.count, "an integer >= 1", [](int n) { return n >= 1; });
    t.number("offset", s.sensors.offset, "a distance from the face >= 0 in units of dx",
             non_negative);
    t.choice("reading", s.sensors.reading, "sensor reading",
             {{"shepard", SensorReading::Shepard}, {"linear", SensorReading::Linear}});
  }
}

void check_wedge(Scene& s, Loader& L) {
  const WedgeGeometry& w = s.wedge;
  if (s.motion.angular_velocity != 0.0 &&
      !(s.motion.kind == MotionKind::FreeFall && s.motion.rotation))
    L.fail("motion.angular_velocity", "expected 0 unless the body falls freely with rotation = "
                                      "true, got " + show(s.motion.angular_velocity));
  const double half = 0.5 * w.breadth;
  const double keel = s.wedge_keel_x();
  if (keel - half < 0.0 || keel + half > s.tank.width)
    L.fail(w.keel_x >= 0.0 ? "wedge.keel_x" : "wedge.breadth",
           "expected the wedge (breadth " + show(w.breadth) + " m, keel at x = " + show(keel) +
               " m) to fit inside the tank width " + show(s.tank.width) + " m");
  if (w.height < 2.0 * s.dx)
    L.fail("wedge.height", "expected a wedge at least 2 dx high, got " + show(w.height));
  // A steep wedge whose top cuts its faces below the knuckles is a thin V: its top half-width
  // height / tan(beta) must hold the first particle ring, half a spacing inside each face.
  const bool deadrise_valid = w.deadrise_deg > 0.0 && w.deadrise_deg < 90.0;
  const double top_half = deadrise_valid ? wedge_outline(w).right_knuckle.x : half;
  if (w.breadth < 2.0 * s.dx)
    L.fail("wedge.breadth", "expected a wedge at least 2 dx wide, got " + show(w.breadth));
  else if (w.height >= 2.0 * s.dx && top_half < s.dx)
    L.fail("wedge.deadrise_deg",
           "expected a wedge at least 2 dx wide at its top: at deadrise " + show(w.deadrise_deg) +
               " deg the faces reach the height " + show(w.height) + " m at a width of " +
               show(2.0 * top_half) + " m, below 2 dx = " + show(2.0 * s.dx) +
               " m (lower the deadrise or raise wedge.height)");
  if (s.motion.kind == MotionKind::ConstantVelocity && !(s.motion.velocity > 0.0))
    L.fail("motion.velocity", "expected a positive entry speed for constant_velocity, got " +
                                  show(s.motion.velocity));
  if (s.motion.kind == MotionKind::FreeFall && w.drop_height > 0.0 && s.gravity >= 0.0 &&
      !(s.motion.velocity > 0.0))
    L.fail("physics.gravity", "expected downward gravity (or a start speed) to bring the falling "
                              "wedge down to the water, got " + show(s.gravity));
  if (s.motion.kind == MotionKind::ConstantAcceleration && w.drop_height > 0.0 &&
      !(s.motion.velocity > 0.0 || s.motion.acceleration > 0.0))
    L.fail("motion.acceleration", "expected a downward acceleration or speed that brings the "
                                  "wedge down to the water, got " + show(s.motion.acceleration));
}

void read_physics(Section& root, Scene& s) {
  Section t = root.table("physics");
  t.number("gravity", s.gravity, "a finite vertical acceleration in m/s^2", any_finite);
  t.number("rho0", s.fluid.rho0, "a positive density in kg/m^3", positive);
  t.number("c0", s.fluid.c0, "a sound speed >= 0 in m/s (0 = 10 sqrt(2 g H))", non_negative);
  t.number("gamma", s.fluid.gamma, "a Tait exponent >= 1", [](double x) { return x >= 1.0; });
  t.number("viscosity", s.fluid.viscosity, "a kinematic viscosity >= 0 in m^2/s", non_negative);
}

void read_scheme(Section& root, Scene& s, Loader& L) {
  Section t = root.table("scheme");
  SchemeOptions& o = s.scheme;
  std::string kernel;
  if (t.string("kernel", kernel)) {
    if (const auto k = kernel_from_string(kernel))
      o.kernel = *k;
    else
      L.fail(t.key_name("kernel"), "unknown kernel " + quote(kernel) + "; expected one of " + kernel_names());
  }
  t.number("h_over_dx", o.h_over_dx, "0 (the kernel's default) or a ratio h/dx in [0.5, 3]",
           [](double x) { return x == 0.0 || (x >= 0.5 && x <= 3.0); });
  t.boolean("gradient_correction", o.gradient_correction);
  t.boolean("correct_pressure_gradient", o.correct_pressure_gradient);
  t.integer("density_filter_interval", o.density_filter_interval, "an integer >= 0 (0 = off)",
            [](int n) { return n >= 0; });
  t.boolean("filter_free_surface", o.filter_free_surface);
  t.boolean("free_surface_correction", o.free_surface_correction);
  t.number("free_surface_threshold", o.free_surface_threshold, "a fraction strictly between 0 and 1",
           open_unit);
  t.number("free_surface_epsilon", o.free_surface_epsilon, "a number in [0, 1]",
           [](double x) { return x >= 0.0 && x <= 1.0; });
  t.boolean("shifting", o.shifting);
  t.number("shifting_coefficient", o.shifting_coefficient, "a number >= 0", non_negative);
  t.number("density_diffusion", o.density_diffusion, "a number in [0, 1] (0 = off)",
           [](double x) { return x >= 0.0 && x <= 1.0; });
  t.boolean("viscosity", o.viscosity);
  t.boolean("viscous_penalty", o.viscous_penalty);
  t.number("solid_viscosity", o.solid_viscosity, "a positive kinematic viscosity in m^2/s", positive);
  std::string wall;
  if (t.string("wall_pressure", wall)) {
    if (wall == "continuity")
      o.wall_pressure = WallPressure::Continuity;
    else if (wall == "extrapolated")
      o.wall_pressure = WallPressure::Extrapolated;
    else
      L.fail(t.key_name("wall_pressure"),
             "unknown wall pressure " + quote(wall) + "; expected \"continuity\" or \"extrapolated\"");
  }
  t.number("cfl", o.cfl, "a CFL number in (0, 10]", [](double x) { return x > 0.0 && x <= 10.0; });
}

void read_run(Section& root, Scene& s) {
  Section t = root.table("run");
  t.number("end_time", s.run.end_time, "a positive number of seconds", positive);
  t.integer("threads", s.run.threads, "an integer >= 0 (0 = OpenMP default)", [](int n) { return n >= 0; });
}

void read_health(Section& root, Scene& s) {
  Section t = root.table("health");
  t.number("max_density_deviation", s.health.max_density_deviation, "a positive fraction", positive);
  t.number("dt_floor_fraction", s.health.dt_floor_fraction, "a fraction strictly between 0 and 1",
           open_unit);
  t.number("domain_margin", s.health.domain_margin, "a number of metres >= 0", non_negative);
}

void read_output(Section& root, Scene& s, Loader& L) {
  Section t = root.table("output");
  if (t.string("directory", s.output.directory) && s.output.directory.empty())
    L.fail(t.key_name("directory"), "expected a non-empty directory name, got \"\"");
  t.number("snapshot_interval", s.output.snapshot_interval,
           "a number of seconds >= 0 (0 = no snapshots)", non_negative);
  t.integer("series_every", s.output.series_every, "an integer >= 1", [](int n) { return n >= 1; });
  t.integer("progress_every", s.output.progress_every, "an integer >= 1", [](int n) { return n >= 1; });
}

void read_probes(Section& root, Scene& s, Loader& L) {
  const Value* v = root.find("probes");
  if (!v) return;
  if (!v->is_array()) {
    L.fail("probes", "expected an array of tables ([[probes]]), got " + describe(*v));
    return;
  }
  const auto& arr = v->as_array();
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const std::string item = "probes[" + std::to_string(i) + "]";
    if (!arr[i].is_table()) {
      L.fail(item, "expected a table with name, x and y, got " + describe(arr[i]));
      continue;
    }
    Section t(L, item, &arr[i]);
    Probe p;
    if (t.string("name", p.name)) {
      if (!valid_name(p.name)) {
        L.fail(t.key_name("name"), "expected a non-empty name without '/', '\\' or control characters, got " +
                                       quote(p.name));
      } else {
        for (std::size_t j = 0; j < s.probes.size(); ++j)
          if (s.probes[j].name == p.name)
            L.fail(t.key_name("name"), "duplicate probe name " + quote(p.name) + " (also probes[" +
                                           std::to_string(j) + "].name)");
      }
    } else if (!t.find("name")) {
      t.missing("name", "a string naming the probe");
    }
    if (!t.number("x", p.x, "a position in metres", any_finite) && !t.find("x"))
      t.missing("x", "a position in metres");
    if (!t.number("y", p.y, "a position in metres", any_finite) && !t.find("y"))
      t.missing("y", "a position in metres");
    s.probes.push_back(p);
  }
}

// Checks that relate several keys; run only once every key read was valid.
// The scheme options that depend on the scene: the viscous penalty needs a solid.
void check_scheme(const Scene& s, Loader& L) {
  if (s.scheme.viscous_penalty && s.kind != SceneKind::Wedge)
    L.fail("scheme.viscous_penalty", "expected false in a scene without a solid body (kind = \"" +
                                         std::string(kind_name(s.kind)) +
                                         "\"): the viscous penalty acts between fluid and solid");
  if (s.scheme.viscous_penalty && s.scheme.solid_viscosity <= s.fluid.viscosity)
    L.fail("scheme.solid_viscosity", "expected a solid viscosity above the fluid's (" +
                                         show(s.fluid.viscosity) + " m^2/s), got " +
                                         show(s.scheme.solid_viscosity));
}

void check_tank(Scene& s, Loader& L) {
  const TankGeometry& t = s.tank;
  if (t.water_depth > t.height) {
    L.fail("geometry.water_depth", "expected a still-water depth no larger than the tank height (" +
                                       show(t.height) + " m), got " + show(t.water_depth));
  }
  const double fit = 4.0 * s.dx * (1.0 - 1e-9);
  if (t.width < fit || t.water_depth < fit) {
    L.fail("geometry.dx", "expected a spacing that fits at least 4 particles across the tank width (" +
                              show(t.width) + " m) and the water depth (" +
                              show(t.water_depth) + " m), got " + show(s.dx));
  }
  for (std::size_t i = 0; i < s.probes.size(); ++i) {
    const Probe& p = s.probes[i];
    const std::string item = "probes[" + std::to_string(i) + "]";
    if (p.x < 0.0 || p.x > t.width)
      L.fail(item + ".x", "expected a position inside the tank, 0 <= x <= " + show(t.width) +
                              " m, got " + show(p.x));
    else if (p.y < 0.0 || p.y > t.height)
      L.fail(item + ".y", "expected a position inside the tank, 0 <= y <= " + show(t.height) +
                              " m, got " + show(p.y));
  }
}

// ---------------------------------------------------------------------------------------------
// Overrides

struct KeyPart {
  std::string name;
  std::optional<std::size_t> index;  // "probes[2]"
};

bool bare_key_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
}

// "a.b[2].c" -> parts; nullopt when malformed.
std::optional<std::vector<KeyPart>> split_key(const std::string& key) {
  std::vector<KeyPart> parts;
  std::size_t i = 0;
  while (true) {
    KeyPart p;
    while (i < key.size() && bare_key_char(key[i])) p.name += key[i++];
    if (p.name.empty()) return std::nullopt;
    if (i < key.size() && key[i] == '[') {
      const std::size_t close = key.find(']', i);
      if (close == std::string::npos || close == i + 1) return std::nullopt;
      const std::string digits = key.substr(i + 1, close - i - 1);
      if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) return std::nullopt;
      p.index = std::stoul(digits);
      i = close + 1;
    }
    parts.push_back(p);
    if (i == key.size()) return parts;
    if (key[i] != '.') return std::nullopt;
    ++i;
  }
}

std::string canonical(const std::vector<KeyPart>& parts) {
  std::string s;
  for (const auto& p : parts) {
    if (!s.empty()) s += '.';
    s += p.name;
    if (p.index) s += "[" + std::to_string(*p.index) + "]";
  }
  return s;
}

// The override's value as TOML; text that is not a TOML value is taken as a string.
Value parse_override_value(const std::string& raw) {
  try {
    std::istringstream in("v = " + raw);
    const Value doc = toml::parse(in, kOverrideFile);
    if (doc.is_table() && doc.as_table().size() == 1 && doc.contains("v")) return doc.as_table().at("v");
  } catch (const std::exception&) {
  }
  return Value(raw);
}

// Writes one override into the document and returns its canonical dotted key.
std::string apply_override(Value& doc, const std::string& arg) {
  const auto eq = arg.find('=');
  if (eq == std::string::npos) throw SceneError(kOverrideFile, arg, "expected key=value");
  const std::string key = trim(arg.substr(0, eq));
  const auto parts = split_key(key);
  if (!parts)
    throw SceneError(kOverrideFile, key,
                     "expected a dotted key such as scheme.cfl or probes[0].x before '=' in " + quote(arg));
  const std::string name = canonical(*parts);
  Value value = parse_override_value(trim(arg.substr(eq + 1)));

  Value* cur = &doc;
  for (std::size_t i = 0; i < parts->size(); ++i) {
    const KeyPart& p = (*parts)[i];
    const bool last = i + 1 == parts->size();
    if (!cur->is_table())
      throw SceneError(kOverrideFile, name, "cannot set it: the value above it is " + describe(*cur) + ", not a table");
    auto& table = cur->as_table();
    if (p.index) {
      const auto it = table.find(p.name);
      const std::size_t have = it != table.end() && it->second.is_array() ? it->second.as_array().size() : 0;
      if (*p.index >= have)
        throw SceneError(kOverrideFile, name,
                         "no element " + std::to_string(*p.index) + " in " + p.name + " (it has " +
                             std::to_string(have) + ", counted from 0)");
      cur = &it->second.as_array()[*p.index];
      if (last) *cur = value;
    } else if (last) {
      table[p.name] = value;
    } else {
      if (!table.count(p.name)) table[p.name] = Value(toml::table{});
      cur = &table[p.name];
    }
  }
  return name;
}

// ---------------------------------------------------------------------------------------------

Scene read_document(Value doc, const std::string& path, const std::vector<std::string>& overrides) {
  std::vector<std::string> override_keys;
  for (const auto& o : overrides) override_keys.push_back(apply_override(doc, o));

  Scene s;
  s.source_path = path;
  s.overrides = overrides;
  Loader L(path, override_keys);
  Section root(L, "", &doc);

  // [scene]
  {
    Section t = root.table("scene");
    if (t.string("name", s.name)) {
      if (!valid_name(s.name))
        L.fail("scene.name", "expected a non-empty name without '/', '\\' or control characters (it names "
                             "the run file), got " + quote(s.name));
    } else if (!t.find("name")) {
      t.missing("name", "a string naming the run");
    }
    std::string kind = kind_name(s.kind);
    if (t.string("kind", kind)) {
      const auto k = kind_from_string(kind);
      // Which tables exist depends on the kind, so an unknown kind is reported at once.
      if (!k)
        throw L.error("scene.kind", "unknown scene kind " + quote(kind) + "; expected one of tank, wedge");
      s.kind = *k;
    }
  }

  // [geometry]: dx for every kind, then the kind's own keys.
  {
    Section g = root.table("geometry");
    if (!g.number("dx", s.dx, "a positive number of metres", positive) && !g.find("dx"))
      g.missing("dx", "a positive number of metres");
    switch (s.kind) {
      case SceneKind::Tank: read_tank_geometry(g, s); break;
      case SceneKind::Wedge: read_tank_geometry(g, s); break;  // a wedge scene has a tank too
    }
  }
  if (s.kind == SceneKind::Wedge) read_wedge(root, s);

  read_physics(root, s);
  read_scheme(root, s, L);
  read_run(root, s);
  read_health(root, s);
  read_output(root, s, L);
  read_probes(root, s, L);

  L.finish(doc);
  check_tank(s, L);
  check_scheme(s, L);
  if (s.kind == SceneKind::Wedge) check_wedge(s, L);
  L.finish(doc);
  return s;
}

}  // namespace

std::string to_string(WallPressure w) {
  return w == WallPressure::Continuity ? "continuity" : "extrapolated";
}

// h = h_over_dx * dx, with h_over_dx = 0 meaning the kernel's default.
double Scene::smoothing_length() const {
  const double ratio = scheme.h_over_dx > 0.0 ? scheme.h_over_dx : default_h_over_dx(scheme.kernel);
  return ratio * dx;
}

// c0 when set; otherwise ten times the largest free-fall speed sqrt(2 g H) of the still water
// (H the still-water depth), so that the Mach number stays below about 0.1. With no gravity (or no
// depth) that rule gives 0, and 10 m/s is used instead: set physics.c0 for such a case.
double Scene::sound_speed() const {
  if (fluid.c0 > 0.0) return fluid.c0;
  const double speed = std::max(std::sqrt(2.0 * std::abs(gravity) * tank.water_depth), entry_speed());
  if (speed > 0.0) return 10.0 * speed;
  return 10.0;
}

// The body's speed at contact: V, or v0 + a tau after falling the drop height.
double Scene::entry_speed() const {
  if (kind != SceneKind::Wedge) return 0.0;
  const double v0 = motion.velocity, a = wedge.drop_height;
  if (motion.kind == MotionKind::FreeFall) return std::sqrt(v0 * v0 + 2.0 * std::abs(gravity) * a);
  if (motion.kind == MotionKind::ConstantAcceleration)
    return std::sqrt(std::max(0.0, v0 * v0 + 2.0 * motion.acceleration * a));
  return v0;
}

std::vector<std::string> Scene::advisories() const {
  std::vector<std::string> notes;
  const double c0 = sound_speed(), v = entry_speed();
  if (v > 0.0 && c0 < 10.0 * v)
    notes.push_back("physics.c0 = " + show(c0) + " m/s is " + show(std::round(10.0 * c0 / v) / 10.0) +
                    " times the wedge's entry speed " + show(v) +
                    " m/s; the thesis asks for at least 10 times the fastest flow (after (3.33)), "
                    "and the jets run faster than the body");
  const double support = support_factor(scheme.kernel) * smoothing_length() / dx;  // in dx
  if (tank.wall_layers < support * (1.0 - 1e-9))
    notes.push_back("geometry.wall_layers = " + std::to_string(tank.wall_layers) +
                    " is thinner than the kernel's support, " + show(std::round(100.0 * support) / 100.0) +
                    " dx: fluid next to the walls misses part of its support (the thesis uses 4 "
                    "layers at h = 1.33 dx)");
  return notes;
}

// Time from the start to the keel's contact: drop_height = v0 tau + a tau^2 / 2.
double Scene::contact_delay() const {
  if (kind != SceneKind::Wedge || wedge.drop_height <= 0.0) return 0.0;
  const double a = wedge.drop_height, v0 = motion.velocity;
  if (motion.kind == MotionKind::ConstantVelocity) return a / v0;
  // Free fall in air: the fluid does not reach the body before contact.
  const double acc = motion.kind == MotionKind::FreeFall ? std::abs(gravity) : motion.acceleration;
  if (std::abs(acc) < 1e-300) return a / v0;
  const double disc = v0 * v0 + 2.0 * acc * a;
  return (-v0 + std::sqrt(std::max(0.0, disc))) / acc;
}

std::string Scene::resolved_options() const {
  std::ostringstream o;
  const auto num = [&o](const char* k, double v) { o << k << " = " << format_double(v) << '\n'; };
  const auto integer = [&o](const char* k, int v) { o << k << " = " << v << '\n'; };
  const auto flag = [&o](const char* k, bool v) { o << k << " = " << (v ? "true" : "false") << '\n'; };
  const auto str = [&o](const char* k, const std::string& v) { o << k << " = " << quote(v) << '\n'; };

  o << "[scene]\n";
  str("name", name);
  str("kind", kind_name(kind));

  o << "\n[geometry]\n";
  num("dx", dx);
  num("tank_width", tank.width);
  num("tank_height", tank.height);
  num("water_depth", tank.water_depth);
  integer("wall_layers", tank.wall_layers);
  if (kind == SceneKind::Wedge) {
    o << "\n[wedge]\n";
    num("deadrise_deg", wedge.deadrise_deg);
    num("breadth", wedge.breadth);
    num("height", wedge.height);
    num("keel_x", wedge_keel_x());
    num("drop_height", wedge.drop_height);
    integer("layers", wedge.layers);
    o << "\n[motion]\n";
    str("kind", motion_name(motion.kind));
    num("velocity", motion.velocity);
    num("acceleration", motion.acceleration);
    num("body_density", motion.body_density);
    num("body_mass", motion.body_mass);
    flag("rotation", motion.rotation);
    num("angular_velocity", motion.angular_velocity);
    o << "\n[sensors]\n";
    integer("count", sensors.count);
    num("offset", sensors.offset);
    str("reading", sensor_reading_name(sensors.reading));
  }

  o << "\n[physics]\n";
  num("gravity", gravity);
  num("rho0", fluid.rho0);
  num("c0", sound_speed());
  num("gamma", fluid.gamma);
  num("viscosity", fluid.viscosity);

  o << "\n[scheme]\n";
  str("kernel", to_string(scheme.kernel));
  num("h_over_dx", scheme.h_over_dx > 0.0 ? scheme.h_over_dx : default_h_over_dx(scheme.kernel));
  flag("gradient_correction", scheme.gradient_correction);
  flag("correct_pressure_gradient", scheme.correct_pressure_gradient);
  integer("density_filter_interval", scheme.density_filter_interval);
  flag("filter_free_surface", scheme.filter_free_surface);
  flag("free_surface_correction", scheme.free_surface_correction);
  num("free_surface_threshold", scheme.free_surface_threshold);
  num("free_surface_epsilon", scheme.free_surface_epsilon);
  flag("shifting", scheme.shifting);
  num("shifting_coefficient", scheme.shifting_coefficient);
  // Written only when on, so that the resolved options of runs without it stay those of the
  // run files made before it existed (the suites reuse a run whose options are equal).
  if (scheme.density_diffusion > 0.0) num("density_diffusion", scheme.density_diffusion);
  flag("viscosity", scheme.viscosity);
  flag("viscous_penalty", scheme.viscous_penalty);
  num("solid_viscosity", scheme.solid_viscosity);
  str("wall_pressure", to_string(scheme.wall_pressure));
  num("cfl", scheme.cfl);

  o << "\n[run]\n";
  num("end_time", run.end_time);
  integer("threads", run.threads);

  o << "\n[health]\n";
  num("max_density_deviation", health.max_density_deviation);
  num("dt_floor_fraction", health.dt_floor_fraction);
  num("domain_margin", health.domain_margin);

  o << "\n[output]\n";
  str("directory", output.directory);
  num("snapshot_interval", output.snapshot_interval);
  integer("series_every", output.series_every);
  integer("progress_every", output.progress_every);

  for (const Probe& p : probes) {
    o << "\n[[probes]]\n";
    str("name", p.name);
    num("x", p.x);
    num("y", p.y);
  }
  return o.str();
}

Scene parse_scene(const std::string& text, const std::string& path, const std::vector<std::string>& overrides) {
  Value doc;
  try {
    std::istringstream in(text);
    doc = toml::parse(in, path);
  } catch (const toml::syntax_error& e) {
    throw SceneError(path, "", "TOML syntax error at line " + std::to_string(e.location().line()) + ": " +
                                   flatten(e.what()));
  } catch (const std::exception& e) {
    throw SceneError(path, "", "TOML syntax error: " + flatten(e.what()));
  }
  Scene s = read_document(std::move(doc), path, overrides);
  s.source_text = text;
  return s;
}

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw SceneError(path, "", "cannot open case file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path, "", "cannot open case file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw SceneError(path, "", "cannot open case file");
  return parse_scene(text.str(), path, overrides);
}

}  // namespace slamsph
