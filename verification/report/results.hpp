#pragma once
// What a verification suite found, in a form that both its tests (which assert the verdicts) and
// the report (which renders tables and plots) read: verdicts, figures as data series, tables,
// notes and run times. Suites write one results file each; `slamsph report` renders them.
#include <filesystem>
#include <string>
#include <vector>

#include "verification/metrics/verdict.hpp"

namespace slamsph::verification {

struct Series {
  std::string label;
  std::vector<double> x, y;
  std::string style = "linespoints";  // gnuplot style: "lines", "points", "linespoints"
};

struct Figure {
  std::string name;  // file stem of the plot, unique within the suite: [a-z0-9_]+
  std::string title, xlabel, ylabel;
  bool logx = false, logy = false;
  std::vector<Series> series;
  std::string caption;  // one or two sentences: what the plot shows and what to look for
};

struct Table {
  std::string title;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

struct SuiteResults {
  std::string suite;  // file stem: "kernels", "convergence", "hydrostatic", "zhao_faltinsen", ...
  std::string title;  // section heading
  std::vector<std::string> notes;  // Markdown paragraphs: set-up, references and their provenance
  std::vector<Verdict> verdicts;
  std::vector<Figure> figures;
  std::vector<Table> tables;
  double wall_seconds = 0.0;  // what computing the suite cost
  std::string code_version;   // of the solver that produced it
};

// A name used as a file stem by results, figures and reports: non-empty, [a-z0-9_] only.
bool valid_file_stem(const std::string& name);

// <dir>/<suite>.results.toml; creates dir. Throws std::runtime_error naming the file on failure.
std::filesystem::path write_suite_results(const SuiteResults& results,
                                          const std::filesystem::path& dir);
SuiteResults read_suite_results(const std::filesystem::path& file);

// Renders <out_dir>/<suite>.md and <suite>.html with the verdict table, the figures as PNG
// (gnuplot, <out_dir>/<suite>_<figure>.png), tables and notes. Throws std::runtime_error if
// gnuplot is missing or fails, naming the command.
void write_report(const SuiteResults& results, const std::filesystem::path& out_dir);

}  // namespace slamsph::verification
