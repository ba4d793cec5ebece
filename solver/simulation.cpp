#include "solver/simulation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <utility>

#include "solver/ordered_sum.hpp"
#include "solver/tank_geometry.hpp"

namespace slamsph {

namespace {
constexpr auto kFluid = static_cast<std::uint8_t>(Phase::Fluid);

SchemeConfig scheme_config(const Scene& s, const DerivedQuantities& d) {
  SchemeConfig c;
  c.kernel = s.scheme.kernel;
  c.h = d.smoothing_length;
  c.gradient_correction = s.scheme.gradient_correction;
  c.correct_pressure_gradient = s.scheme.correct_pressure_gradient;
  c.density_filter = s.scheme.density_filter_interval > 0;
  c.filter_free_surface = s.scheme.filter_free_surface;
  c.free_surface = s.scheme.free_surface_correction;
  c.free_surface_threshold = s.scheme.free_surface_threshold;
  c.shifting = s.scheme.shifting && s.scheme.shifting_form == ShiftingForm::Thesis;
  c.delta_plus_shifting = s.scheme.shifting && s.scheme.shifting_form == ShiftingForm::DeltaPlus;
  c.formulation = s.scheme.formulation;
  c.renormalised_diffusion = s.scheme.density_diffusion_form == DensityDiffusionForm::Antuono;
  c.viscosity = s.scheme.viscosity && s.fluid.viscosity > 0.0;
  c.viscous_penalty = s.scheme.viscous_penalty;
  c.fluid_viscosity = s.fluid.viscosity;
  c.solid_viscosity = s.scheme.solid_viscosity;
  c.extrapolated_wall_pressure = s.scheme.wall_pressure == WallPressure::Extrapolated;
  c.params.viscous_factor = 8.0 * s.fluid.viscosity;  // K = 2 (n + 2), n = 2
  c.params.gravity = s.gravity;
  c.params.shifting_coefficient = s.scheme.shifting_coefficient;
  c.params.density_diffusion = s.scheme.density_diffusion * c.h * d.sound_speed;
  c.params.sound_speed = d.sound_speed;
  c.params.riemann_limiter = s.scheme.riemann_limiter;
  c.params.riemann_balance_gravity = s.scheme.riemann_hydrostatic_balance ? s.gravity : 0.0;
  c.params.artificial_viscosity = s.scheme.artificial_viscosity * c.h * d.sound_speed * s.fluid.rho0;
  c.params.kernel_at_dx = with_kernel(c.kernel, c.h, [&](auto kernel) { return kernel.W(s.dx); });
  // delta+ shifting: -U (2h)^2 / h with U = c0 / 10 (Ma = 0.1, the WCSPH rule c0 = 10 U).
  c.params.delta_plus_shift = -0.1 * d.sound_speed * 4.0 * c.h;
  return c;
}

std::string where(const Particles& P, std::size_t i) {
  std::ostringstream o;
  o.precision(4);
  o << "particle " << P.id[i] << " at (" << P.x[i] << ", " << P.y[i] << ")";
  return o.str();
}
}  // namespace

std::string to_string(Failure f) {
  switch (f) {
    case Failure::None: return "none";
    case Failure::NotFinite: return "not_finite";
    case Failure::DensityOutOfBounds: return "density_out_of_bounds";
    case Failure::ParticleEscaped: return "particle_escaped";
    case Failure::TimeStepCollapse: return "time_step_collapse";
  }
  return "unknown";
}

namespace {
// The tank, and for a wedge scene the wedge above (or at) the surface where it starts.
Particles scene_particles(const Scene& scene, const DerivedQuantities& d,
                          const TaitEquationOfState& eos) {
  Particles P;
  build_tank(scene, eos, P);
  if (scene.wedge) {
    const WedgeOutline outline = wedge_outline(scene.wedge->geometry);
    const BodyState start = PrescribedMotion(scene, lattice_surface(scene)).at(-d.contact_delay);
    for (const Point2& b : wedge_particles(outline, scene.dx, scene.wedge->geometry.layers))
      P.add_body(start.x + b.x, start.y + b.y, b.x, b.y, scene.fluid.rho0);
  }
  return P;
}

TaitEquationOfState equation_of_state(const Scene& s, const DerivedQuantities& d) {
  return TaitEquationOfState(s.fluid.rho0, d.sound_speed, s.fluid.gamma);
}
}  // namespace

Simulation::Simulation(const Scene& scene) : Simulation(scene, std::nullopt, tank_domain(scene)) {}

Simulation::Simulation(const Scene& scene, Particles initial, const Box& domain)
    : Simulation(scene, std::optional<Particles>(std::move(initial)), domain) {}

// The derived numbers and the equation of state once, and the scene's own particles built with
// that equation of state unless a prepared set is given.
Simulation::Simulation(const Scene& scene, std::optional<Particles> initial, const Box& domain)
    : scene_(scene),
      derived_(resolve(scene)),
      h_(derived_.smoothing_length),
      eos_(equation_of_state(scene, derived_)),
      scheme_(scheme_config(scene, derived_), eos_),
      P_(initial ? std::move(*initial) : scene_particles(scene_, derived_, eos_)),
      domain_(domain),
      time_(-derived_.contact_delay),
      surface_(lattice_surface(scene)) {
  if (scene_.wedge) {
    body_.emplace(scene_, P_, surface_, time_);
    body_->place(P_);
  }
  if (derived_.absorbing_layer_rate > 0.0)
    layer_.emplace(scene_.tank.absorbing_layer_width, derived_.absorbing_layer_rate,
                   scene_.tank.width, eos_, scene_.gravity, surface_);
  P_.allocate_scratch(scheme_.fields());
  grid_ = CellGrid(domain_, scheme_.list_radius());
  corrections_.free_surface_epsilon =
      scene_.scheme.free_surface_correction ? scene_.scheme.free_surface_epsilon : 0.0;
  corrections_.shifting = scene_.scheme.shifting;
  // The delta+ shift moves the particles once per step, after it (Sun et al. 2017): in the
  // corrector only. The thesis's (3.41) enters both stages, as section 3.7 writes it.
  corrections_.shift_in_predictor = scene_.scheme.shifting_form == ShiftingForm::Thesis;
  // Only the delta+ shift has a speed U to follow (the thesis's (3.41) is sized by |delta u|).
  shift_follows_flow_ = scene_.scheme.shifting && scene_.scheme.shifting_follows_flow &&
                        scene_.scheme.shifting_form == ShiftingForm::DeltaPlus;
  // Rates at t = 0, so that the first step and its dt see the initial state.
  rates(Stage::Build, false);
  initial_dt_ = stable_dt();
}

void Simulation::rates(Stage stage, bool filter_now) {
  keep_neighbours(stage);
  // The wall pressure's inertial term takes the body's acceleration: prescribed, or from the
  // latest load (at the half step before a step's start, at t^n within it) and gravity.
  const Point2 a = body_ ? body_->acceleration() : Point2{0.0, 0.0};
  // The delta+ shift is applied by the corrector only, which integrates the half-step rates.
  scheme_.evaluate(P_, list_, filter_now, a.x, a.y, stage == Stage::HalfStep);
  // The layers' relaxation joins the rates, so that both stages of the step integrate it
  // (solver/terms/absorbing_layer.hpp says why there and not after the corrector).
  if (layer_) layer_->add_relaxation(P_);
  // The load: at t^n only where it drives the motion; at the half step always (the run records it).
  if (body_ && (stage != Stage::StepStart || body_->free()))
    body_->set_load(scheme_.body_load(P_, list_, body_->state.x, body_->state.y));
  rates_current_ = true;
  pressure_fresh_ = false;
}

void Simulation::keep_neighbours(Stage stage) {
  // The lists reach a skin beyond the support: while no particle has moved half of it since they
  // were built, no pair can have come within the support unseen, and they are kept (Verlet).
  const double half_skin = 0.5 * Scheme::kSkinOverH * h_;
  switch (stage) {
    case Stage::Build:
      update_neighbours();
      return;
    case Stage::StepStart: {
      // Rebuilt one step early (the last step's growth ahead), so that the half step seldom
      // needs it.
      const double d = displacement_since_build();
      const double growth = d - displacement_at_step_start_;
      if (d + growth > half_skin) {
        update_neighbours();
        displacement_at_step_start_ = 0.0;
      } else {
        displacement_at_step_start_ = d;
      }
      return;
    }
    case Stage::HalfStep:
      // Two particles that each moved less than half the skin since the build cannot have come
      // within the support unseen; otherwise the half-step evaluation gets lists of its own.
      if (displacement_since_build() > half_skin) {
        update_neighbours(true);
        displacement_at_step_start_ = 0.0;
        ++mid_step_rebuilds_;
      }
      return;
  }
}

void Simulation::fresh_pressure() const {
  if (pressure_fresh_) return;
  scheme_.pressure(P_);
  pressure_fresh_ = true;
}

std::vector<ProbeReading> Simulation::sensor_readings() const {
  std::vector<ProbeReading> out;
  if (!body_) return out;
  fresh_pressure();
  const Point2 keel = body_->keel();
  const double cs = std::cos(body_->state.theta), sn = std::sin(body_->state.theta);
  // The right face's normal into the water, (sin b, -cos b) in the wedge frame, turned with the
  // body; dp/dn = rho0 (g - a) . n with the body's latest acceleration (the centroid's, as the wall
  // pressure takes it: the rotational terms are left out).
  const double b = body_->outline.deadrise;
  WallCondition wall;
  wall.nx = cs * std::sin(b) + sn * std::cos(b);
  wall.ny = sn * std::sin(b) - cs * std::cos(b);
  wall.offset = scene_.wedge->sensors.offset * scene_.dx;
  const Point2 a = body_->acceleration();
  wall.normal_slope = scene_.fluid.rho0 * (-a.x * wall.nx + (scene_.gravity - a.y) * wall.ny);
  for (const FaceSensor& s : body_->sensors)
    out.push_back(probe(keel.x + cs * s.position.x - sn * s.position.y,
                        keel.y + sn * s.position.x + cs * s.position.y, scene_.wedge->sensors.reading,
                        &wall));
  return out;
}

void Simulation::update_neighbours(bool mid_step) {
  grid_.sort(P_, mid_step);
  list_.build(P_, grid_, scheme_.list_radius());
  x_built_ = P_.x;
  y_built_ = P_.y;
  ++list_builds_;
}

double Simulation::displacement_since_build() const {
  double d2 = 0.0;
  const auto n = static_cast<std::int64_t>(P_.size());
#pragma omp parallel for reduction(max : d2) schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    const double dx = P_.x[i] - x_built_[i], dy = P_.y[i] - y_built_[i];
    d2 = std::max(d2, dx * dx + dy * dy);
  }
  return std::sqrt(d2);
}

// The largest |u| as std::hypot gives it, with hypot evaluated only near the maximum (hypot over
// every particle was 5 % of a thesis step): the squared sums order the speeds to within a few
// ulps, so every particle whose hypot can be the largest has u^2 within 1e-12 of the largest u^2.
double Simulation::largest_fluid_speed() const {
  const auto n = static_cast<std::int64_t>(P_.size());
  double u2max = 0.0;
#pragma omp parallel for reduction(max : u2max) schedule(static)
  for (std::int64_t i = 0; i < n; ++i)
    if (P_.phase[i] == kFluid) u2max = std::max(u2max, P_.vx[i] * P_.vx[i] + P_.vy[i] * P_.vy[i]);
  const double near = u2max * (1.0 - 1e-12);
  double umax = 0.0;
#pragma omp parallel for reduction(max : umax) schedule(static)
  for (std::int64_t i = 0; i < n; ++i)
    if (P_.phase[i] == kFluid && P_.vx[i] * P_.vx[i] + P_.vy[i] * P_.vy[i] >= near)
      umax = std::max(umax, std::hypot(P_.vx[i], P_.vy[i]));
  return umax;
}

double Simulation::stable_dt() const { return stable_dt(largest_fluid_speed()); }

double Simulation::stable_dt(double umax) const {
  const auto n = static_cast<std::int64_t>(P_.size());
  double nu = scene_.scheme.viscosity ? scene_.fluid.viscosity : 0.0;
  if (!P_.nu.empty()) {  // viscous penalty: the largest viscosity a fluid particle has
#pragma omp parallel for reduction(max : nu) schedule(static)
    for (std::int64_t i = 0; i < n; ++i)
      if (P_.phase[i] == kFluid) nu = std::max(nu, P_.nu[i]);
  }
  return stable_step(scene_, derived_, umax, nu).dt;
}

// Section 3.7: the rates at t^n, the step dt from them, the predictor to the half step, the rates
// there, the corrector to t^{n+1}.
Health Simulation::step() {
  const bool filter_now = scene_.scheme.density_filter_interval > 0 &&
                          (steps_ + 1) % scene_.scheme.density_filter_interval == 0;
  // The constructor's rates on the first step; the corrector leaves the particles at t^{n+1}
  // without rates.
  if (!rates_current_) rates(Stage::StepStart, filter_now);
  const double umax = largest_fluid_speed();
  const double dt = stable_dt(umax);
  // The delta+ shift that follows the flow: U = min(umax, c0/10) where the stored rates hold c0/10.
  if (shift_follows_flow_)
    corrections_.shift_scale = std::min(1.0, umax / (0.1 * derived_.sound_speed));
  predict(dt);
  rates(Stage::HalfStep, filter_now);
  correct(dt);
  last_dt_ = dt;
  ++steps_;
  return check_health(dt);
}

void Simulation::predict(double dt) {
  store_step_start(P_);
  predictor_half_step(P_, dt, corrections_);
  if (!body_) return;
  body_->predict(time_, dt);
  body_->place(P_);
}

void Simulation::correct(double dt) {
  corrector_full_step(P_, dt, corrections_);
  if (body_) {
    body_->correct(time_, dt);
    body_->place(P_);
  }
  time_ += dt;
  rates_current_ = false;
  pressure_fresh_ = false;
}

Diagnostics Simulation::diagnostics() const {
  Diagnostics d;
  double dev = 0.0, umax = 0.0;
  std::size_t surface = 0;
  int bad = 0;
  const auto n = static_cast<std::int64_t>(P_.size());
  const double rho0 = scene_.fluid.rho0;
  const bool has_fs = !P_.free_surface.empty();
  auto finite = [&](std::int64_t i) {
    return std::isfinite(P_.x[i]) && std::isfinite(P_.y[i]) && std::isfinite(P_.vx[i]) &&
           std::isfinite(P_.vy[i]) && std::isfinite(P_.rho[i]);
  };
#pragma omp parallel for reduction(+ : surface, bad) reduction(max : dev, umax) schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    if (!finite(i)) {
      ++bad;
      continue;
    }
    dev = std::max(dev, std::abs(P_.rho[i] / rho0 - 1.0));
    if (P_.phase[i] != kFluid) continue;
    umax = std::max(umax, std::sqrt(P_.vx[i] * P_.vx[i] + P_.vy[i] * P_.vy[i]));
    if (has_fs) surface += P_.free_surface[i];
  }
  // The energy and the mass in fixed blocks (solver/ordered_sum.hpp): the same at any thread count.
  const auto sums = ordered_sum<2>(n, [&](std::int64_t i, std::array<double, 2>& acc) {
    if (!finite(i) || P_.phase[i] != kFluid) return;
    const double m = P_.rho[i] * P_.volume[i];
    acc[0] += 0.5 * m * (P_.vx[i] * P_.vx[i] + P_.vy[i] * P_.vy[i]);
    acc[1] += m;
  });
  const double ke = sums[0], mass = sums[1];
  d.kinetic_energy = ke;
  d.fluid_mass = mass;
  d.max_density_deviation = dev;
  d.max_speed = umax;
  d.free_surface_particles = surface;
  d.finite = bad == 0;
  return d;
}

Health Simulation::check_health(double dt) const {
  Health h;
  auto fail = [&](Failure f, const std::string& what) {
    std::ostringstream o;
    o << to_string(f) << ": " << what << " at t = " << time_ << " s, step " << steps_;
    h.failure = f;
    h.diagnosis = o.str();
  };
  const double rho0 = scene_.fluid.rho0, limit = scene_.health.max_density_deviation;
  for (std::size_t i = 0; i < P_.size(); ++i) {
    if (!(std::isfinite(P_.x[i]) && std::isfinite(P_.y[i]) && std::isfinite(P_.vx[i]) &&
          std::isfinite(P_.vy[i]) && std::isfinite(P_.rho[i]))) {
      fail(Failure::NotFinite, "NaN or Inf in the state of particle " + std::to_string(P_.id[i]));
      return h;
    }
  }
  for (std::size_t i = 0; i < P_.size(); ++i) {
    const double dev = std::abs(P_.rho[i] / rho0 - 1.0);
    if (dev > limit) {
      std::ostringstream o;
      o << "|rho/rho0 - 1| = " << dev << " > " << limit << " on " << where(P_, i);
      fail(Failure::DensityOutOfBounds, o.str());
      return h;
    }
  }
  for (std::size_t i = 0; i < P_.size(); ++i) {
    if (P_.phase[i] == kFluid && !domain_.contains(P_.x[i], P_.y[i])) {
      fail(Failure::ParticleEscaped, where(P_, i) + " left the domain");
      return h;
    }
  }
  if (dt < scene_.health.dt_floor_fraction * initial_dt_) {
    std::ostringstream o;
    o << "dt = " << dt << " s fell below " << scene_.health.dt_floor_fraction
      << " of the initial " << initial_dt_ << " s";
    fail(Failure::TimeStepCollapse, o.str());
  }
  return h;
}

ProbeReading Simulation::probe(double x, double y, SensorReading reading,
                               const WallCondition* wall) const {
  fresh_pressure();
  // The fluid in reach of the point, in cell order: offsets d_j = x_j - x, weights W V_j.
  Support support;
  IndexRange ranges[3];
  const int nr = grid_.neighbour_ranges_at(x, y, ranges);
  with_kernel(scene_.scheme.kernel, h_, [&](auto kernel) {
    for (int k = 0; k < nr; ++k)
      for (std::uint32_t j = ranges[k].begin; j < ranges[k].end; ++j) {
        if (P_.phase[j] != kFluid) continue;
        const double dx = P_.x[j] - x, dy = P_.y[j] - y;
        const double r = std::hypot(dx, dy);
        if (r >= kernel.support) continue;
        support.push_back({dx, dy, P_.p[j], kernel.W(r) * P_.volume[j]});
      }
    return 0;
  });
  return read_pressure(support, h_, reading, wall);
}

std::uint64_t Simulation::count_pairs() const {
  const double s2 = scheme_.support() * scheme_.support();
  std::uint64_t pairs = 0;
  const auto n = static_cast<std::int64_t>(P_.size());
#pragma omp parallel for reduction(+ : pairs) schedule(static)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::uint32_t>(ii);
    for (const std::uint32_t* it = list_.begin(i); it != list_.end(i); ++it) {
      const double dx = P_.x[i] - P_.x[*it], dy = P_.y[i] - P_.y[*it];
      pairs += dx * dx + dy * dy < s2 ? 1u : 0u;
    }
  }
  return pairs;
}

}  // namespace slamsph
