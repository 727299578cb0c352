#include "dynamics/rocket_transient.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "dynamics/integrators/pattern_ops.h"
#include "numerics/number_text.h"

namespace vmbeam::dyn {

namespace {

// 1/2 w' A w (the initial lateral shape's energy, for the divergence scale).
double quadratic(const SparseMatrix& A, const Eigen::VectorXd& w) { return 0.5 * quadratic_form(A, w); }

// The axial displacement of the bar elements at body coordinate x (linear in each element).
double displacement_at(const fem::Mesh& mesh, const Eigen::VectorXd& u, double x) {
  const auto& el = mesh.elements[mesh.locate(x)];
  const double s = (x - mesh.x[el.n0]) / (mesh.x[el.n1] - mesh.x[el.n0]);
  return (1.0 - s) * u[el.n0] + s * u[el.n1];
}

}  // namespace

double StepSchedule::at(double t) const {
  if (values.empty()) return dt;
  const auto it = std::upper_bound(times.begin(), times.end(), t * (1.0 + 1e-12));
  return values[it == times.begin() ? 0 : static_cast<std::size_t>(it - times.begin()) - 1];
}

TransientStats run_transient(AxialSystem& axial, LateralSystem& lateral, const Eigen::VectorXd& y0,
                             const TransientOptions& opt, const TransientObserver& observer) {
  if (!(opt.t_end > 0.0)) throw std::invalid_argument("transient: t_end must be positive");
  const bool explicit_scheme = opt.method == Method::central_difference;
  if (!explicit_scheme && !opt.step.given()) throw std::invalid_argument("transient: an implicit scheme needs dt > 0");

  auto ia = make_integrator(opt.method, axial, opt.parameters);
  auto il = make_integrator(opt.method, lateral, opt.parameters);
  const bool planar_flight = opt.flight == FlightModel::planar;
  // The planar model's rigid equations (docs/planar.md); the straight model never builds them.
  std::optional<PlanarFlight> flight;
  PlanarState planar;
  if (planar_flight) {
    flight.emplace(axial.matrices().body(), opt.gravity, opt.theta0_deg);
    planar.phidot = opt.theta_rate0;
    planar.Ydot = opt.lateral_velocity0;
    axial.set_rotation_rate(planar.phidot);
  }
  const Eigen::VectorXd ua0 = Eigen::VectorXd::Zero(axial.size());
  ia->initialize(0.0, ua0, ua0);
  lateral.couple(axial, ia->u());
  il->initialize(0.0, y0, Eigen::VectorXd::Zero(lateral.size()));

  RigidState rigid;
  auto rigid_accel = [&](const AxialSystem& a) {
    return rigid_acceleration(a.loads().thrust(), a.total_mass(), opt.gravity, opt.theta0);
  };
  rigid.Xddot = rigid_accel(axial);
  // The planar state's X is the straight model's X when phi stays 0 (docs/planar.md P.4).
  auto planar_to_rigid = [&] {
    rigid.X = planar.X;
    rigid.Xdot = planar.Xdot;
    rigid.Xddot = planar.Xddot;
  };
  if (planar_flight) {
    flight->accelerate(planar, flight->drive(0.0, axial.loads()));
    planar_to_rigid();
  }

  // Work vectors sized once: nothing below allocates inside a step.
  Eigen::VectorXd u_el(axial.size()), y_el(lateral.size());
  std::vector<double> P;
  P.reserve(axial.matrices().body().mesh().element_count());
  OutputClock clock(opt.t_end, opt.output_every, opt.shape_times);

  // Divergence scale: the work of the largest end force of the run over its static
  // elongation is of the order of the axial energy (the pressure may start at zero); an
  // initial lateral shape adds its own energy.
  const double L = axial.matrices().body().length();
  const double EA = axial.matrices().body().section(0).EA();
  const double F = axial.peak_end_force(opt.t_end).first;
  const double energy_scale = std::max(F * F * L / EA + quadratic(lateral.stiffness(), y0), 1e-300);

  TransientStats stats;
  stats.dt_min = std::numeric_limits<double>::infinity();
  // The rigid coordinates of the axial field: the integrators' frame has int m u_tt = 0
  // (the loads are relieved), not int m u = 0, so for a non-uniform burn its origin drifts
  // from the mean axes' by c(t) = (1/M) int m u dx (docs/moving_mass.md Sec. 3).
  Eigen::VectorXd c_u(axial.rigid().vectors.cols()), c_v(axial.rigid().vectors.cols());
  RigidState reported;
  Eigen::VectorXd c_w(lateral.rigid().vectors.cols());
  auto observe = [&](double t, long step, bool shape) {
    // The view hands out the elastic displacements; the elastic velocities enter only the
    // energy, whose kinetic part comes from the velocities and their rigid coordinates
    // without forming them (FieldSystem::elastic_kinetic_energy).
    axial.remove_rigid(ia->u(), u_el, c_u);
    lateral.remove_rigid(il->u(), y_el);
    const double kinetic = axial.elastic_kinetic_energy(ia->v(), c_v) + lateral.elastic_kinetic_energy(il->v(), c_w);
    axial.element_forces(ia->u(), P);
    TransientView view;
    view.t = t;
    view.step = step;
    view.shape = shape;
    reported.X = rigid.X + c_u[0];
    reported.Xdot = rigid.Xdot + c_v[0];
    reported.Xddot = rigid.Xddot;
    view.rigid = &reported;
    view.x_cm = mass_centre(axial.matrices().body(), t) - displacement_at(axial.matrices().body().mesh(), u_el, 0.0);
    view.loads = &axial.loads();
    view.mass_total = axial.total_mass();
    view.axial = &axial;
    view.lateral = &lateral;
    view.u = &u_el;
    view.y = &y_el;
    view.P = &P;
    view.u_case = &ia->u();
    view.y_case = &il->u();
    view.rigid_case = &rigid;
    view.planar = planar_flight ? &planar : nullptr;
    view.theta0 = planar_flight ? flight->theta0() : opt.theta0;
    view.energy = axial.strain_energy(ia->u(), P) + lateral.strain_energy(y_el) + kinetic;
    if (!std::isfinite(view.energy) || view.energy > opt.divergence_factor * energy_scale) {
      throw DivergenceError("the solution diverged at t = " + numerics::number_text(t) + " (energy " +
                            numerics::number_text(view.energy) + "); reduce solver.dt");
    }
    if (observer.output) observer.output(view);
  };
  observe(0.0, 0, clock.shape_at_start());

  double t = 0.0;
  long n = 0;
  while (clock.running(t)) {
    if (observer.stop_requested && observer.stop_requested()) {
      throw StopRequested("the transient stopped on request at t = " + numerics::number_text(t));
    }
    double dt = opt.step.at(t);
    if (explicit_scheme && !opt.step.given()) {
      dt = std::min(ia->stable_step(), il->stable_step());  // a given dt above it is refused by step()
    }
    dt = clock.clip(t, dt);
    double ta = t, tl = t;
    // Staggered (docs/planar.md P.12): the axial field's centrifugal load at t + dt uses the
    // rate predicted with the acceleration at t, an O(dt^2) error in a load of order phidot^2.
    if (planar_flight) axial.set_rotation_rate(planar.phidot + dt * planar.phiddot);
    ia->step(ta, dt);
    il->step(tl, dt);
    if (planar_flight) {
      try {
        flight->step(planar, flight->drive(ta, axial.loads()), dt);
      } catch (const PlanarIterationError& e) {
        throw DivergenceError(std::string(e.what()) + " at t = " + numerics::number_text(ta) + "; reduce solver.dt");
      }
      planar_to_rigid();
    } else {
      rigid = advance_rigid(rigid, rigid_accel(axial), dt);
    }
    t = ta;
    ++n;
    stats.dt_min = std::min(stats.dt_min, dt);
    stats.dt_max = std::max(stats.dt_max, dt);
    if (!ia->u().allFinite() || !il->u().allFinite()) {
      throw DivergenceError("the solution diverged (not a number) at t = " + numerics::number_text(t) +
                            "; reduce solver.dt");
    }
    const OutputClock::Mark mark = clock.after_step(t, dt, n);
    if (mark.observe) observe(t, n, mark.shape);
  }
  stats.steps = n;
  stats.axial_solver = ia->solver_stats();
  stats.lateral_solver = il->solver_stats();
  return stats;
}

}  // namespace vmbeam::dyn
