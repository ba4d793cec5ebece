#include "verification/references/search_path.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <system_error>
#include <utility>

#ifndef SLAMSPH_REFERENCE_DATA_DIR
#error "SLAMSPH_REFERENCE_DATA_DIR must be defined by the build (verification/CMakeLists.txt)"
#endif

namespace slamsph::verification {

FoundReference::FoundReference(std::filesystem::path file, std::string name)
    : file_(std::move(file)), name_(std::move(name)) {}

std::vector<std::filesystem::path> split_path_list(const std::string& list) {
  std::vector<std::filesystem::path> dirs;
  std::size_t start = 0;
  while (start <= list.size()) {
    std::size_t colon = list.find(':', start);
    if (colon == std::string::npos) colon = list.size();
    if (colon > start) dirs.emplace_back(list.substr(start, colon - start));
    start = colon + 1;
  }
  return dirs;
}

ReferenceSearchPath ReferenceSearchPath::standard() {
  ReferenceSearchPath path;
  path.set_project_dir(default_project_reference_dir());
  path.read_environment();
  return path;
}

std::filesystem::path ReferenceSearchPath::default_project_reference_dir() {
  return std::filesystem::path(SLAMSPH_REFERENCE_DATA_DIR);
}

void ReferenceSearchPath::set_project_dir(std::filesystem::path dir) { project_dir_ = std::move(dir); }
void ReferenceSearchPath::clear_project_dir() { project_dir_.reset(); }

void ReferenceSearchPath::set_environment_dirs(const std::string& colon_separated) {
  environment_dirs_ = split_path_list(colon_separated);
}

void ReferenceSearchPath::read_environment() {
  const char* value = std::getenv(environment_variable);
  set_environment_dirs(value ? std::string(value) : std::string());
}

void ReferenceSearchPath::add_directory(std::filesystem::path dir) {
  explicit_dirs_.push_back(std::move(dir));
}

std::vector<std::filesystem::path> ReferenceSearchPath::directories() const {
  std::vector<std::filesystem::path> all;
  if (project_dir_) all.push_back(*project_dir_);
  all.insert(all.end(), environment_dirs_.begin(), environment_dirs_.end());
  all.insert(all.end(), explicit_dirs_.begin(), explicit_dirs_.end());
  return all;
}

std::vector<std::string> ReferenceSearchPath::entry_names() const {
  std::vector<std::string> names;
  if (project_dir_)
    names.push_back(*project_dir_ == default_project_reference_dir()
                        ? "the project's reference_data/"
                        : "the project reference directory");
  for (std::size_t k = 1; k <= environment_dirs_.size(); ++k)
    names.push_back(fmt::format("{} entry {}", environment_variable, k));
  for (std::size_t k = 1; k <= explicit_dirs_.size(); ++k)
    names.push_back(fmt::format("added directory {}", k));
  return names;
}

std::optional<FoundReference> ReferenceSearchPath::find(const std::string& filename) const {
  if (filename.empty()) return std::nullopt;
  const std::filesystem::path name(filename);
  std::error_code ec;
  if (name.is_absolute()) {
    if (std::filesystem::is_regular_file(name, ec))
      return FoundReference(name, fmt::format("{} (named by its full path)",
                                              name.filename().string()));
    return std::nullopt;
  }
  const auto dirs = directories();
  const auto entries = entry_names();
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    const std::filesystem::path candidate = dirs[i] / name;
    if (std::filesystem::is_regular_file(candidate, ec))
      return FoundReference(candidate, fmt::format("{} from {}", filename, entries[i]));
  }
  return std::nullopt;
}

std::string ReferenceSearchPath::not_available_message(const std::string& filename) const {
  if (directories().empty())
    return fmt::format("reference not available: {} (looked in: no directories; set {} or add a "
                       "reference directory)",
                       filename, environment_variable);
  std::vector<std::string> groups;
  if (project_dir_) groups.push_back(entry_names().front());
  if (const std::size_t n = environment_dirs_.size(); n == 1)
    groups.push_back(fmt::format("the entry of {}", environment_variable));
  else if (n > 1)
    groups.push_back(fmt::format("the {} entries of {}", n, environment_variable));
  if (const std::size_t n = explicit_dirs_.size(); n > 0)
    groups.push_back(fmt::format("{} added director{}", n, n == 1 ? "y" : "ies"));
  std::string list;
  for (const std::string& g : groups) list += (list.empty() ? "" : ", ") + g;
  return fmt::format("reference not available: {} (looked in: {})", filename, list);
}

FoundReference ReferenceSearchPath::require(const std::string& filename) const {
  if (auto found = find(filename)) return *found;
  throw ReferenceNotAvailable(filename, not_available_message(filename));
}

}  // namespace slamsph::verification
