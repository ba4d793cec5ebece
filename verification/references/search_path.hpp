#pragma once
// Where reference files are looked for, in this order (the first directory holding the file wins):
//   1. the project's own reference_data/ (curves the project may carry, with their provenance);
//   2. the directories of the environment variable SLAMSPH_REFERENCE_PATH, colon separated, in the
//      order given (.ci/run points it at the digitised literature curves, which the project does
//      not carry);
//   3. directories added explicitly, in the order added (a --reference-dir option).
// The three groups are kept apart, so the order holds whatever order the setters are called in.
// A file that is not found is not an error by itself: callers report not_available_message() and
// still run every check that needs no reference curve.
// What a report says about a reference names the search-path entry, never a directory: reports
// are read on other machines, and the directories are those of the machine that rendered them.
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace slamsph::verification {

// Splits a colon separated directory list; empty entries ("a::b", a trailing ':') are dropped.
std::vector<std::filesystem::path> split_path_list(const std::string& list);

// A reference file found on the search path: the file to open, and its name for a report, made of
// the file name asked for and the search-path entry it came from, e.g.
// "zhao_faltinsen_1993_similarity_cp_30deg.csv from SLAMSPH_REFERENCE_PATH entry 1".
class FoundReference {
 public:
  FoundReference(std::filesystem::path file, std::string name);

  // The file to open (an absolute path when the entry is one); converts to it implicitly, so a
  // found reference passes straight to read_reference_curve() and read_reference_table().
  const std::filesystem::path& path() const { return file_; }
  operator const std::filesystem::path&() const { return file_; }
  // The name for a report: holds no directory of the machine that found the file.
  const std::string& name() const { return name_; }

 private:
  std::filesystem::path file_;
  std::string name_;
};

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

  // The search-path entries in search order, as a report names them: "the project's
  // reference_data/" (or "the project reference directory" when set to another one),
  // "SLAMSPH_REFERENCE_PATH entry k" (k from 1, counting the non-empty entries), "added directory k".
  std::vector<std::string> entry_names() const;

  // The first existing regular file `filename` in the directories, in order. An absolute filename
  // is checked as it is (and named by its file name alone).
  std::optional<FoundReference> find(const std::string& filename) const;
  // "reference not available: <filename> (looked in: the project's reference_data/, the 2 entries
  // of SLAMSPH_REFERENCE_PATH, 1 added directory)"; an empty path says so. Names no directory.
  std::string not_available_message(const std::string& filename) const;
  // find() or throw ReferenceNotAvailable carrying not_available_message().
  FoundReference require(const std::string& filename) const;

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
