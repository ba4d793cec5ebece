#pragma once
// Closed-form and semi-analytic references for a two-dimensional wedge of deadrise beta entering
// calm water at constant vertical speed V (gravity and compressibility neglected).
//
// Conventions: t = 0 at first contact; z upward from the undisturbed free surface; the apex is at
// z = -V t; zeta = z/(V t) (apex at zeta = -1), the similarity variable of Zhao & Faltinsen (1993);
// x horizontal distance from the keel line; Cp = p / (0.5 rho V^2). On the face z = x tan(beta) - V t,
// so x = (1 + zeta) V t / tan(beta).
//
// Sources:
//   H. Wagner (1932), "Über Stoß- und Gleitvorgänge an der Oberfläche von Flüssigkeiten", ZAMM 12.
//   R. Zhao & O. Faltinsen (1993), "Water entry of two-dimensional bodies", J. Fluid Mech. 246,
//     593-612 (similarity solution; Wagner's outer and inner solutions for the wedge).
//   A. A. Korobkin (2004), J. Eng. Math. 48 (as cited by the project's reference notes), and
//     "Analytical models of water impact", Eur. J. Appl. Math. 15 (2004): the modified
//     Logvinovich model (MLM) pressure used below.
// The derivations are written out in wedge_theory.cpp.
//
// Angles are in radians (degrees() converts); every function checks 0 < beta < pi/2 and throws
// std::domain_error otherwise, so passing degrees by mistake (30 instead of 0.52) is caught.
namespace slamsph::verification {

constexpr double pi = 3.14159265358979323846;

constexpr double degrees(double deg) { return deg * pi / 180.0; }

// Wagner's wetted half-width c = pi V t / (2 tan beta) (the Wagner condition for a wedge).
double wagner_wetted_half_width(double beta, double V, double t);
// Position along the wetted face as a fraction of c: xi = x/c = 2 (1 + zeta)/pi, and back.
double xi_from_zeta(double zeta);
double zeta_from_xi(double xi);

// Wagner's outer solution Cp = (pi/tan beta)/sqrt(1 - xi^2) for |xi| < 1, +inf at |xi| = 1 and 0 on
// the dry face beyond (|xi| > 1). The _xi form takes xi (symmetric in xi); the zeta form throws
// std::domain_error for zeta < -1 (below the apex).
double wagner_cp_xi(double beta, double xi);
double wagner_cp(double beta, double zeta);
// Peak of Wagner's inner (jet-root) solution, Cp = (pi/(2 tan beta))^2 = (dc/dt)^2 / V^2.
double wagner_jet_root_peak(double beta);
// Vertical force F/(rho V^3 t) = pi^3/(4 tan^2 beta), closed form.
double wagner_force_coefficient(double beta);
// Vertical force per unit length F [N/m] from Wagner's outer pressure, integrated over the wetted
// faces in physical coordinates with GSL QAWS (weight (c - x)^(-1/2) carries the singularity).
double wagner_vertical_force(double beta, double rho, double V, double t);
// wagner_vertical_force / (rho V^3 t), by quadrature: the numerical check of the closed form.
double wagner_force_coefficient_quadrature(double beta);

// Modified Logvinovich model (Korobkin 2004):
//   Cp = (pi/tan beta)/sqrt(1 - xi^2) - 1 - cos^2(beta) xi^2/(1 - xi^2),
// set to zero where negative (and 0 for |xi| >= 1, where the formula tends to -infinity).
double mlm_cp_formula_xi(double beta, double xi);  // the formula itself (|xi| < 1), may be negative
double mlm_cp_xi(double beta, double xi);          // clipped at zero
double mlm_cp(double beta, double zeta);           // clipped; throws for zeta < -1

struct PressurePeak {
  double cp = 0.0, xi = 0.0, zeta = 0.0;
};
// Closed form: with u = 1/sqrt(1 - xi^2), Cp = A u - cos^2(beta) u^2 - sin^2(beta), A = pi/tan beta,
// is largest at u* = A/(2 cos^2 beta) = pi/sin(2 beta): Cp_max = pi^2/(4 sin^2 beta) - sin^2 beta
// (9.620 at 30 deg, 20.976 at 20 deg).
PressurePeak mlm_peak(double beta);
// The same maximum found numerically: coarse scan, then GSL's Brent minimiser on -Cp.
PressurePeak mlm_peak_numerical(double beta);
// Where the MLM formula changes sign near the jet root (the outer end of the positive-pressure
// region), and its inner end (0 unless beta > atan(pi), where the formula is negative at the keel).
double mlm_positive_region_end_xi(double beta);
double mlm_positive_region_start_xi(double beta);
// Vertical force per unit length F [N/m] from the clipped MLM pressure: F = 2 int_0^c p dx with
// p = 0.5 rho V^2 Cp(zeta(x)), by GSL adaptive quadrature in physical coordinates.
double mlm_vertical_force(double beta, double rho, double V, double t);
// mlm_vertical_force / (rho V^3 t), by quadrature.
double mlm_force_coefficient(double beta);
// The same coefficient from the antiderivative (pi/(2 tan beta)) [G(xi_end) - G(xi_start)],
// G(xi) = A asin(xi) - xi - cos^2(beta) (atanh(xi) - xi).
double mlm_force_coefficient_closed_form(double beta);

}  // namespace slamsph::verification
