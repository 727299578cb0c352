#include "apps/transient_setup.h"

#include <cmath>
#include <numbers>

#include "apps/deck_limits.h"
#include "apps/deck_reader.h"
#include "apps/input_error.h"
#include "apps/model_builder.h"
#include "fem/modal_analysis.h"

namespace vmbeam::app {

namespace {

dyn::TransientOptions transient_options(const Deck& d) {
  dyn::TransientOptions o;
  o.method = d.solver.method;
  o.parameters = integrator_parameters(d.solver);
  o.step = step_schedule(d);
  o.t_end = d.solver.t_end;
  o.output_every = d.output.every;
  o.shape_times = d.output.shape_times;
  o.gravity = d.flight.gravity;
  o.theta0 = d.flight.theta0_deg * std::numbers::pi / 180.0;
  o.flight = d.model.flight;
  o.theta0_deg = d.flight.theta0_deg;
  o.theta_rate0 = d.flight.theta_rate0;
  o.lateral_velocity0 = d.flight.lateral_velocity0;
  o.lateral = lateral_force_model(d);
  o.mass_rate_term = d.model.mass_rate_term;
  return o;
}

void validate_run_keys(const Deck& d) {
  if (!(d.solver.t_end > 0.0)) throw InputError("solver.t_end", format_value(d.solver.t_end), "must be positive for a transient");
  d.check_mass_positive_until(d.solver.t_end, "solver.t_end");
  if (d.solver.method != dyn::Method::central_difference && !step_schedule(d).given()) {
    throw InputError("solver.dt", format_value(d.solver.dt),
                     "must be positive for the implicit method \"" + std::string(option_name(d.solver.method)) + "\"");
  }
  if (d.solver.dt > d.solver.t_end) {
    throw InputError("solver.dt", format_value(d.solver.dt), "larger than solver.t_end = " + format_value(d.solver.t_end));
  }
  check_transient_work(d);
  if (d.initial.lateral_mode > 0 && d.initial.lateral_amplitude == 0.0) {
    throw InputError("initial.lateral_amplitude", "0", "needed with initial.lateral_mode");
  }
}

}  // namespace

dyn::StepSchedule step_schedule(const Deck& d) {
  return {d.solver.dt, d.solver.dt_times, d.solver.dt_values};
}

Eigen::VectorXd initial_lateral_shape(const dyn::LateralSystem& lateral, int mode, double amplitude) {
  Eigen::VectorXd y = Eigen::VectorXd::Zero(lateral.size());
  if (mode <= 0) return y;
  fem::ModalOptions mo;
  mo.count = mode;
  // The shape is taken from the field's own discretization at t = 0 (fill_mass uses
  // scratch space, so a fresh set of matrices is built rather than touching the system's).
  const auto& sm = lateral.matrices();
  fem::StructuralMatrices copy(sm.body(), fem::Field::lateral, sm.mass_scheme(), sm.quadrature_points());
  fem::SparseMatrix M = copy.assembler().zero_matrix();
  copy.fill_mass(0.0, M);
  fem::ModalResult r;
  try {
    r = fem::solve_modes(copy, M, 0.0, {}, mo);
  } catch (const fem::ModalAccuracyError& e) {
    // The mesh sets the accuracy: name its key (the [body] form's when there is one segment).
    const fem::Body& body = sm.body();
    int n = 0;
    for (const auto& el : body.mesh().elements) n += el.segment == e.segment() ? 1 : 0;
    const std::string key =
        body.segment_count() == 1 ? "mesh.elements" : "segment." + std::to_string(e.segment()) + ".elements";
    throw InputError(key, std::to_string(n), "initial.lateral_mode: " + std::string(e.what()));
  }
  if (static_cast<int>(r.flexible.size()) < mode) {
    throw InputError("initial.lateral_mode", std::to_string(mode), "the mesh has fewer bending modes");
  }
  // solve_modes fixes the sign (y(+L/2) > 0), so the shape does not flip with the mesh.
  y = r.flexible[mode - 1].shape;
  double ymax = 0.0;
  for (Eigen::Index i = 0; i < y.size(); i += 2) ymax = std::max(ymax, std::abs(y[i]));
  return y * (amplitude / ymax);
}

TransientSetup::TransientSetup(const Deck& deck)
    : deck_(deck),
      // The run keys are checked before anything is built, so a bad deck fails fast.
      body_((validate_run_keys(deck), build_body(deck))),
      loads_(body_, flow_model(deck)),
      line_mass_(std::make_shared<fem::LineMassSampler>(body_, deck.mesh.quadrature_points)),
      axial_(body_, mass_scheme(deck), deck.mesh.quadrature_points, loads_, deck.model.mass_rate_term, line_mass_),
      lateral_(body_, mass_scheme(deck), deck.mesh.quadrature_points, loads_,
               lateral_force_model(deck),
               deck.model.mass_rate_term, line_mass_),
      options_(transient_options(deck)),
      y0_(initial_lateral_shape(lateral_, deck.initial.lateral_mode, deck.initial.lateral_amplitude)) {}

dyn::TransientStats TransientSetup::run(const dyn::TransientObserver& observer) {
  try {
    return dyn::run_transient(axial_, lateral_, y0_, options_, observer);
  } catch (const dyn::StabilityLimitError& e) {
    throw InputError("solver.dt", format_value(deck_.solver.dt), e.what());
  } catch (const numerics::ParameterError& e) {
    // The deck was validated against the same library checks; what remains are the
    // integrators' parameters, named as the deck's [solver] keys.
    throw input_error(e, {{"chamber_pressure", "flow.chamber_pressure"}, {"pipe_flow", "model.pipe_flow"}}, "solver");
  }
}

double TransientSetup::static_elongation() const {
  // At the time of the run's largest end force: the level a step response oscillates about
  // (for a constant pressure, t = 0; with an ignition ramp, once the pressure is up).
  const double t_peak = axial_.peak_end_force(options_.t_end).second;
  return fem::static_elongation(body_, t_peak, loads_.at(t_peak).ends, deck_.mesh.quadrature_points);
}

nlohmann::json TransientSetup::summary(const dyn::TransientStats& s) const {
  nlohmann::json j;
  j["deck"] = deck_.path;
  j["method"] = options_.method;
  j["dt"] = options_.step.dt;
  j["dt_min"] = s.dt_min;
  j["dt_max"] = s.dt_max;
  j["t_end"] = options_.t_end;
  j["steps"] = s.steps;
  j["elements"] = body_.mesh().element_count();
  j["mass"] = deck_.mesh.mass;
  j["axial_force_model"] = deck_.model.axial_force;
  j["pressure_tension"] = deck_.model.pressure_tension;
  j["static_elongation"] = static_elongation();
  j["flight"] = std::string(option_name(deck_.model.flight));
  auto solver = [](const dyn::SolverStats& st) {
    return nlohmann::json{{"backend", std::string(dyn::backend_name(st.backend))},
                          {"solves", st.solves}, {"factorizations", st.factorizations},
                          {"pcg_solves", st.pcg_solves}, {"pcg_iterations", st.pcg_iterations},
                          {"newton_iterations", st.newton_iterations}};
  };
  j["axial_solver"] = solver(s.axial_solver);
  j["lateral_solver"] = solver(s.lateral_solver);
  return j;
}

}  // namespace vmbeam::app
