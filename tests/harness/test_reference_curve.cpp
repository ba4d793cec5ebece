// Reader and writer of the reference-curve CSV format.
#include "harness_test_support.hpp"
#include "verification/references/reference_curve.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>

namespace sv = slamsph::verification;
using sv::testing::ScratchDir;

namespace {

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

}  // namespace

TEST(HarnessReferenceCurve, ReadsProvenanceHeaderAndPoints) {
  std::istringstream in(
      "# source: a test\n"
      "#   indented line\n"
      "#\n"
      "\n"
      "zeta , Cp\r\n"
      "0.5, 2.0\n"
      "\n"
      "-1.0,+1.5e0\n"
      "  0.0 ,1.75  \n");
  const sv::ReferenceCurve c = sv::parse_reference_curve(in, "mem.csv");
  ASSERT_EQ(c.provenance.size(), 3u);
  EXPECT_EQ(c.provenance[0], "source: a test");
  EXPECT_EQ(c.provenance[1], "  indented line");  // only the "# " prefix is removed
  EXPECT_EQ(c.provenance[2], "");
  EXPECT_EQ(c.x_name, "zeta");
  EXPECT_EQ(c.y_name, "Cp");
  EXPECT_EQ(c.source_path, "mem.csv");
  // Sorted by abscissa on reading.
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c.x, (std::vector<double>{-1.0, 0.0, 0.5}));
  EXPECT_EQ(c.y, (std::vector<double>{1.5, 1.75, 2.0}));
}

TEST(HarnessReferenceCurve, UnsortedPointsSortStablyKeepingDuplicates) {
  // A stroke that runs backwards with a vertical segment at x = 2 (y 5 then 3 in stroke order).
  std::istringstream in("x,y\n3,1\n2,5\n2,3\n1,4\n0,2\n");
  const sv::ReferenceCurve c = sv::parse_reference_curve(in, "stroke.csv");
  EXPECT_TRUE(sv::is_sorted_by_abscissa(c));
  EXPECT_EQ(c.x, (std::vector<double>{0, 1, 2, 2, 3}));
  EXPECT_EQ(c.y, (std::vector<double>{2, 4, 5, 3, 1}));  // stable: 5 before 3, as in the file

  // As a function of x the duplicate pair becomes one point with the mean ordinate (5 + 3)/2 = 4.
  const sv::FunctionSamples f = sv::merge_duplicate_abscissae(c.x, c.y);
  EXPECT_EQ(f.x, (std::vector<double>{0, 1, 2, 3}));
  EXPECT_EQ(f.y, (std::vector<double>{2, 4, 4, 1}));
  EXPECT_EQ(f.merged_points, 1u);
}

TEST(HarnessReferenceCurve, MalformedNumberNamesFileAndLine) {
  ScratchDir dir;
  const auto file = dir.write("bad.csv", "# provenance\nx,y\n1,2\n2,abc\n");
  const std::string msg = message_of([&] { sv::read_reference_curve(file); });
  EXPECT_NE(msg.find(file.string() + ":4"), std::string::npos) << msg;  // line 4 holds "2,abc"
  EXPECT_NE(msg.find("abc"), std::string::npos) << msg;
  EXPECT_THROW(sv::read_reference_curve(file), std::runtime_error);
}

TEST(HarnessReferenceCurve, OtherFormatErrorsAreReported) {
  const auto parse = [](const std::string& text) {
    std::istringstream in(text);
    return sv::parse_reference_curve(in, "t.csv");
  };
  EXPECT_NE(message_of([&] { parse("x,y\n1,2,3\n"); }).find("t.csv:2"), std::string::npos);
  EXPECT_NE(message_of([&] { parse("x,y\n1,nan\n"); }).find("t.csv:2"), std::string::npos);
  EXPECT_NE(message_of([&] { parse("x,y\n1,1e999\n"); }).find("t.csv:2"), std::string::npos);
  EXPECT_NE(message_of([&] { parse("x,y\n1,2x\n"); }).find("t.csv:2"), std::string::npos);
  EXPECT_NE(message_of([&] { parse("x,y\n1,\n"); }).find("t.csv:2"), std::string::npos);
  // Numbers before any header: the header is missing.
  EXPECT_NE(message_of([&] { parse("# c\n1,2\n3,4\n"); }).find("header"), std::string::npos);
  EXPECT_NE(message_of([&] { parse("# only comments\n"); }).find("header"), std::string::npos);
  EXPECT_NE(message_of([&] { parse("x,y\n"); }).find("no data"), std::string::npos);
  // A curve needs exactly two columns.
  EXPECT_NE(message_of([&] { parse("a,b,c\n1,2,3\n"); }).find("2 columns"), std::string::npos);
}

TEST(HarnessReferenceCurve, MissingFileIsAnError) {
  ScratchDir dir;
  const auto missing = dir.path() / "does_not_exist.csv";
  const std::string msg = message_of([&] { sv::read_reference_curve(missing); });
  EXPECT_NE(msg.find(missing.string()), std::string::npos) << msg;
  EXPECT_THROW(sv::read_reference_curve(missing), std::runtime_error);
}

TEST(HarnessReferenceCurve, WriterReaderRoundTripIsExact) {
  ScratchDir dir;
  sv::ReferenceCurve c;
  c.provenance = {"source: synthetic", "  indented: kept", "", "units: Cp = p / (0.5 rho V^2)"};
  c.x_name = "z_over_Vt";
  c.y_name = "Cp";
  // Values that need all 17 significant digits, and a tiny and a huge one.
  c.x = {-1.0, 0.1, 1.0 / 3.0, 0.7071067811865476, 2.5e-300};
  c.y = {4.6534, 1e300, -2.0 / 7.0, 0.0, 6.02214076e23};
  sv::sort_by_abscissa(c);
  const auto file = dir.path() / "round_trip.csv";
  sv::write_reference_curve(c, file);
  const sv::ReferenceCurve r = sv::read_reference_curve(file);
  EXPECT_EQ(r.provenance, c.provenance);
  EXPECT_EQ(r.x_name, c.x_name);
  EXPECT_EQ(r.y_name, c.y_name);
  EXPECT_EQ(r.x, c.x);  // bit-for-bit: the writer prints the shortest round-trip form
  EXPECT_EQ(r.y, c.y);
  EXPECT_EQ(r.source_path, file.string());
}

TEST(HarnessReferenceCurve, WriterRejectsWhatCannotBeReadBack) {
  std::ostringstream out;
  sv::ReferenceCurve c;
  c.x_name = "x,1";
  c.y_name = "y";
  c.x = {0.0};
  c.y = {1.0};
  EXPECT_THROW(sv::write_reference_curve(c, out), std::invalid_argument);
  c.x_name = "x";
  c.provenance = {"two\nlines"};
  EXPECT_THROW(sv::write_reference_curve(c, out), std::invalid_argument);
  c.provenance.clear();
  c.y.push_back(2.0);
  EXPECT_THROW(sv::write_reference_curve(c, out), std::invalid_argument);
}

TEST(HarnessReferenceCurve, TableColumnsAndPeak) {
  std::istringstream in("# peaks\ndeadrise_deg,Cp_max,zeta_max\n20,17.77,0.5087\n30,6.927,0.4243\n");
  const sv::ReferenceTable t = sv::parse_reference_table(in, "peaks.csv");
  EXPECT_EQ(t.row_count(), 2u);
  EXPECT_EQ(t.column("Cp_max"), (std::vector<double>{17.77, 6.927}));
  EXPECT_THROW(t.column("nope"), std::out_of_range);
  const sv::ReferenceCurve c = sv::curve_from_table(t, "zeta_max", "Cp_max");
  EXPECT_EQ(c.x, (std::vector<double>{0.4243, 0.5087}));  // sorted by the chosen abscissa
  const sv::CurvePeak p = sv::find_peak(c);
  EXPECT_EQ(p.y, 17.77);
  EXPECT_EQ(p.x, 0.5087);
  EXPECT_EQ(p.index, 1u);
}
