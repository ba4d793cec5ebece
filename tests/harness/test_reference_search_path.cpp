// The reference search path: order, environment variable, "not available" message.
#include "harness_test_support.hpp"
#include "verification/references/search_path.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>

namespace sv = slamsph::verification;
namespace fs = std::filesystem;
using sv::testing::ScratchDir;

TEST(HarnessSearchPath, SplitsColonSeparatedListsDroppingEmptyEntries) {
  EXPECT_EQ(sv::split_path_list(""), std::vector<fs::path>{});
  EXPECT_EQ(sv::split_path_list("/a"), (std::vector<fs::path>{"/a"}));
  EXPECT_EQ(sv::split_path_list("/a:/b"), (std::vector<fs::path>{"/a", "/b"}));
  EXPECT_EQ(sv::split_path_list(":/a::rel/b:"), (std::vector<fs::path>{"/a", "rel/b"}));
}

TEST(HarnessSearchPath, OrderIsProjectThenEnvironmentThenExplicitAndFirstWins) {
  ScratchDir dir;
  const auto project = dir.path() / "project", env1 = dir.path() / "env1",
             env2 = dir.path() / "env2", extra = dir.path() / "extra";
  dir.write("env1/both.csv", "x,y\n0,1\n");
  dir.write("env2/both.csv", "x,y\n0,2\n");
  dir.write("env2/only_env2.csv", "x,y\n0,3\n");
  dir.write("extra/only_extra.csv", "x,y\n0,4\n");
  dir.write("extra/both.csv", "x,y\n0,5\n");
  fs::create_directories(project);

  sv::ReferenceSearchPath path;
  // Setters called out of order on purpose: the groups keep their precedence.
  path.add_directory(extra);
  path.set_environment_dirs(env1.string() + ":" + env2.string());
  path.set_project_dir(project);
  EXPECT_EQ(path.directories(), (std::vector<fs::path>{project, env1, env2, extra}));

  EXPECT_EQ(path.find("both.csv"), std::optional<fs::path>(env1 / "both.csv"));
  EXPECT_EQ(path.find("only_env2.csv"), std::optional<fs::path>(env2 / "only_env2.csv"));
  EXPECT_EQ(path.find("only_extra.csv"), std::optional<fs::path>(extra / "only_extra.csv"));
  EXPECT_EQ(path.find("nowhere.csv"), std::nullopt);

  // A file in the project directory wins over every other.
  dir.write("project/both.csv", "x,y\n0,0\n");
  EXPECT_EQ(path.find("both.csv"), std::optional<fs::path>(project / "both.csv"));
  // A directory of that name is not a file.
  fs::create_directories(env1 / "a_dir.csv");
  EXPECT_EQ(path.find("a_dir.csv"), std::nullopt);
}

TEST(HarnessSearchPath, ReadsTheEnvironmentVariable) {
  ScratchDir dir;
  dir.write("e/r.csv", "x,y\n0,1\n");
  const char* old = std::getenv(sv::ReferenceSearchPath::environment_variable);
  const std::optional<std::string> saved = old ? std::optional<std::string>(old) : std::nullopt;
  ASSERT_EQ(::setenv(sv::ReferenceSearchPath::environment_variable,
                     ("/nonexistent_dir_for_test::" + (dir.path() / "e").string()).c_str(), 1),
            0);
  const sv::ReferenceSearchPath path = sv::ReferenceSearchPath::standard();
  if (saved) ::setenv(sv::ReferenceSearchPath::environment_variable, saved->c_str(), 1);
  else ::unsetenv(sv::ReferenceSearchPath::environment_variable);

  const auto dirs = path.directories();
  ASSERT_EQ(dirs.size(), 3u);
  EXPECT_EQ(dirs[0], sv::ReferenceSearchPath::default_project_reference_dir());
  EXPECT_EQ(dirs[1], fs::path("/nonexistent_dir_for_test"));
  EXPECT_EQ(dirs[2], dir.path() / "e");
  EXPECT_EQ(path.find("r.csv"), std::optional<fs::path>(dir.path() / "e" / "r.csv"));
}

TEST(HarnessSearchPath, ProjectDirectoryIsTheRepositorysReferenceData) {
  const fs::path project = sv::ReferenceSearchPath::default_project_reference_dir();
  EXPECT_TRUE(project.is_absolute());
  EXPECT_EQ(project.filename(), "reference_data");
  // Its parent is the repository root, which holds this library.
  EXPECT_TRUE(fs::exists(project.parent_path() / "verification" / "references" / "search_path.hpp"));
}

TEST(HarnessSearchPath, NotAvailableMessageNamesFileAndDirectories) {
  sv::ReferenceSearchPath path;
  path.set_project_dir("/a");
  path.set_environment_dirs("/b");
  const std::string file = "zhao_faltinsen_1993_similarity_cp_30deg.csv";
  EXPECT_EQ(path.not_available_message(file),
            "reference not available: zhao_faltinsen_1993_similarity_cp_30deg.csv "
            "(looked in: /a, /b)");
  try {
    path.require(file);
    FAIL() << "require() should throw for a missing file";
  } catch (const sv::ReferenceNotAvailable& e) {
    EXPECT_EQ(e.filename(), file);
    EXPECT_EQ(std::string(e.what()), path.not_available_message(file));
  }
  const sv::ReferenceSearchPath empty;
  EXPECT_NE(empty.not_available_message(file).find(file), std::string::npos);
  EXPECT_NE(empty.not_available_message(file).find("no directories"), std::string::npos);
}
