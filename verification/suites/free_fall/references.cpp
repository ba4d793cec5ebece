#include "verification/suites/free_fall/references.hpp"

#include <cstdio>

#include "verification/metrics/norms.hpp"
#include "verification/references/reference_curve.hpp"
#include "verification/references/search_path.hpp"

namespace slamsph::verification {

namespace {

// The quantities of the drop test, in the order of zhirong_reference_files.
const std::vector<std::string>& drop_test_quantities() {
  static const std::vector<std::string> q = {"displacement", "velocity", "p1", "p2", "p3"};
  return q;
}

}  // namespace

std::vector<std::string> zhirong_reference_files(double deadrise_deg) {
  char d[32];
  std::snprintf(d, sizeof d, "%.1fdeg", deadrise_deg);
  std::vector<std::string> out;
  for (const std::string& q : drop_test_quantities())
    out.push_back(std::string("zhirong_2016_") + d + "_" + q + ".csv");
  return out;
}

namespace free_fall {

namespace {

// The run's series for quantity q of drop_test_quantities() (empty when the run has no such sensor).
std::vector<double> quantity(const FallRun& f, std::size_t q) {
  if (q == 0) return f.z;
  if (q == 1) return f.v;
  if (q - 2 < f.p.size()) return f.p[q - 2];
  return {};
}

}  // namespace

DropTestComparison compare_with_drop_test(const FallRun& true_mass, double deadrise_deg,
                                          const std::vector<std::filesystem::path>& extra_dirs) {
  ReferenceSearchPath path = ReferenceSearchPath::standard();
  for (const auto& d : extra_dirs) path.add_directory(d);
  DropTestComparison out;
  out.table.title = "Zhirong et al. (2016) drop test (user-supplied curves)";
  out.table.header = {"file", "quantity", "points used", "L2 [abs]", "L2 [rel]", "Linf [abs]"};
  const auto files = zhirong_reference_files(deadrise_deg);
  for (std::size_t q = 0; q < files.size(); ++q) {
    const auto found = path.find(files[q]);
    if (!found) {
      out.not_found.push_back(path.not_available_message(files[q]));
      continue;
    }
    const ReferenceCurve ref = read_reference_curve(*found);
    const std::vector<double> y = quantity(true_mass, q);
    if (y.empty()) continue;
    const CurveComparison cmp = compare_to_reference(true_mass.t, y, ref);
    out.table.rows.push_back({files[q], drop_test_quantities()[q], std::to_string(cmp.n_used),
                              format_significant(cmp.l2), format_significant(cmp.rel_l2),
                              format_significant(cmp.linf)});
  }
  return out;
}

}  // namespace free_fall
}  // namespace slamsph::verification
