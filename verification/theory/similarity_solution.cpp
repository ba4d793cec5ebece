// What the similarity flow gives on the face: Cp(zeta), its peak, the spray root, the jet tip, the
// force.
#include "verification/theory/similarity_solution.hpp"

#include "verification/metrics/gsl_support.hpp"
#include "verification/theory/similarity_kernels.hpp"
#include "verification/theory/similarity_quadrature.hpp"

#include <fmt/format.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_min.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace slamsph::verification {
namespace {
constexpr double pi_ = 3.14159265358979323846;

// Face samples below xi = 1/2: uniform in the grid's s (two per step), from the first node up; then
// xi = 1 - u^2 / 2 towards the keel (120 samples).
std::vector<double> face_parameters(const SimilarityFlowState& s) {
  const auto& g = s.kernels->grid;
  std::vector<double> xi;
  // The first 10 units of log(xi) are left out: the face kernels (width 1 in log xi) there reach
  // past the grid's end, and a sample 1.6 above it read Cp = 2.8 in a jet at Cp ~ 0 (20 deg).
  for (double sj = g.s_min; sj <= g.s_max; sj += 0.5 * g.step) {
    if (g.log_eta(sj) < s.l.front() + 10.0) continue;
    const double x = std::exp(g.log_eta(sj));
    if (x >= 0.5) break;
    xi.push_back(x);
  }
  constexpr int keel_side = 120;
  for (int k = keel_side; k >= 1; --k) {
    const double u = static_cast<double>(k) / keel_side;
    xi.push_back(1.0 - 0.5 * u * u);
  }
  return xi;
}

// int_a^b xi |dZ/dxi| dl (l = log xi), by n-point Gauss-Legendre (both ends below xi = 1/2).
double arc_between(const SimilarityFlowState& s, double la, double lb, int points) {
  std::unique_ptr<gsl_integration_glfixed_table, void (*)(gsl_integration_glfixed_table*)> t(
      gsl_integration_glfixed_table_alloc(points), gsl_integration_glfixed_table_free);
  double sum = 0.0;
  for (int q = 0; q < points; ++q) {
    double node = 0.0, weight = 0.0;
    gsl_integration_glfixed_point(la, lb, q, &node, &weight, t.get());
    sum += weight * std::exp(node) * face_map_modulus(s, std::exp(node));
  }
  return sum;
}

// Distances from the keel of increasing parameters xi (all below 1/2): from xi = 1/2 downwards,
// interval by interval (4-point Gauss-Legendre in log xi).
std::vector<double> distances_from_keel(const SimilarityFlowState& s, const std::vector<double>& xi) {
  std::vector<double> r(xi.size());
  double acc = face_arc_from_keel(s, 0.5), upper = std::log(0.5);
  for (std::size_t k = xi.size(); k-- > 0;) {
    acc += arc_between(s, std::log(xi[k]), upper, 4);
    upper = std::log(xi[k]);
    r[k] = acc;
  }
  return r;
}

double cp_at_log_xi(double lx, void* params) {
  return -similarity_face_point(*static_cast<const SimilarityFlowState*>(params), std::exp(lx)).cp;
}

struct MinimizerDeleter {
  void operator()(gsl_min_fminimizer* m) const { gsl_min_fminimizer_free(m); }
};

// The peak: the largest face sample face[best], refined by Brent's method in log(xi) between its
// neighbours (xi_of_face[k] is face[k]'s parameter, decreasing from the keel). The keel (best = 0)
// and the jet tip end the face: a largest sample there is the peak itself.
void find_peak(SimilaritySolution& out, const std::vector<double>& xi_of_face, std::size_t best) {
  out.cp_max = out.face[best].cp, out.zeta_max = out.face[best].zeta;
  if (best == 0 || best + 1 >= out.face.size()) return;
  const double xi_lo = xi_of_face[best + 1], xi_best = xi_of_face[best],
               xi_hi = xi_of_face[best - 1];
  gsl_function F{&cp_at_log_xi, const_cast<SimilarityFlowState*>(&out.flow)};
  ScopedGslErrorHandlerOff guard;
  std::unique_ptr<gsl_min_fminimizer, MinimizerDeleter> m(
      gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent));
  if (gsl_min_fminimizer_set(m.get(), &F, std::log(xi_best), std::log(xi_lo), std::log(xi_hi)) !=
      GSL_SUCCESS)
    return;
  for (int it = 0; it < 100; ++it) {
    gsl_min_fminimizer_iterate(m.get());
    if (gsl_min_test_interval(gsl_min_fminimizer_x_lower(m.get()),
                              gsl_min_fminimizer_x_upper(m.get()), 1e-10, 0.0) == GSL_SUCCESS)
      break;
  }
  const auto p = similarity_face_point(out.flow, std::exp(gsl_min_fminimizer_x_minimum(m.get())));
  out.cp_max = p.cp, out.zeta_max = p.zeta;
}

// The spray root: where the free surface is vertical (slope -pi/2), turning from the jet into the
// outer surface; linear interpolation between the nodes that bracket it.
void find_spray_root(SimilaritySolution& out) {
  const auto& s = out.flow;
  for (std::size_t j = 1; j < s.slope.size(); ++j) {
    const double a = s.slope[j - 1] + pi_ / 2.0, b = s.slope[j] + pi_ / 2.0;
    if (a < 0.0 && b >= 0.0) {
      const double t = a / (a - b);
      const auto z = s.z[j - 1] + t * (s.z[j] - s.z[j - 1]);
      out.spray_root_zeta = z.imag() - 1.0, out.spray_root_x = z.real();
      return;
    }
  }
  throw std::runtime_error("solve_similarity: the free surface never turns vertical");
}

// F / (rho V^3 t) = 2 int_0^{x_tip} Cp/2 dX = cos(beta) int_0^1 Cp(xi) |dZ/dxi| dxi: Gauss-Jacobi
// with the keel's weight (1 - xi)^gamma on [1/2, 1], Gauss-Legendre panels in log(xi) below.
double face_force(const SimilarityFlowState& s) {
  ScopedGslErrorHandlerOff guard;
  constexpr int n_jacobi = 40, n_legendre = 4;
  std::unique_ptr<gsl_integration_fixed_workspace, void (*)(gsl_integration_fixed_workspace*)> w(
      gsl_integration_fixed_alloc(gsl_integration_fixed_jacobi, n_jacobi, 0.5, 1.0, s.gamma, 0.0),
      gsl_integration_fixed_free);
  std::unique_ptr<gsl_integration_glfixed_table, void (*)(gsl_integration_glfixed_table*)> t(
      gsl_integration_glfixed_table_alloc(n_legendre), gsl_integration_glfixed_table_free);
  if (!w || !t) throw std::runtime_error("solve_similarity: GSL allocation failed");
  double sum = 0.0;
  for (int q = 0; q < n_jacobi; ++q) {
    const double xi = gsl_integration_fixed_nodes(w.get())[q];
    sum += gsl_integration_fixed_weights(w.get())[q] * similarity_face_point(s, xi).cp *
           face_map_modulus(s, xi) / std::pow(1.0 - xi, s.gamma);
  }
  // Below 1/2, interval by interval between the samples (uniform in s), 4 Gauss points each,
  // the distance at a Gauss point from the interval's upper end.
  const auto xi = face_parameters(s);
  std::vector<double> below;
  for (double x : xi)
    if (x < 0.5) below.push_back(x);
  below.push_back(0.5);
  const auto r_end = distances_from_keel(s, below);
  for (std::size_t k = 0; k + 1 < below.size(); ++k) {
    const double la = std::log(below[k]), lb = std::log(below[k + 1]);
    for (int q = 0; q < n_legendre; ++q) {
      double node = 0.0, weight = 0.0;
      gsl_integration_glfixed_point(la, lb, q, &node, &weight, t.get());
      const double x = std::exp(node), r = r_end[k + 1] + arc_between(s, node, lb, 4);
      sum += weight * x * similarity_face_point_at(s, x, r).cp * face_map_modulus(s, x);
    }
  }
  return std::cos(s.beta) * sum;
}

}  // namespace

namespace {
void read_face(SimilaritySolution& out);
void check_deadrise(double deadrise_deg);
}  // namespace

SimilarityFacePoint similarity_face_point(const SimilarityFlowState& s, double xi) {
  return similarity_face_point_at(s, xi, face_distance_from_keel(s, xi));
}

SimilarityFacePoint similarity_face_point_at(const SimilarityFlowState& s, double xi, double r) {
  SimilarityFacePoint p;
  p.r = r;
  p.zeta = p.r * std::sin(s.beta) - 1.0;
  if (xi >= 1.0) {
    p.cp = 1.0 - 2.0 * face_potential(s, 1.0);  // the keel: a stagnation point
    return p;
  }
  // Velocity along the face, outwards: q_r = dphi/dr, r decreasing as xi grows.
  const double q = -face_potential_derivative(s, xi) / face_map_modulus(s, xi);
  p.cp = 1.0 - 2.0 * face_potential(s, xi) + 2.0 * p.r * q - q * q;
  return p;
}

namespace {
void check_deadrise(double deadrise_deg) {
  if (!(deadrise_deg >= 4.0 && deadrise_deg <= 80.0))
    throw std::invalid_argument(fmt::format(
        "solve_similarity: deadrise {} deg is outside the solver's range [4, 80] deg",
        deadrise_deg));
}
}  // namespace

SimilaritySolution solve_similarity(double deadrise_deg, const SimilarityGrid& grid) {
  check_deadrise(deadrise_deg);
  SimilaritySolution out;
  out.deadrise_deg = deadrise_deg;
  out.flow = solve_similarity_flow(deadrise_deg * pi_ / 180.0, grid, out.newton_iterations,
                                   out.residual_norm);
  read_face(out);
  return out;
}

SimilaritySolution solve_similarity(double deadrise_deg, const SimilarityResolution& res) {
  check_deadrise(deadrise_deg);
  SimilaritySolution out;
  out.deadrise_deg = deadrise_deg;
  out.flow = solve_similarity_flow_continued(deadrise_deg, res, out.newton_iterations);
  double sq = 0.0;
  for (double r : similarity_residuals(out.flow)) sq += r * r;
  out.residual_norm = std::sqrt(sq);
  read_face(out);
  return out;
}

namespace {
// The face pressure, its peak, the spray root, the jet tip and the force of a solved flow.
void read_face(SimilaritySolution& out) {
  const auto xi = face_parameters(out.flow);
  std::size_t best = 0;
  out.face.reserve(xi.size() + 2);
  std::vector<double> low;
  for (double x : xi)
    if (x < 0.5) low.push_back(x);
  const auto r_low = distances_from_keel(out.flow, low);
  for (std::size_t k = xi.size(); k-- > 0;) {
    const double r = xi[k] < 0.5 ? r_low[k] : face_arc_from_keel(out.flow, xi[k]);
    out.face.push_back(similarity_face_point_at(out.flow, xi[k], r));
  }
  out.face.insert(out.face.begin(), similarity_face_point(out.flow, 1.0));
  SimilarityFacePoint tip;
  tip.r = out.flow.r_tip, tip.zeta = tip.r * std::sin(out.flow.beta) - 1.0, tip.cp = 0.0;
  out.face.push_back(tip);  // the jet tip: the fluid at rest relative to the tip, p = 0
  out.cp_min = out.face.front().cp;
  for (std::size_t k = 0; k < out.face.size(); ++k) {
    if (out.face[k].cp > out.face[best].cp) best = k;
    out.cp_min = std::min(out.cp_min, out.face[k].cp);
  }
  // best indexes face (keel first); xi runs the other way, offset by the keel point.
  std::vector<double> xi_of_face(out.face.size(), 1.0);
  for (std::size_t k = 0; k < xi.size(); ++k) xi_of_face[xi.size() - k] = xi[k];
  xi_of_face.back() = 0.0;
  find_peak(out, xi_of_face, best);
  find_spray_root(out);
  out.jet_tip_zeta = tip.zeta;
  out.jet_tip_angle_deg = out.flow.tip_exponent * 90.0;  // p = 2 alpha / pi
  out.force_coefficient = face_force(out.flow);
}
}  // namespace

ReferenceCurve similarity_reference_curve(const SimilaritySolution& solution) {
  ReferenceCurve c;
  c.provenance = {
      fmt::format("Self-similar wedge entry at constant speed, deadrise {} deg, computed in-house",
                  solution.deadrise_deg),
      "(integral-hodograph formulation, docs/similarity.md); gravity neglected.",
      "zeta = z/(V t), z up from the undisturbed surface, keel at zeta = -1; Cp = p/(0.5 rho V^2).",
      fmt::format("Cp_max = {:.5f} at zeta = {:.5f}; F/(rho V^3 t) = {:.5f}", solution.cp_max,
                  solution.zeta_max, solution.force_coefficient)};
  c.x_name = "zeta", c.y_name = "Cp";
  for (const auto& p : solution.face) c.x.push_back(p.zeta), c.y.push_back(p.cp);
  c.source_path = fmt::format("similarity solution, deadrise {} deg", solution.deadrise_deg);
  sort_by_abscissa(c);
  return c;
}

double force_coefficient_from_curve(const SimilaritySolution& solution) {
  const double c = std::cos(solution.flow.beta);
  double sum = 0.0;
  for (std::size_t k = 1; k < solution.face.size(); ++k) {
    const auto& a = solution.face[k - 1];
    const auto& b = solution.face[k];
    sum += 0.5 * (a.cp + b.cp) * (b.r - a.r) * c;
  }
  return sum;
}

}  // namespace slamsph::verification
