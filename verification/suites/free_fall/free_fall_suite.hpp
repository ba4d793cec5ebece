#pragma once
// Free fall of a wedge with fluid-solid coupling (thesis chapter 5): the body with the water's
// density as in the thesis, and with its true density, against von Kármán / Wagner momentum theory
// over the first 20 ms after contact; Zhirong et al. (2016) drop-test curves when a user supplies
// them on the reference search path. The method and every number: verification/cases/free_fall/
// README.md.
//
// The suite in pieces: plan (the two bodies: plan.hpp), measure (run file -> kinematics:
// measure.hpp), judge (kinematics -> momentum-theory comparison -> verdicts: judge.hpp), figures
// (figures, tables, notes: figures.hpp) and the drop-test curves (references.hpp);
// free_fall_suite.cpp joins them.
#include <filesystem>
#include <string>
#include <vector>

#include "verification/report/results.hpp"

namespace slamsph::verification {

struct FreeFallOptions {
  std::filesystem::path case_file;   // verification/cases/free_fall/wedge_free_fall.toml
  std::filesystem::path run_dir;     // where the run files go
  std::vector<std::string> overrides;  // applied to both runs (e.g. geometry.dx=0.02)
  double true_density = 1676.0;      // the drop-test body [kg/m^3] (thesis section 5.2)
  int threads = 2;
  std::vector<std::filesystem::path> reference_dirs;  // added to the standard search path
  std::string label = "";            // distinguishes coarse and fine variants in names
  bool judge_decay = true;           // judge the 20 ms speed loss against momentum theory
};

SuiteResults run_free_fall_suite(const std::filesystem::path& metrics_file,
                                 const FreeFallOptions& options);

// The reference files the suite looks for, e.g. zhirong_2016_37.3deg_velocity.csv.
std::vector<std::string> zhirong_reference_files(double deadrise_deg);

}  // namespace slamsph::verification
