// The digitised Zhao & Faltinsen (1993) similarity curves, found through the reference search
// path (SLAMSPH_REFERENCE_PATH, which .ci/run sets where the machine holds them). The curves are
// not part of the repository: without them these tests skip.
#include "verification/references/interpolation.hpp"
#include "verification/metrics/norms.hpp"
#include "verification/references/reference_curve.hpp"
#include "verification/references/search_path.hpp"
#include "verification/theory/wedge_theory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>

namespace sv = slamsph::verification;

namespace {

struct Case {
  const char* file;
  double deadrise_deg;
  double cp_max;    // Zhao & Faltinsen (1993) as tabulated by Iafrati (2013), Table 1
  double zeta_max;  // position of that peak
};
// These figures are also in reference/zhao_faltinsen_1993_similarity_peaks.csv (published values,
// carried with their citation).
constexpr Case cases[] = {
    {"zhao_faltinsen_1993_similarity_cp_30deg.csv", 30.0, 6.927, 0.4243},
    {"zhao_faltinsen_1993_similarity_cp_20deg.csv", 20.0, 17.77, 0.5087},
};

// Readable parameter names in test output (and in the ctest names gtest_discover_tests makes).
void PrintTo(const Case& c, std::ostream* os) { *os << c.file; }

}  // namespace

class HarnessDigitisedReference : public ::testing::TestWithParam<Case> {};

TEST_P(HarnessDigitisedReference, PeakAgreesWithTabulatedValue) {
  const Case c = GetParam();
  const sv::ReferenceSearchPath path = sv::ReferenceSearchPath::standard();
  const auto file = path.find(c.file);
  if (!file) GTEST_SKIP() << path.not_available_message(c.file);

  const sv::ReferenceCurve curve = sv::read_reference_curve(*file);
  EXPECT_TRUE(sv::is_sorted_by_abscissa(curve));
  EXPECT_FALSE(curve.provenance.empty());
  const sv::CurvePeak peak = sv::find_peak(curve);
  // Peak within 0.5 % of the tabulated value: the digitiser states 0.1 %, and the curve is rounded
  // to five significant digits; 0.5 % leaves room for the reading of a sharp peak.
  EXPECT_NEAR(peak.y, c.cp_max, 0.005 * c.cp_max) << c.file;
  // Its position: the curve is sampled every ~0.02 in zeta near the peak, so within 0.03.
  EXPECT_NEAR(peak.x, c.zeta_max, 0.03) << c.file;

  // The curve is usable as a function of zeta: both interpolants build (duplicates merged) and
  // reproduce the peak node.
  for (auto method : {sv::InterpolationMethod::Linear, sv::InterpolationMethod::Steffen}) {
    const sv::Interpolant f(curve, method);
    EXPECT_NEAR(f.at(peak.x), peak.y, 1e-12);
    EXPECT_GE(f.x_min(), -1.0);
  }

  // The MLM over-predicts the similarity peak (README): a sanity check of the two references
  // against each other, not a tolerance.
  EXPECT_GT(sv::mlm_peak(sv::degrees(c.deadrise_deg)).cp, peak.y);
}

INSTANTIATE_TEST_SUITE_P(ZhaoFaltinsen, HarnessDigitisedReference, ::testing::ValuesIn(cases),
                         [](const ::testing::TestParamInfo<Case>& param_info) {
                           return std::to_string(static_cast<int>(param_info.param.deadrise_deg)) + "deg";
                         });

TEST(HarnessDigitisedReferenceTable, TabulatedPeaksIfCarried) {
  // The published peaks table, if the project carries it in reference_data/ (or the path has it).
  const sv::ReferenceSearchPath path = sv::ReferenceSearchPath::standard();
  const std::string name = "zhao_faltinsen_1993_similarity_peaks.csv";
  const auto file = path.find(name);
  if (!file) GTEST_SKIP() << path.not_available_message(name);
  const sv::ReferenceTable t = sv::read_reference_table(*file);
  const auto& deg = t.column("deadrise_deg");
  const auto& cp = t.column("Cp_max");
  bool found30 = false;
  for (std::size_t i = 0; i < t.row_count(); ++i)
    if (deg[i] == 30.0) {
      found30 = true;
      EXPECT_EQ(cp[i], 6.927);
    }
  EXPECT_TRUE(found30);
}
