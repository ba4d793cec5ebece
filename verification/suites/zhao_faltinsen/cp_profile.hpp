#pragma once
// From the face sensors of a wedge run to Cp(zeta): the analysis steps of the Zhao-Faltinsen
// suite, each small enough to test on synthetic data (tests/verification/test_zhao_faltinsen.cpp).
// The method, and why each rule and number is what it is, is written once, in
// verification/cases/zhao_faltinsen/README.md ("From sensor readings to Cp(ζ)").
#include <functional>
#include <string>
#include <vector>

namespace slamsph::verification {

// The support rule: the smallest Shepard weight of a used reading.
inline constexpr double kMinSensorWeight = 0.25;
inline constexpr double kPoolStart = 0.5, kPoolEnd = 1.0;  // pooling window, fractions of T
inline constexpr double kZetaBinWidth = 0.025;
inline constexpr int kMinBinCount = 3;  // readings a pooled bin needs
// The pooled peak is searched for at zeta <= 0.6, below the jet (README: "Peak").
inline constexpr double kPeakZetaMax = 0.6;
// The lower face, where the contact weight is measured.
inline constexpr double kContactZetaLo = -0.9, kContactZetaHi = 0.0;
inline constexpr int kSpreadWindows = 10;   // sub-windows of 0.05 T over [0.5, 1] T
// Sub-windows a bin must hold readings in to be the pooled peak: the fewest whose means give a
// standard error with two degrees of freedom (README: "Peak").
inline constexpr int kMinPeakWindows = 3;
inline constexpr int kCollapsePoints = 64;  // zeta points the collapse is compared on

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
  // its name ("linear" beside a Shepard-read run, "shepard" beside a linear or a wall_fit one).
  std::vector<std::vector<double>> other;
  std::string other_name;
};

// Reads the series of a wedge run file (throws RunFileError for a file that is not one).
WedgeSensorData read_wedge_sensor_data(const std::string& run_file, double beta, double V,
                                       double rho0);

// zeta = (body_z + s sin beta) / (V t) of sensor k at row i, and Cp = p / (0.5 rho0 V^2).
double sample_zeta(const WedgeSensorData& data, std::size_t k, std::size_t i);
double cp_of(const WedgeSensorData& data, double p);
// Reading i of sensor k passes the support rule (t > 0, finite, weight >= min_weight).
bool usable(const WedgeSensorData& data, std::size_t k, std::size_t i, double min_weight);

// Contact of the fluid with the face: the mean Shepard weight of every reading (used or not) with
// t in [t_lo, t_hi] and zeta in [zeta_lo, zeta_hi]. NaN when there is no reading. What a value
// means for the kernel of the run: face_contact.hpp.
double mean_face_weight(const WedgeSensorData& data, double t_lo, double t_hi, double zeta_lo,
                        double zeta_hi);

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
                      double width = kZetaBinWidth, int min_count = kMinBinCount);

// How well a pooled bin is known under the acoustic ringing: the bin [zeta_lo + i w, zeta_lo +
// (i + 1) w) holding zeta is averaged separately over `windows` equal sub-windows of [t_lo, t_hi];
// std_error = sample std of those means / sqrt(count), count the sub-windows with a sample (NaN
// below 2). It treats the sub-window means as independent, so a sub-window must outlast the
// ringing's correlation time.
struct BinSpread {
  double mean = 0.0, std_error = 0.0, min = 0.0, max = 0.0;
  int count = 0;
};
BinSpread bin_spread_over_time(const std::vector<CpSample>& samples, double zeta, double t_lo,
                               double t_hi, int windows, double zeta_lo = -1.0,
                               double width = kZetaBinWidth);

// The mean of a time series v(t) over each of `windows` equal sub-windows of [t_lo, t_hi], and the
// spread of those means (the pair force's standard error under the ringing, as for the bins).
BinSpread series_spread_over_time(const std::vector<double>& t, const std::vector<double>& v,
                                  double t_lo, double t_hi, int windows);

// The sensors at the recorded row nearest to t (used readings only).
CpProfile profile_at(const WedgeSensorData& data, double t, double min_weight = kMinSensorWeight);

struct ProfilePeak {
  double cp = 0.0, zeta = 0.0;
};
// The largest point of a profile at or below zeta_hi (throws std::invalid_argument where there is
// none).
ProfilePeak profile_peak(const CpProfile& profile, double zeta_hi = 1e300);

// The pooled peak: the largest bin of `pooled` (binned from `samples`) at or below zeta_hi whose
// readings fall in at least min_windows of the `windows` sub-windows of [t_lo, t_hi], so that its
// standard error is measured; a bin that the sensors pass through in one sub-window (a transient,
// not a part of the self-similar profile) is not the peak. Throws std::invalid_argument where no
// bin qualifies.
ProfilePeak pooled_peak(const CpProfile& pooled, const std::vector<CpSample>& samples, double t_lo,
                        double t_hi, int windows = kSpreadWindows,
                        int min_windows = kMinPeakWindows, double zeta_hi = kPeakZetaMax);

// The mean of a profile over [lo, hi]: the integral of its piecewise-linear interpolant (held at
// its end values beyond its first and last points) divided by hi - lo. NaN for an empty profile
// or hi <= lo.
double band_mean(const CpProfile& profile, double lo, double hi);

// How well a functional of the pooled profile (a band mean, the force coefficient) is known under
// the ringing: the samples of each of `windows` equal sub-windows of [t_lo, t_hi] binned as the
// pooled profile is (bin_by_zeta over zeta in [-1, 2]) and the functional taken of each; mean,
// min, max and std error as bin_spread_over_time (NaN error below two sub-windows with a profile).
BinSpread functional_spread_over_time(const std::vector<CpSample>& samples, double t_lo,
                                      double t_hi, int windows,
                                      const std::function<double(const CpProfile&)>& functional);

// (1 / tan beta) int Cp dzeta by the trapezoidal rule from zeta = -1 (the first point's value held
// down to the keel) to the last point at or below zeta_hi: the vertical force of both faces over
// rho V^3 t. Zero for an empty profile.
double force_coefficient(const std::vector<double>& zeta, const std::vector<double>& cp,
                         double beta, double zeta_hi = 1e300);

// How far profiles taken at different times are from one curve: on n points evenly spread over
// the zeta range all of them cover (capped at zeta_hi), rms(Cp_i - mean Cp) / rms(mean Cp) over
// all profiles and points (0 for a perfect collapse). NaN when fewer than two profiles or no
// common range.
double collapse_spread(const std::vector<CpProfile>& profiles, double zeta_hi,
                       int n = kCollapsePoints);

}  // namespace slamsph::verification
