// Output files of the results and the report: a checked suite name, directories, and writes
// that a reader never sees half done.
#include "verification/report/report_parts.hpp"

#include <fmt/format.h>

#include <unistd.h>

#include <fstream>
#include <stdexcept>
#include <string_view>
#include <system_error>

namespace slamsph::verification::report_parts {

namespace fs = std::filesystem;

void check_suite_name(const std::string& suite, const std::string& context) {
  const bool ok = !suite.empty() && suite != "." && suite != ".." &&
                  suite.find_first_of(std::string_view("/\\\0\n\r", 5)) == std::string::npos;
  if (!ok)
    throw std::runtime_error(fmt::format(
        "{}: suite name '{}' is not usable as a file stem (empty, '.', '..', or contains a "
        "slash, backslash, NUL or newline)",
        context, suite));
}

void write_file_atomically(const fs::path& file, const std::string& text) {
  fs::path tmp = file;
  tmp += fmt::format(".tmp.{}", static_cast<long>(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(fmt::format("cannot open {} for writing", tmp.string()));
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw std::runtime_error(fmt::format("error writing {}", tmp.string()));
    }
  }
  std::error_code ec;
  fs::rename(tmp, file, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw std::runtime_error(
        fmt::format("cannot rename {} to {}: {}", tmp.string(), file.string(), ec.message()));
  }
}

void create_directory(const fs::path& dir, const std::string& for_file) {
  if (dir.empty()) return;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    throw std::runtime_error(fmt::format("cannot create directory {} for {}: {}", dir.string(),
                                         for_file, ec.message()));
}

}  // namespace slamsph::verification::report_parts
