// Suite results files (write, read back exactly) and the rendered report (Markdown, HTML, PNG).
#include "verification/report/results.hpp"
#include "verification/metrics/verdict.hpp"

#include <gtest/gtest.h>

#include <stdlib.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace sv = slamsph::verification;
namespace fs = std::filesystem;
using sv::Comparison;

namespace {

// A private directory from mkdtemp, removed with everything in it at the end of the test.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "slamsph_suite_results_XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed for " + pattern);
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

std::uint64_t bits(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// Same double, bit for bit; NaN compares as "both NaN with the same sign" (TOML has no payloads).
::testing::AssertionResult same_double(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) {
    if (std::isnan(a) && std::isnan(b) && std::signbit(a) == std::signbit(b))
      return ::testing::AssertionSuccess();
  } else if (bits(a) == bits(b)) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << std::hexfloat << a << " != " << b;
}

void expect_same(const std::vector<double>& a, const std::vector<double>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(same_double(a[i], b[i])) << "index " << i;
}

const std::string kAwkward =
    "quote \" and 'single', backslash \\ and \\n literally, newline\nsecond line, tab\t, "
    "pipe | bar, <b>tag</b> & amp; unicode: ü ρ Δx ± 0.5 % — 水 🌊, control \x01\x7f, cr\r.";

sv::SuiteResults full_results() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  sv::SuiteResults r;
  r.suite = "round_trip";
  r.title = "Round \"trip\" <suite> & | ü";
  r.notes = {"First note with `code` and **bold**.", kAwkward, "", "Multi\n\nparagraph"};
  r.wall_seconds = 12.345678901234567;
  r.code_version = "0.1.0+abc123-dirty \"x\"";

  r.verdicts.push_back(sv::make_verdict("wedge 30°", "F_max", 1.0 / 3.0, Comparison::RelWithin,
                                        0.05, "digitised curve: ±5 % \"reading\" error",
                                        0.3 + 1e-17));
  r.verdicts.push_back(sv::make_verdict("case|2", "L2\nerror", 0.25, Comparison::LessEqual, 0.1,
                                        kAwkward));
  r.verdicts.push_back(sv::make_verdict("nan case", "m", nan, Comparison::GreaterEqual, 1.9, "r"));
  sv::Verdict odd;  // hand-made: every field, including infinities, an expected NaN and -0.0
  odd.case_name = "";
  odd.metric = kAwkward;
  odd.value = -inf;
  odd.tolerance = inf;
  odd.comparison = "abs_within";
  odd.expected = -0.0;
  odd.reason = "because";
  odd.passed = true;
  odd.detail = "d\"e\\t\nail";
  r.verdicts.push_back(odd);
  sv::Verdict no_expected = odd;
  no_expected.expected = std::nullopt;
  no_expected.value = -nan;
  r.verdicts.push_back(no_expected);

  sv::Figure f;
  f.name = "convergence_l2";
  f.title = "L2 error vs dx <\"quoted\">";
  f.xlabel = "dx / m";
  f.ylabel = "error ρ";
  f.logx = true;
  f.logy = true;
  f.caption = "Slope 2 expected; look for `bends` & <kinks>.";
  sv::Series s1;
  s1.label = "SPH 'Wendland'";
  s1.style = "points";
  s1.x = {0.1, 0.05, 1e-300, 5e-324, std::numeric_limits<double>::max(), 1e21, 123456789.0, -0.0};
  s1.y = {nan, inf, -inf, 2.2250738585072014e-308, 0.1 + 0.2, 1.0 / 7.0, 3.0, 0.0};
  sv::Series s2;  // empty series with a default style
  s2.label = "";
  f.series = {s1, s2};
  r.figures.push_back(f);
  sv::Figure empty;  // no series at all
  empty.name = "empty";
  r.figures.push_back(empty);

  sv::Table t;
  t.title = "Table | with <stuff>";
  t.header = {"a", "b|c", kAwkward};
  t.rows = {{"1", "2", "3"}, {}, {"only one"}, {kAwkward, "", "\""}};
  r.tables.push_back(t);
  r.tables.push_back(sv::Table{});  // empty title, header and rows
  return r;
}

void expect_equal(const sv::SuiteResults& a, const sv::SuiteResults& b) {
  EXPECT_EQ(a.suite, b.suite);
  EXPECT_EQ(a.title, b.title);
  EXPECT_EQ(a.notes, b.notes);
  EXPECT_TRUE(same_double(a.wall_seconds, b.wall_seconds));
  EXPECT_EQ(a.code_version, b.code_version);
  ASSERT_EQ(a.verdicts.size(), b.verdicts.size());
  for (std::size_t i = 0; i < a.verdicts.size(); ++i) {
    SCOPED_TRACE("verdict " + std::to_string(i));
    const sv::Verdict &x = a.verdicts[i], &y = b.verdicts[i];
    EXPECT_EQ(x.case_name, y.case_name);
    EXPECT_EQ(x.metric, y.metric);
    EXPECT_TRUE(same_double(x.value, y.value));
    EXPECT_TRUE(same_double(x.tolerance, y.tolerance));
    EXPECT_EQ(x.comparison, y.comparison);
    ASSERT_EQ(x.expected.has_value(), y.expected.has_value());
    if (x.expected) {
      EXPECT_TRUE(same_double(*x.expected, *y.expected));
    }
    EXPECT_EQ(x.reason, y.reason);
    EXPECT_EQ(x.passed, y.passed);
    EXPECT_EQ(x.detail, y.detail);
  }
  ASSERT_EQ(a.figures.size(), b.figures.size());
  for (std::size_t i = 0; i < a.figures.size(); ++i) {
    SCOPED_TRACE("figure " + std::to_string(i));
    const sv::Figure &x = a.figures[i], &y = b.figures[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.title, y.title);
    EXPECT_EQ(x.xlabel, y.xlabel);
    EXPECT_EQ(x.ylabel, y.ylabel);
    EXPECT_EQ(x.logx, y.logx);
    EXPECT_EQ(x.logy, y.logy);
    EXPECT_EQ(x.caption, y.caption);
    ASSERT_EQ(x.series.size(), y.series.size());
    for (std::size_t j = 0; j < x.series.size(); ++j) {
      SCOPED_TRACE("series " + std::to_string(j));
      EXPECT_EQ(x.series[j].label, y.series[j].label);
      EXPECT_EQ(x.series[j].style, y.series[j].style);
      expect_same(x.series[j].x, y.series[j].x);
      expect_same(x.series[j].y, y.series[j].y);
    }
  }
  ASSERT_EQ(a.tables.size(), b.tables.size());
  for (std::size_t i = 0; i < a.tables.size(); ++i) {
    EXPECT_EQ(a.tables[i].title, b.tables[i].title);
    EXPECT_EQ(a.tables[i].header, b.tables[i].header);
    EXPECT_EQ(a.tables[i].rows, b.tables[i].rows);
  }
}

bool is_png(const fs::path& file) {
  const std::string text = read_text(file);
  return text.size() > 8 && text.compare(0, 8, std::string("\x89PNG\r\n\x1a\n", 8)) == 0;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no std::runtime_error)";
}

}  // namespace

TEST(HarnessSuiteResults, RoundTripsEveryFieldExactly) {
  const TempDir tmp;
  const sv::SuiteResults original = full_results();
  const fs::path dir = tmp.path() / "new" / "nested";  // created by the writer
  const fs::path file = sv::write_suite_results(original, dir);
  EXPECT_EQ(file, dir / "round_trip.results.toml");
  ASSERT_TRUE(fs::exists(file));
  // Nothing but the results file is left behind (the temporary file was renamed).
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1u);

  const sv::SuiteResults back = sv::read_suite_results(file);
  expect_equal(original, back);
  // Non-finite values keep their kind and sign.
  EXPECT_TRUE(std::isnan(back.figures[0].series[0].y[0]));
  EXPECT_EQ(back.figures[0].series[0].y[2], -std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::signbit(back.verdicts[3].expected.value()));
  EXPECT_TRUE(std::isnan(back.verdicts[4].value) && std::signbit(back.verdicts[4].value));
  EXPECT_FALSE(back.verdicts[4].expected.has_value());
  EXPECT_TRUE(back.figures[0].series[1].x.empty());
  EXPECT_EQ(back.figures[0].series[1].style, "linespoints");
  EXPECT_TRUE(back.figures[1].series.empty());
  EXPECT_TRUE(back.tables[1].rows.empty());

  // Writing what was read gives the same file byte for byte.
  const TempDir again;
  EXPECT_EQ(read_text(sv::write_suite_results(back, again.path())), read_text(file));
}

TEST(HarnessSuiteResults, RoundTripsManyDoublesBitExactly) {
  const TempDir tmp;
  sv::SuiteResults r;
  r.suite = "doubles";
  sv::Figure f;
  f.name = "d";
  sv::Series s;
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  for (int i = 0; i < 2000; ++i) {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    double v = 0;
    std::memcpy(&v, &state, sizeof v);
    if (std::isnan(v)) continue;
    s.x.push_back(v);
    s.y.push_back(static_cast<double>(i) * 0.1);
  }
  s.x.push_back(std::numeric_limits<double>::min());
  s.x.push_back(std::numeric_limits<double>::lowest());
  s.x.push_back(std::numeric_limits<double>::denorm_min());
  s.x.push_back(std::nextafter(1.0, 2.0));
  s.x.push_back(9007199254740993.0);
  s.x.push_back(1e22);
  s.y.resize(s.x.size(), 1.0);
  f.series.push_back(s);
  r.figures.push_back(f);
  const sv::SuiteResults back = sv::read_suite_results(sv::write_suite_results(r, tmp.path()));
  ASSERT_EQ(back.figures.size(), 1u);
  ASSERT_EQ(back.figures[0].series.size(), 1u);
  expect_same(back.figures[0].series[0].x, s.x);
  expect_same(back.figures[0].series[0].y, s.y);
}

TEST(HarnessSuiteResults, EmptyResultsRoundTrip) {
  const TempDir tmp;
  sv::SuiteResults r;
  r.suite = "empty";
  const sv::SuiteResults back = sv::read_suite_results(sv::write_suite_results(r, tmp.path()));
  expect_equal(r, back);
}

TEST(HarnessSuiteResults, MalformedFilesThrowNamingTheFile) {
  const TempDir tmp;
  const fs::path broken = tmp.path() / "broken.results.toml";
  write_text(broken, "suite = \"x\"\ntitle = [unclosed\n");
  std::string what = error_of([&] { sv::read_suite_results(broken); });
  EXPECT_TRUE(contains(what, broken.string())) << what;

  const fs::path wrong_type = tmp.path() / "wrong_type.results.toml";
  write_text(wrong_type, "suite = \"x\"\ntitle = \"t\"\ncode_version = \"v\"\nwall_seconds = 1.0\n"
                         "[[verdict]]\ncase = 3\n");
  what = error_of([&] { sv::read_suite_results(wrong_type); });
  EXPECT_TRUE(contains(what, wrong_type.string())) << what;
  EXPECT_TRUE(contains(what, "case")) << what;

  const fs::path missing_key = tmp.path() / "missing_key.results.toml";
  write_text(missing_key, "title = \"t\"\n");
  what = error_of([&] { sv::read_suite_results(missing_key); });
  EXPECT_TRUE(contains(what, missing_key.string())) << what;
  EXPECT_TRUE(contains(what, "suite")) << what;

  const fs::path absent = tmp.path() / "does_not_exist.results.toml";
  what = error_of([&] { sv::read_suite_results(absent); });
  EXPECT_TRUE(contains(what, absent.string())) << what;
}

TEST(HarnessSuiteResults, WriteFailuresThrowNamingTheFile) {
  const TempDir tmp;
  const fs::path blocker = tmp.path() / "not_a_dir";
  write_text(blocker, "x");
  sv::SuiteResults r;
  r.suite = "s";
  const std::string what = error_of([&] { sv::write_suite_results(r, blocker / "sub"); });
  EXPECT_TRUE(contains(what, "s.results.toml")) << what;

  r.suite = "../escape";
  EXPECT_THROW(sv::write_suite_results(r, tmp.path()), std::runtime_error);
  r.suite = "";
  EXPECT_THROW(sv::write_suite_results(r, tmp.path()), std::runtime_error);
}

TEST(HarnessSuiteResults, ReportHasMarkdownHtmlAndOnePngPerFigure) {
  const TempDir tmp;
  sv::SuiteResults r;
  r.suite = "demo";
  r.title = "Demo suite";
  r.code_version = "1.2.3+test";
  r.wall_seconds = 4.5;
  r.notes = {"Set-up: a <b>bold</b> claim & more.", "Reference: [Zhao & Faltinsen](https://example.org/zf) `1993`."};
  r.verdicts.push_back(sv::make_verdict("wedge", "peak pressure", 0.01, Comparison::LessEqual,
                                        0.05, "discretisation | error"));
  r.verdicts.push_back(sv::make_verdict("wedge", "slam force", 2.5, Comparison::RelWithin, 0.01,
                                        "reference accuracy", 2.0));
  sv::Figure lin;
  lin.name = "pressure";
  lin.title = "Pressure 'along' the \"wedge\" `echo nope`";
  lin.xlabel = "s / m";
  lin.ylabel = "p / Pa";
  lin.caption = "Pressure distribution; look for the peak near the spray root.";
  lin.series.push_back({"SPH", {0.0, 0.5, 1.0, 1.5}, {0.0, 2.0, std::nan(""), 1.0}, "linespoints"});
  lin.series.push_back({"theory", {0.0, 1.0, 2.0}, {0.0, 1.5, 0.5}, "lines"});
  r.figures.push_back(lin);
  sv::Figure logf;
  logf.name = "convergence";
  logf.title = "Convergence";
  logf.xlabel = "dx";
  logf.ylabel = "L2";
  logf.logx = logf.logy = true;
  logf.caption = "Second order expected.";
  logf.series.push_back({"L2", {0.1, 0.05, 0.025, 0.0}, {1e-2, 2.5e-3, 0.0, 1e-5}, "points"});
  r.figures.push_back(logf);
  sv::Table t;
  t.title = "Resolutions";
  t.header = {"dx", "particles"};
  t.rows = {{"0.01", "10 000"}, {"0.005", "40|000"}};
  r.tables.push_back(t);

  const fs::path out = tmp.path() / "report";  // created by write_report
  sv::write_report(r, out);

  const fs::path md = out / "demo.md", html = out / "demo.html";
  ASSERT_TRUE(fs::exists(md));
  ASSERT_TRUE(fs::exists(html));
  for (const char* name : {"demo_pressure.png", "demo_convergence.png"}) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(fs::exists(out / name));
    EXPECT_GT(fs::file_size(out / name), 1000u);
    EXPECT_TRUE(is_png(out / name));
  }
  // Nothing else: no scripts, data files or temporaries in the output directory.
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(out)) ++entries;
  EXPECT_EQ(entries, 4u);

  const std::string m = read_text(md);
  EXPECT_EQ(m.rfind("# Demo suite\n", 0), 0u) << m;
  EXPECT_TRUE(contains(m, "1.2.3+test")) << m;
  EXPECT_TRUE(contains(m, "4.5 s")) << m;
  EXPECT_TRUE(contains(m, "Set-up: a <b>bold</b> claim & more.")) << m;
  EXPECT_TRUE(contains(m, "## Verdicts")) << m;
  EXPECT_TRUE(contains(m, sv::render_markdown_table(r.verdicts))) << m;
  EXPECT_TRUE(contains(m, "| wedge | peak pressure | 0.01 | <= 0.05 | discretisation \\| error | pass |"))
      << m;
  EXPECT_TRUE(contains(m, "**FAIL**")) << m;
  EXPECT_TRUE(contains(m, "1 of 2 checks pass")) << m;
  EXPECT_TRUE(contains(m, "## Figures")) << m;
  EXPECT_TRUE(contains(m, "![Pressure distribution; look for the peak near the spray root.](demo_pressure.png)"))
      << m;
  EXPECT_TRUE(contains(m, "](demo_convergence.png)")) << m;
  EXPECT_TRUE(contains(m, "logarithmic axis")) << m;  // the zero values are said to be left out
  EXPECT_TRUE(contains(m, "NaN")) << m;               // and the NaN point
  EXPECT_TRUE(contains(m, "## Tables")) << m;
  EXPECT_TRUE(contains(m, "| dx | particles |")) << m;
  EXPECT_TRUE(contains(m, "| 0.005 | 40\\|000 |")) << m;

  const std::string h = read_text(html);
  EXPECT_EQ(h.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_TRUE(contains(h, "&lt;b&gt;bold&lt;/b&gt; claim &amp; more.")) << h;
  EXPECT_FALSE(contains(h, "<b>bold</b>")) << h;
  EXPECT_TRUE(contains(h, "<a href=\"https://example.org/zf\">Zhao &amp; Faltinsen</a>")) << h;
  EXPECT_TRUE(contains(h, "<code>1993</code>")) << h;
  EXPECT_TRUE(contains(h, "<tr class=\"pass\">")) << h;
  EXPECT_TRUE(contains(h, "<tr class=\"fail\">")) << h;
  EXPECT_TRUE(contains(h, ">FAIL</td>")) << h;
  EXPECT_TRUE(contains(h, "1 of 2 checks pass")) << h;
  EXPECT_TRUE(contains(h, "src=\"demo_pressure.png\"")) << h;
  EXPECT_TRUE(contains(h, "src=\"demo_convergence.png\"")) << h;
  EXPECT_TRUE(contains(h, "&quot;wedge&quot;")) << h;
  EXPECT_TRUE(contains(h, "<style>")) << h;
  EXPECT_FALSE(contains(h, "http://") || contains(h, "<link") || contains(h, "<script")) << h;
}

TEST(HarnessSuiteResults, LogScaleFigureWithOnlyNonPositiveOrNoDataStillRenders) {
  const TempDir tmp;
  sv::SuiteResults r;
  r.suite = "edge";
  sv::Figure zeros;
  zeros.name = "zeros";
  zeros.logy = true;
  zeros.series.push_back({"all zero", {1.0, 2.0}, {0.0, -1.0}, "lines"});
  r.figures.push_back(zeros);
  sv::Figure none;
  none.name = "none";
  none.logx = true;
  r.figures.push_back(none);
  sv::Figure single;
  single.name = "single_point";
  single.series.push_back({"one", {3.0}, {3.0}, "points"});
  r.figures.push_back(single);
  sv::write_report(r, tmp.path());
  for (const char* name : {"edge_zeros.png", "edge_none.png", "edge_single_point.png"}) {
    SCOPED_TRACE(name);
    EXPECT_TRUE(is_png(tmp.path() / name));
  }
  const std::string m = read_text(tmp.path() / "edge.md");
  EXPECT_TRUE(contains(m, "2 points with a zero or negative value")) << m;
  EXPECT_TRUE(contains(m, "0 of 0 checks pass")) << m;
}

TEST(HarnessSuiteResults, ReportRejectsBadFiguresAndNamesAMissingGnuplot) {
  const TempDir tmp;
  sv::SuiteResults r;
  r.suite = "bad";
  sv::Figure f;
  f.name = "Bad Name";
  r.figures.push_back(f);
  EXPECT_THROW(sv::write_report(r, tmp.path()), std::runtime_error);
  r.figures[0].name = "ok";
  r.figures[0].series.push_back({"mismatch", {1.0, 2.0}, {1.0}, "lines"});
  EXPECT_THROW(sv::write_report(r, tmp.path()), std::runtime_error);
  r.figures[0].series[0] = {"style", {1.0}, {1.0}, "lines; system 'true'"};
  EXPECT_THROW(sv::write_report(r, tmp.path()), std::runtime_error);

  r.figures[0].series[0] = {"fine", {1.0, 2.0}, {1.0, 4.0}, "lines"};
  const char* previous = std::getenv("SLAMSPH_GNUPLOT");
  const std::string saved = previous ? previous : "";
  ::setenv("SLAMSPH_GNUPLOT", "/nonexistent/gnuplot_for_test", 1);
  const std::string what = error_of([&] { sv::write_report(r, tmp.path()); });
  if (previous) ::setenv("SLAMSPH_GNUPLOT", saved.c_str(), 1);
  else ::unsetenv("SLAMSPH_GNUPLOT");
  EXPECT_TRUE(contains(what, "/nonexistent/gnuplot_for_test")) << what;
  EXPECT_FALSE(fs::exists(tmp.path() / "bad.md"));
  EXPECT_FALSE(fs::exists(tmp.path() / "bad_ok.png"));
}
