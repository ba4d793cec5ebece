#pragma once
// The one TOML reading layer (toml11) for case files, case metrics and suite results.
//
// A document is parsed, any "key=value" overrides are written into it, and only then is it read,
// so that a value from the command line goes through exactly the checks a value from the file
// does. Reading is done by Section objects, one per TOML table, that record every key they are
// asked for (to suggest a spelling) and every key they find (to reject whatever was not read).
// Value errors are deferred: the whole document is read, then the first unknown key (if any) is
// reported, then the first value error in reading order. An unknown key is reported first because
// it is usually the cause of the other errors (a misspelt table also makes its keys "missing").
// Every message is one line: "file: key: what was expected, got what".
#include <toml.hpp>

#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace slamsph::toml_reader {

using Value = toml::value;

// The name overrides go by in messages, in place of a file.
inline constexpr const char* kOverrideSource = "--set";

// Bad input: the file (or "--set"), the dotted key (empty for the whole file) and the message.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string key, std::string message);
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_, key_, message_;
};

// ---- Text

// Shortest decimal text that reads back to the same double, always with a '.' or an exponent so
// that TOML reads it as a float; nan, inf, -inf for the others.
std::string format_double(double v);
// The same for messages, where "2" reads better than "2.0".
std::string show(double v);
// A TOML basic string literal; as a quotation in messages it keeps them on one line.
std::string quote(const std::string& s);
std::string trim(const std::string& s);
std::string join(const std::vector<std::string>& v);
// One line from a multi-line message (toml11's), without its decoration-only lines.
std::string flatten(const std::string& msg);
// What a TOML value is, for "expected X, got Y": "a string (\"abc\")".
std::string describe(const Value& v);
// The known key closest in spelling to `key`, when close enough to be a likely typo.
std::optional<std::string> closest(const std::string& key, const std::vector<std::string>& known);

// ---- Documents

// Parses TOML text; a syntax error is an InputError naming `source` and the line.
Value parse(const std::string& text, const std::string& source);
// The bytes of a file; nullopt when it cannot be read (or is a directory).
std::optional<std::string> read_text_file(const std::string& path);
// Writes one "key=value" override (dotted key, TOML value; text that is not a TOML value is a
// string) into the document and returns the canonical dotted key. Throws InputError ("--set").
std::string apply_override(Value& doc, const std::string& arg);

// ---- Reading

class Loader {
 public:
  explicit Loader(std::string path, std::vector<std::string> override_keys = {})
      : path_(std::move(path)), override_keys_(std::move(override_keys)) {}

  const std::string& path() const { return path_; }
  // A value under `key` was set by an override (the key itself or a table above it).
  bool from_override(const std::string& key) const;
  // The error for `key`, named after the file or "--set" where the value came from.
  InputError error(const std::string& key, const std::string& msg) const;
  // Records the first value error; reading goes on.
  void fail(const std::string& key, const std::string& msg);
  bool failed() const { return first_.has_value(); }

  // Bookkeeping for the Sections.
  void known(const std::string& prefix, const std::string& key);
  void consumed(const std::string& dotted) { consumed_.insert(dotted); }
  void descended(const std::string& dotted) { descended_.insert(dotted); }
  void context(const std::string& prefix, const std::string& text) { contexts_[prefix] = text; }

  // Throws for the first key in the document that nothing read, then for the first value error.
  void finish(const Value& doc);
  // Throws for the first value error only (documents that may carry keys this build ignores).
  void finish_values() const;

 private:
  void check_unknown(const std::string& prefix, const Value& table) const;
  [[noreturn]] void report_unknown(const std::string& prefix, const std::string& key,
                                   const std::string& dotted, const Value& v) const;
  std::string with_context(const std::string& key, const std::string& msg) const;

  std::string path_;
  std::vector<std::string> override_keys_;
  std::optional<InputError> first_;
  std::map<std::string, std::vector<std::string>> known_;
  std::map<std::string, std::string> contexts_;  // "metric \"m1\" (line 3)" for prefix metric[0]
  std::set<std::string> consumed_, descended_;
};

// A range check: the predicate and what it accepts, in words ("a positive number of metres").
template <class T>
struct Range {
  bool (*ok)(T);
  const char* expected;
};

// One TOML table being read. `table` is null when the table is absent (every key then keeps its
// default, and a required key is reported missing).
class Section {
 public:
  Section(Loader& loader, std::string prefix, const Value* table);

  std::string key_name(const std::string& key) const;
  const std::string& prefix() const { return prefix_; }
  Loader& loader() const { return L_; }
  bool present() const { return table_ != nullptr; }
  // The line of the file where this table begins (0 when absent).
  std::size_t line() const;
  // Names this table in its messages, e.g. "metric \"m1\" (line 3)" for metric[0].
  void context(const std::string& text) const { L_.context(prefix_, text); }

  // The value under `key`, or null; records the key as known and, if present, as read.
  const Value* find(const std::string& key);
  // A sub-table, e.g. [geometry] of the document.
  Section table(const std::string& key);
  // An array of tables ([[key]]); empty when absent.
  std::vector<Section> tables(const std::string& key);
  void fail(const std::string& key, const std::string& msg) { L_.fail(key_name(key), msg); }
  void missing(const std::string& key, const std::string& expected);

  // Each returns whether a valid value was read into `out` (which is untouched otherwise).
  // A finite number in range; integers are accepted.
  bool number(const std::string& key, double& out, Range<double> range);
  // Any number, nan and inf included (recorded data).
  bool any_number(const std::string& key, double& out);
  // An integer in range; a float is a type error.
  bool integer(const std::string& key, int& out, Range<int> range);
  bool boolean(const std::string& key, bool& out);
  bool string(const std::string& key, std::string& out);
  // A string naming one of `names`: out takes its index. Anything else is reported as
  // "unknown <what> "<s>"; expected one of <names>", thrown at once when `at_once` (for a key
  // that decides what else the document may hold).
  bool choice(const std::string& key, std::size_t& out, const std::string& what,
              const std::vector<std::string>& names, bool at_once = false);
  // Arrays of strings and of numbers (any number); empty when absent.
  bool strings(const std::string& key, std::vector<std::string>& out);
  bool numbers(const std::string& key, std::vector<double>& out);
  // An array of arrays of strings (table rows).
  bool string_rows(const std::string& key, std::vector<std::vector<std::string>>& out);

 private:
  const Value* array(const std::string& key);

  Loader& L_;
  std::string prefix_;
  const Value* table_;
};

}  // namespace slamsph::toml_reader
