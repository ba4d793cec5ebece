#pragma once
// Where reference files are looked for, in this order (the first directory holding the file wins):
//   1. the project's own reference_data/ (curves the project may carry, with their provenance);
//   2. the directories of the environment variable SLAMSPH_REFERENCE_PATH, colon separated, in the
//      order given (.ci/run points it at ../shared/reference/digitised);
//   3. directories added explicitly, in the order added (a --reference-dir option).
// The three groups are kept apart, so the order holds whatever order the setters are called in.
// A file that is not found is not an error by itself: callers report not_available_message() and
// still run every check that needs no reference curve.
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace slamsph::verification {

// Splits a colon separated directory list; empty entries ("a::b", a trailing ':') are dropped.
std::vector<std::filesystem::path> split_path_list(const std::string& list);

class ReferenceSearchPath {
 public:
  static constexpr const char* environment_variable = "SLAMSPH_REFERENCE_PATH";

  // An empty search path (no project directory, no environment directories).
  ReferenceSearchPath() = default;

  // The standard search path: default_project_reference_dir(), then SLAMSPH_REFERENCE_PATH.
  static ReferenceSearchPath standard();
  // The project's reference_data/ directory as located at build time (an absolute path).
  static std::filesystem::path default_project_reference_dir();

  void set_project_dir(std::filesystem::path dir);
  void clear_project_dir();
  // Replaces the environment group with the directories of a colon separated list.
  void set_environment_dirs(const std::string& colon_separated);
  // Replaces the environment group from the process environment (unset variable: empty group).
  void read_environment();
  // Appends one directory to the explicit group.
  void add_directory(std::filesystem::path dir);

  // All directories in search order.
  std::vector<std::filesystem::path> directories() const;

  // The first existing regular file `filename` in the directories, in order. An absolute filename
  // is checked as it is.
  std::optional<std::filesystem::path> find(const std::string& filename) const;
  // "reference not available: <filename> (looked in: <dir1>, <dir2>)"; an empty path says so.
  std::string not_available_message(const std::string& filename) const;
  // find() or throw ReferenceNotAvailable carrying not_available_message().
  std::filesystem::path require(const std::string& filename) const;

 private:
  std::optional<std::filesystem::path> project_dir_;
  std::vector<std::filesystem::path> environment_dirs_;
  std::vector<std::filesystem::path> explicit_dirs_;
};

class ReferenceNotAvailable : public std::runtime_error {
 public:
  ReferenceNotAvailable(std::string filename, const std::string& message)
      : std::runtime_error(message), filename_(std::move(filename)) {}
  const std::string& filename() const { return filename_; }

 private:
  std::string filename_;
};

}  // namespace slamsph::verification
