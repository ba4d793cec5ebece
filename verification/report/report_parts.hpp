#pragma once
// What the pieces of verification/report/ share, and nothing outside it includes: the output
// files (output_files.cpp), a figure's plottable points and its PNG (figures.cpp), the text both
// pages print alike (report.cpp) and the two pages themselves (markdown.cpp, html.cpp).
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "verification/report/results.hpp"

namespace slamsph::verification::report_parts {

// --- Output files

// The suite name becomes part of file names: it must be a plain file stem. Throws otherwise.
void check_suite_name(const std::string& suite, const std::string& context);
// Writes `text` to `file` through a temporary file in the same directory and a rename, so that a
// reader never sees a half-written file.
void write_file_atomically(const std::filesystem::path& file, const std::string& text);
// Creates `dir` and its parents (nothing for an empty path); the error names `for_file`.
void create_directory(const std::filesystem::path& dir, const std::string& for_file);

// --- Figures

struct Point {
  double x, y;
};
struct PlotSeries {
  std::string label, style;
  std::vector<Point> points;
};
struct PreparedFigure {
  std::vector<PlotSeries> series;       // those with at least one plottable point
  std::size_t non_finite = 0;           // points skipped for NaN/inf coordinates
  std::size_t non_positive = 0;         // points skipped for a non-positive coordinate on a log axis
  std::vector<std::string> empty_series;  // labels of series with nothing to plot
  std::string note;                     // what was left out, for the caption; empty if nothing
};

// The points of `f` that can be drawn; throws for mismatched x/y lengths or an unknown style.
PreparedFigure prepare_figure(const Figure& f, const std::string& context);
// <suite>_<figure>.png: the image's file name beside the pages.
std::string image_file(const std::string& suite, const Figure& f);
// Draws every figure of `r` with gnuplot into out_dir/image_file(...); throws naming the command
// when gnuplot fails or writes no PNG.
void render_figures(const SuiteResults& r, const std::vector<PreparedFigure>& prepared,
                    const std::filesystem::path& out_dir, const std::string& context);

// --- Text both pages print alike

std::string one_line(const std::string& s);
std::string trim_trailing(std::string s);
std::string wall_time(double seconds);
std::string summary_line(const std::vector<Verdict>& verdicts);
// The figure's caption with the note of what could not be plotted.
std::string full_caption(const Figure& f, const PreparedFigure& p);
std::size_t table_columns(const Table& t);

// --- The pages

std::string markdown(const SuiteResults& r, const std::vector<PreparedFigure>& prepared);
std::string html(const SuiteResults& r, const std::vector<PreparedFigure>& prepared);

}  // namespace slamsph::verification::report_parts
