#pragma once
// Builders of the case schema's rows (scene_options.cpp and scene_options_scheme.cpp).
#include <string>
#include <utility>
#include <vector>

#include "solver/scene_options.hpp"

namespace slamsph::scene_schema {

template <class T>
std::string toml_text(const T& v);
template <>
inline std::string toml_text(const double& v) { return toml_reader::format_double(v); }
template <>
inline std::string toml_text(const int& v) { return std::to_string(v); }
template <>
inline std::string toml_text(const bool& v) { return v ? "true" : "false"; }
template <>
inline std::string toml_text(const std::string& v) { return toml_reader::quote(v); }

// Builders of the table's rows, over the record a row fills. A row names its member by an
// accessor, so that one function reads it from the document and writes it to the text.
template <class R>
struct Rows {
  template <class T>
  using Range = toml_reader::Range<T>;
  template <class T>
  using Field = T& (*)(R&);

  template <class T>
  static Option<R> row(const char* table, const char* key, Field<T> field, std::string takes,
                       const char* doc) {
    Option<R> o;
    o.table = table, o.key = key, o.doc = doc, o.takes = std::move(takes);
    o.text = [field](const R& r) { return toml_text<T>(field(const_cast<R&>(r))); };
    o.address = [field](const R& r) -> const void* { return &field(const_cast<R&>(r)); };
    return o;
  }
  static Option<R> number(const char* table, const char* key, Field<double> field,
                          Range<double> range, const char* doc) {
    Option<R> o = row(table, key, field, range.expected, doc);
    o.read = [key, field, range](toml_reader::Section& t, R& r) { return t.number(key, field(r), range); };
    return o;
  }
  static Option<R> integer(const char* table, const char* key, Field<int> field, Range<int> range,
                           const char* doc) {
    Option<R> o = row(table, key, field, range.expected, doc);
    o.read = [key, field, range](toml_reader::Section& t, R& r) { return t.integer(key, field(r), range); };
    return o;
  }
  static Option<R> boolean(const char* table, const char* key, Field<bool> field, const char* doc) {
    Option<R> o = row(table, key, field, "true or false", doc);
    o.read = [key, field](toml_reader::Section& t, R& r) { return t.boolean(key, field(r)); };
    return o;
  }
  // A string that `ok` accepts, e.g. a name.
  static Option<R> string(const char* table, const char* key, Field<std::string> field,
                          Range<const std::string&> range, const char* doc) {
    Option<R> o = row(table, key, field, range.expected, doc);
    o.read = [key, field, range](toml_reader::Section& t, R& r) {
      std::string v;
      if (!t.string(key, v)) return false;
      if (!range.ok(v)) {
        t.fail(key, std::string("expected ") + range.expected + ", got " + toml_reader::quote(v));
        return false;
      }
      field(r) = v;
      return true;
    };
    return o;
  }
  // One of a fixed set of names; `what` names the set in messages ("unknown kernel ...").
  template <class E>
  static Option<R> choice(const char* table, const char* key, const char* what, Field<E> field,
                          std::vector<std::pair<std::string, E>> options, const char* doc,
                          bool at_once = false) {
    std::vector<std::string> names;
    for (const auto& option : options) names.push_back(option.first);
    Option<R> o;
    o.table = table, o.key = key, o.doc = doc, o.takes = "one of " + toml_reader::join(names);
    o.read = [=](toml_reader::Section& t, R& r) {
      std::size_t i = 0;
      if (!t.choice(key, i, what, names, at_once)) return false;
      field(r) = options[i].second;
      return true;
    };
    o.address = [field](const R& r) -> const void* { return &field(const_cast<R&>(r)); };
    o.text = [=](const R& r) {
      for (const auto& option : options)
        if (option.second == field(const_cast<R&>(r))) return toml_reader::quote(option.first);
      return toml_reader::quote(options.front().first);
    };
    return o;
  }
};

// (name, value) pairs named by the enum's own to_string.
template <class E>
std::vector<std::pair<std::string, E>> named(std::initializer_list<E> values) {
  std::vector<std::pair<std::string, E>> out;
  for (const E v : values) out.emplace_back(to_string(v), v);
  return out;
}

using S = Rows<Scene>;
using P = Rows<Probe>;

}  // namespace slamsph::scene_schema
