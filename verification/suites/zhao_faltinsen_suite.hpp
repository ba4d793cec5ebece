#pragma once
// Constant-velocity wedge entry against Zhao & Faltinsen (1993): runs the solver's wedge scene
// (verification/cases/zhao_faltinsen/wedge_<deadrise>.toml) at a list of particle spacings, turns
// the face sensors into Cp(zeta), and sets it beside the similarity solution (peak table in
// reference_data/, digitised curves through the reference search path), Wagner's outer solution
// and the modified Logvinovich model (MLM). Every value is judged against
// verification/cases/zhao_faltinsen/metrics.toml; the method and every number are explained in
// verification/cases/zhao_faltinsen/README.md.
//
// From sensor readings to Cp(zeta) (the rules, also written into the results' notes):
//   zeta = z / (V t) with z = body_z + s sin(beta) the height of the sensor at arc s above the
//   still surface (apex at zeta = -1), Cp = p / (0.5 rho0 V^2); a reading is used only where its
//   Shepard weight sum_j W_ij V_j (fluid only) is at least kMinSensorWeight (0.25: half the ~0.5 of
//   full one-sided support; below it the sensor sits in the thin jet or in air and the normalised
//   pressure is noise); the similarity profile of a run is every used reading in the pooling window
//   t in [0.5 T, T] (T = B tan(beta) / (pi V), the similarity window), averaged in bins of zeta
//   (time averaging at fixed zeta: the flow is self-similar, the acoustic ringing of a weakly
//   compressible fluid is not); the first half of the window, with the first-contact acoustic
//   spike and the time when the wetted face spans only a few particles, is left out;
//   the force coefficient F / (rho V^3 t) = (1 / tan beta) int Cp dzeta (both faces: on the face
//   dx = V t dzeta / tan(beta), vertical force per face int p dx).
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "verification/references/search_path.hpp"
#include "verification/report/results.hpp"

namespace slamsph::verification {

// One deadrise of the suite.
struct ZhaoFaltinsenCase {
  std::string name;  // "deadrise_30": verdict case names and metric names
  double deadrise_deg = 30.0;
  std::string case_file;        // file name in the case directory
  std::string reference_curve;  // digitised Cp(zeta) file looked up on the search path
  bool own_reference = true;    // false: the curve is the 30 deg one, shown beside (35.6 deg)
  std::optional<double> table_deadrise;  // row of the peaks table, when it has one
};

// 30 (Zhao-Faltinsen), 20 (Zhao-Faltinsen) and 35.6 (the thesis) degrees.
const std::vector<ZhaoFaltinsenCase>& zhao_faltinsen_cases();

struct ZhaoFaltinsenOptions {
  // "coarse" (the default ctest, 20 mm) or "acceptance" (the sweep): the first part of every
  // metric name, so one metrics file holds both variants' tolerances.
  std::string variant = "acceptance";
  std::vector<double> resolutions = {0.010, 0.008, 0.006, 0.004};  // dx [m], any order
  std::vector<double> deadrises = {30.0, 20.0, 35.6};       // a subset of zhao_faltinsen_cases()
  std::filesystem::path cases_dir;     // empty: verification_cases_dir() / "zhao_faltinsen"
  std::filesystem::path metrics_file;  // empty: cases_dir / "metrics.toml"
  std::filesystem::path run_dir;       // where the run files go (required)
  // Where the pressure-field scatter (.dat, .gp and, with gnuplot, .png) goes; empty: not written.
  std::filesystem::path figure_dir;
  int threads = 2;
  // Reuse a run file found in run_dir when it completed and records the same resolved options
  // (the report says so); otherwise every run is made afresh.
  bool reuse_runs = false;
  std::ostream* progress = nullptr;  // one line per run (and the solver's progress lines)
  std::optional<ReferenceSearchPath> references;  // empty: ReferenceSearchPath::standard()
  std::string suite_name;  // empty: "zhao_faltinsen" (acceptance) or "zhao_faltinsen_<variant>"
  std::vector<std::string> overrides;  // extra scene overrides for every run (key=value)
};

// Runs the suite. Verdict case names "<case>/dx_<mm>mm" (per run) or "<case>" (over the sweep);
// metric names "<variant>.<case>.dx_<mm>mm.<what>" and "<variant>.<case>.<what>". Throws when
// the metrics or a case file cannot be read, or a run cannot be written; a run that fails
// (instability) gives failed verdicts with its diagnosis.
SuiteResults run_zhao_faltinsen_suite(const ZhaoFaltinsenOptions& options);

// ------------------------------------------------------------------------------------------
// The analysis steps, exposed for tests (tests/verification/test_zhao_faltinsen.cpp).

inline constexpr double kMinSensorWeight = 0.25;
inline constexpr double kPoolStart = 0.5, kPoolEnd = 1.0;  // pooling window, fractions of T
inline constexpr double kZetaBinWidth = 0.025;
// The pooled peak is searched for below the jet: zeta <= 0.6, just above Wagner's spray root
// pi/2 - 1 = 0.571 (which does not depend on deadrise) and at the jet start of the digitised
// similarity curves (0.605 at 30 deg, 0.599 at 20 deg, where Cp has fallen below 10 % of its
// peak). Beyond it the sensors read the thin jet, a few particles thick at most, where the
// similarity Cp is nearly zero and a Shepard reading of a handful of particles is noise.
inline constexpr double kPeakZetaMax = 0.6;

// The face sensors of one wedge run, as time series.
struct WedgeSensorData {
  double beta = 0.0;  // deadrise [rad]
  double V = 1.0;     // entry speed [m/s]
  double rho0 = 1000.0;
  std::vector<double> arc;                            // s_k [m] from the keel along the face
  std::vector<double> time;                           // t [s] from first contact
  std::vector<double> body_z;                         // keel height above the still surface [m]
  std::vector<double> force_y;                        // fluid force on the body [N/m]
  std::vector<std::vector<double>> pressure, weight;  // [sensor][row]
  // The other reading of the same sensors ([sensor][row]; empty in a run file without it) and
  // its name ("linear" beside a Shepard-read run, "shepard" beside a linear one).
  std::vector<std::vector<double>> other;
  std::string other_name;
};

// Reads the series of a wedge run file (throws RunFileError for a file that is not one).
WedgeSensorData read_wedge_sensor_data(const std::string& run_file, double beta, double V,
                                       double rho0);

// Contact of the fluid with the face: the mean Shepard weight of every reading (used or not) with
// t in [t_lo, t_hi] and zeta in [zeta_lo, zeta_hi]. For the quintic kernel at h = 1.33 dx a point
// on a flat face with the fluid's edge on the face has weight 0.50; with the edge dx/2 off the face
// 0.30, dx off 0.14. NaN when there is no reading.
double mean_face_weight(const WedgeSensorData& data, double t_lo, double t_hi, double zeta_lo,
                        double zeta_hi);
inline constexpr double kContactZetaLo = -0.9, kContactZetaHi = 0.0;

struct CpSample {
  double t = 0.0, zeta = 0.0, cp = 0.0, weight = 0.0;
  int sensor = 0;
};

// Every reading with t in [t_lo, t_hi], t > 0, a finite pressure and weight >= min_weight.
std::vector<CpSample> similarity_samples(const WedgeSensorData& data, double t_lo, double t_hi,
                                         double min_weight = kMinSensorWeight);

// Cp(zeta) as points, increasing zeta.
struct CpProfile {
  std::vector<double> zeta, cp;
  std::vector<int> count;  // samples behind each point (1 for an instantaneous profile)
};

// Mean Cp in bins [zeta_lo + i w, zeta_lo + (i + 1) w) with at least min_count samples, at the
// mean zeta of the bin's samples.
CpProfile bin_by_zeta(const std::vector<CpSample>& samples, double zeta_lo, double zeta_hi,
                      double width = kZetaBinWidth, int min_count = 3);

// How well a pooled bin is known under the acoustic ringing: the bin [zeta_lo + i w, zeta_lo +
// (i + 1) w) holding zeta is averaged separately over `windows` equal sub-windows of [t_lo, t_hi];
// std_error = sample std of those means / sqrt(count), count the sub-windows with a sample (NaN
// below 2). It treats the sub-window means as independent, so a sub-window must outlast the
// ringing's correlation time (0.05 T: several acoustic crossings of the wetted width).
struct BinSpread {
  double mean = 0.0, std_error = 0.0, min = 0.0, max = 0.0;
  int count = 0;
};
BinSpread bin_spread_over_time(const std::vector<CpSample>& samples, double zeta, double t_lo,
                               double t_hi, int windows, double zeta_lo = -1.0,
                               double width = kZetaBinWidth);
inline constexpr int kSpreadWindows = 10;  // sub-windows of 0.05 T over [0.5, 1] T

// The sensors at the recorded row nearest to t (used readings only).
CpProfile profile_at(const WedgeSensorData& data, double t, double min_weight = kMinSensorWeight);

struct ProfilePeak {
  double cp = 0.0, zeta = 0.0;
};
// The largest point of a profile at or below zeta_hi (throws std::invalid_argument where there is
// none).
ProfilePeak profile_peak(const CpProfile& profile, double zeta_hi = 1e300);

// (1 / tan beta) int Cp dzeta by the trapezoidal rule from zeta = -1 (the first point's value held
// down to the keel) to the last point at or below zeta_hi: the vertical force of both faces over
// rho V^3 t. Zero for an empty profile.
double force_coefficient(const std::vector<double>& zeta, const std::vector<double>& cp,
                         double beta, double zeta_hi = 1e300);

// How far profiles taken at different times are from one curve: on n points evenly spread over
// the zeta range all of them cover (capped at zeta_hi), rms(Cp_i - mean Cp) / rms(mean Cp) over
// all profiles and points (0 for a perfect collapse). NaN when fewer than two profiles or no
// common range.
double collapse_spread(const std::vector<CpProfile>& profiles, double zeta_hi, int n = 64);

}  // namespace slamsph::verification
