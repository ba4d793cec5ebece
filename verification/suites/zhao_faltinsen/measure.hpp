#pragma once
// The Zhao-Faltinsen suite's numbers: what it knows of each case (its scene's physics and its
// references) and what it measured on each run file. Internal to the suite's folder.
#include <optional>
#include <string>
#include <vector>

#include "solver/kernel.hpp"
#include "solver/scene.hpp"
#include "verification/metrics/norms.hpp"
#include "verification/references/reference_curve.hpp"
#include "verification/suites/zhao_faltinsen/ladder.hpp"
#include "verification/suites/zhao_faltinsen/zhao_faltinsen_suite.hpp"

namespace slamsph::verification::zhao_faltinsen {

inline constexpr double kCollapseTimes[] = {0.5, 0.7, 0.9};  // fractions of T
inline constexpr double kSpikeEnd = 0.1;  // first-contact spike window, fraction of T
// A run may end this fraction of T before T and still count as reaching it: a case file writes
// run.end_time to four or five significant digits (20 deg: 0.08318 s against T = 0.083184 s).
inline constexpr double kWindowEndSlack = 1e-4;
// The compared window ends where the reference, past its peak, falls below 10 % of the peak.
inline constexpr double kJetFraction = 0.1;

// The bands of zeta whose mean Cp the ladder judges (README.md, "Judged along the ladder"): the
// lower face, where the similarity solution and the MLM agree; the rise towards the peak; the
// peak itself up to kPeakZetaMax, below the jet.
struct CpBand {
  const char* key;  // in metric names: band_<key>
  double lo, hi;
};
inline constexpr CpBand kBands[] = {{"lower", -1.0, 0.0}, {"rise", 0.0, 0.3}, {"peak", 0.3, 0.6}};
inline constexpr std::size_t kBandCount = sizeof(kBands) / sizeof(kBands[0]);

// What the run file says about the run itself.
struct RunSummary {
  std::string run_file;
  bool completed = false, reused = false;
  std::string failure, diagnosis;
  double wall = 0.0, threads = 0.0, particles = 0.0, steps = 0.0;
  double largest_speed = 0.0;  // the fastest fluid particle of the recorded series
  std::string code_version;
};

// One run of one case at one dx, and what the suite measured on it.
struct RunMeasure {
  double dx = 0.0;
  double delta_over_dx = 0.0;  // Wagner's jet-root thickness at T over dx
  std::string label;           // "6mm"
  RunSummary run;

  CpProfile pooled;  // Cp(zeta) over the pooling window
  std::size_t pooled_samples = 0;
  ProfilePeak peak;
  BinSpread peak_spread;   // the peak bin over 0.05 T sub-windows (ringing)
  // The largest bin at zeta <= kPeakZetaMax whatever its sub-windows, and how many it is seen in
  // (the peak where that is at least kMinPeakWindows).
  ProfilePeak largest_bin;
  int largest_bin_windows = 0;
  double cf = 0.0;         // (1/tan b) int Cp dzeta of the pooled profile
  BinSpread cf_spread;     // the same over 0.05 T sub-windows
  double band[kBandCount] = {};  // mean pooled Cp over each of kBands
  BinSpread band_spread[kBandCount];
  double cf_pair = 0.0;    // mean F_y / (rho V^3 t) of the pair forces over the window
  BinSpread cf_pair_spread;  // the same over 0.05 T sub-windows
  double cf_sensor = 0.0;  // mean of the instantaneous sensor-integrated coefficient
  std::vector<double> cf_t, cf_sensor_t, cf_pair_t;  // time series for the figure
  std::optional<CurveComparison> cmp;                // against the case's similarity curve
  double mlm_lower = 0.0;  // relative L2 against the MLM over zeta in [-1, 0]
  double contact = 0.0;    // mean Shepard weight of the lower-face readings
  // The same pooling of the other reading of the sensors, where the run file has it (not judged).
  std::string other_name;
  std::optional<CpProfile> pooled_other;
  ProfilePeak peak_other;
  std::optional<CurveComparison> cmp_other;
  double mlm_lower_other = 0.0;
  std::vector<CpProfile> at_times;  // instantaneous profiles at kCollapseTimes
  double collapse = 0.0;
  double collapse_hi = 0.0;
  double spike_cp = 0.0, spike_t = 0.0;
};

// The physics of a case's scene that the analysis and the notes use.
struct CasePhysics {
  double beta = 0.0, V = 1.0, rho0 = 1000.0, c0 = 0.0;
  double T = 0.0;  // similarity window B tan(beta) / (pi V)
  double keel_x = 0.0;
  double H = 1.0;                              // still-water depth [m]
  double breadth = 0.0, height = 0.0;          // of the wedge [m]
  double tank_width = 0.0, tank_height = 0.0;  // [m]
  double gravity = 0.0;                        // [m/s^2]
  KernelType kernel = KernelType::Quintic;
  double h_over_dx = 0.0;  // the kernel's h/dx as the run resolves it
  std::string reading;     // how the sensors read the face: "Shepard" or "linear"
  // When the first acoustic echo from the tank's bottom or side walls would reach the keel
  // without absorbing layers [s], and the layers the case has (width 0: none).
  double first_echo = 0.0, layer_width = 0.0, layer_strength = 0.0;
};
CasePhysics case_physics(const Scene& scene);

// The in-house similarity solution's own figures (similarity_reference.hpp) and what it is
// cross-checked against: the tabulated peak and the digitised curve, reported, never judged.
struct SimilarityCrossCheck {
  double residual = 0.0;  // 2-norm of the collocation equations at the end of Newton's method
  double seconds = 0.0;   // the solve's wall time (0 when it came from the process's cache)
  double spray_root_zeta = 0.0, jet_tip_zeta = 0.0;
  double force_from_curve = 0.0;  // the trapezoidal rule on the solution's tabulated Cp(zeta)
  std::optional<double> table_cp, table_zeta;  // reference_data/ (20 and 30 deg)
  std::optional<ReferenceCurve> digitised;     // found on the reference search path
  std::string digitised_missing;               // its not-available message
};

struct CaseResult {
  const ZhaoFaltinsenCase* c = nullptr;
  const SchemePreset* preset = nullptr;  // null: no preset named (synthetic results)
  CasePhysics phys;
  // The judged reference: the in-house similarity Cp(zeta), peak and F / (rho V^3 t); without a
  // solution (the solver failed) none of them, and curve_missing says why.
  std::optional<ReferenceCurve> curve;
  std::string curve_missing;
  std::optional<double> ref_cp, ref_zeta;
  double ref_force = 0.0;
  SimilarityCrossCheck cross;
  double zeta_cut = 0.0;         // upper end of the compared window (jet left out); from the curve
  std::vector<RunMeasure> runs;  // coarse to fine

  bool own_curve() const { return curve.has_value(); }
  std::string preset_name() const { return preset ? preset->name : std::string("-"); }
  // "deadrise_30 (thesis)" in prose; "deadrise_30" without a preset.
  std::string label() const { return preset ? c->name + " (" + preset->name + ")" : c->name; }
  // The verdict case name of the case over its ladder: "deadrise_30/thesis".
  std::string verdict_name() const { return c->name + "/" + preset_name(); }
  // The similarity peak, else (no solution) the MLM's.
  double peak_scale() const;
  // F / (rho V^3 t) of the similarity solution; NaN without one.
  double reference_force() const;
};

// Where, beyond its peak, the reference first falls below kJetFraction of the peak.
double jet_start(const ReferenceCurve& curve);
// How sharp the reference peak is: the zeta distance from the peak to where, past it, the curve
// has fallen to half the peak.
double peak_fall_width(const ReferenceCurve& curve);

// The pooled profile against a curve over zeta <= zeta_cut (the compared window: the jet left
// out), Steffen-interpolated (throws where no point of the profile lies within the curve's range).
CurveComparison profile_against_curve(const CpProfile& pooled, const ReferenceCurve& curve,
                                      double zeta_cut);

// Every number of one completed run (throws where the run file leaves nothing to measure).
void measure_run(const CaseResult& cr, RunMeasure& m);

// The completed runs of a case, coarse to fine, and their errors against the similarity solution.
struct SweepErrors {
  std::vector<double> dx, delta_over_dx, cp_max, cf, wall;
  std::vector<double> e_cp, e_l2, e_cf;  // |Cp_max / table - 1|, rel L2, |CF / reference - 1|
};
SweepErrors sweep_errors(const CaseResult& cr);

}  // namespace slamsph::verification::zhao_faltinsen
