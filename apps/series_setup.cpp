#include "apps/series_setup.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "apps/deck_limits.h"
#include "apps/deck_reader.h"
#include "apps/input_error.h"
#include "apps/model_builder.h"
#include "apps/transient_setup.h"
#include "dynamics/rigid_flight.h"
#include "dynamics/series/quasi_static.h"
#include "fem/grain.h"
#include "fem/port_grain.h"
#include "fem/table_grain.h"
#include "fluid/pressure_history.h"

namespace vmbeam::app {

namespace {

// The key of segment k's section: "body" in the [body] form, "segment.k" otherwise.
std::string section_key(const Deck& deck, std::size_t k) {
  return deck.short_form ? std::string("body") : "segment." + std::to_string(k);
}

// Constant end forces from t = 0: a constant chamber pressure without ramps.
bool constant_loads(const Deck& deck) {
  return deck.flow.pressure_form == "constant" &&
         dynamic_cast<const fluid::ConstantPressure*>(deck.flow.model.pressure.get()) != nullptr;
}

// The paper's linear burn m0 (1 - beta t) of (5.15) on one segment, and, with a case mass,
// an end before burnout (where the closed form's mass law stops holding).
bool paper_body(const Deck& deck, const fem::Body& body) {
  if (deck.segments.size() != 1 || deck.flow.mass_flow) return false;
  if (dynamic_cast<const fem::UniformGrain*>(&body.segment_grain(0)) == nullptr) return false;
  const SegmentSpec& s = deck.segments[0];
  const bool burns_out = s.case_mass > 0.0 && s.grain.burn_rate > 0.0 &&
                         deck.solver.t_end >= s.grain.propellant_mass / s.grain.burn_rate;
  return !burns_out;
}

}  // namespace

std::vector<double> galerkin_breakpoints(const Deck& deck, const fem::Body& body) {
  // Segment junctions and the breakpoints at t = 0 (a table's x entries, a port grain's
  // stations): fixed panel ends. Breakpoints that move are galerkin_breakpoints_at's.
  std::vector<double> all;
  for (std::size_t k = 0; k < deck.segments.size(); ++k) {
    const SegmentSpec& s = deck.segments[k];
    if (k > 0) all.push_back(s.x_aft);
    fem::for_each_smooth_piece(body.segment_grain(static_cast<int>(k)), s.x_aft, s.x_fwd, 0.0, [&](double, double e) {
      if (e < s.x_fwd) all.push_back(e);
    });
  }
  return all;
}

std::function<void(double, std::vector<double>&)> galerkin_breakpoints_at(const Deck& deck, const fem::Body& body) {
  struct Piece {
    const fem::Grain* grain;
    double a, b;
  };
  std::vector<Piece> pieces;
  for (std::size_t k = 0; k < deck.segments.size(); ++k) {
    pieces.push_back({&body.segment_grain(static_cast<int>(k)), deck.segments[k].x_aft, deck.segments[k].x_fwd});
  }
  // fem::for_each_smooth_piece at t: every point inside a segment where its grain's m_prop
  // or rate is not smooth (the front, the point burning out, a port's faces and wall
  // crossings, and the fixed ones again, which the series finds on panel ends).
  return [pieces](double t, std::vector<double>& out) {
    for (const Piece& p : pieces) {
      fem::for_each_smooth_piece(*p.grain, p.a, p.b, t, [&](double, double e) {
        if (e < p.b) out.push_back(e);
      });
    }
  };
}

std::vector<double> galerkin_events(const Deck& deck, const fem::Body& body) {
  std::vector<double> ev;
  const double t_end = deck.solver.t_end;
  auto add = [&](double t) {
    if (std::isfinite(t) && t > 0.0 && t <= t_end) ev.push_back(t);
  };
  for (std::size_t k = 0; k < deck.segments.size(); ++k) {
    const fem::Grain& g = body.segment_grain(static_cast<int>(k));
    // m_prop(x, .) has a kink in t where it reaches zero: at the first and the last point's
    // burnout (a tapered grain's two burnout times, an end-burner's burnout, the uniform
    // burn's with a case mass).
    add(g.burnout_time());
    add(g.depletion_time());
    if (const auto* table = dynamic_cast<const fem::TableGrain*>(&g)) {
      for (double t : table->t()) add(t);  // the rate is constant between rows (G1.2)
    }
    if (const auto* port = dynamic_cast<const fem::PortGrain*>(&g)) {
      // The radii are C^1 Hermite cubics between the burn's rows (second derivatives jump
      // there), and the equilibrium pressure is linear between them (docs/grains.md Sec. 4.6).
      add(port->web_burnout_time());
      const double dt = port->history().dt;
      if (dt > 0.0) {
        for (long i = 1; static_cast<double>(i) * dt <= t_end; ++i) add(static_cast<double>(i) * dt);
      }
    }
  }
  std::sort(ev.begin(), ev.end());
  ev.erase(std::unique(ev.begin(), ev.end()), ev.end());
  return ev;
}

series::GalerkinProblem galerkin_problem(const Deck& deck, const fem::Body& body) {
  const SegmentSpec& s0 = deck.segments.front();
  series::GalerkinProblem p;
  p.L = deck.length();
  p.EA = s0.E * s0.area;
  p.EI = s0.E * s0.I;
  const fem::Body* b = &body;
  p.mass = [b](double x, double t) { return b->line_mass(b->mesh().locate(x), x, t); };
  p.breakpoints = galerkin_breakpoints(deck, body);
  p.breakpoints_at = galerkin_breakpoints_at(deck, body);
  p.events = galerkin_events(deck, body);
  const fluid::FlowModel flow = deck.flow.model;
  p.ends = [flow](double t) { return flow.end_forces(t, 0.0); };  // no gimbal: no jet term
  p.gravity_axial = deck.flight.gravity * std::sin(deck.flight.theta0_deg * std::numbers::pi / 180.0);
  p.n_axial = deck.series.terms;
  p.n_lateral = deck.series.lateral_terms;
  p.rtol = kGalerkinTolerance;
  p.t_end = deck.solver.t_end;
  return p;
}

SeriesKind series_kind(const Deck& deck) {
  if (!deck.point_masses.empty()) {
    throw InputError("point_mass", "", "the series solutions (paper Sec. V and its Galerkin extension) have no point masses");
  }
  if (deck.flow.model.gimbal_active()) {
    throw InputError("flow.gimbal_angle", format_value(deck.flow.model.gimbal.angle),
                     "the series solution has no gimbal force (neither a constant angle nor a schedule)");
  }
  if (deck.model.flight == dyn::FlightModel::planar) {
    throw InputError("model.flight", "\"planar\"", "the series solution flies a straight path");
  }
  if (deck.model.end_loads == EndLoads::follower) {
    throw InputError("model.end_loads", "\"follower\"", "the series solution has the paper's axis-fixed end loads");
  }
  if (deck.flow.model.distributed.coriolis) {
    throw InputError(deck.model.gas_coriolis ? "model.gas_coriolis" : "model.pipe_flow", "true",
                     "the series solution leaves out the gas's Coriolis term (docs/flow_terms.md)");
  }
  if (deck.model.pressure_tension != PressureTension::wall || deck.model.axial_force != AxialForceModel::dynamic ||
      deck.model.mass_rate_term) {
    throw InputError("model", "", "the series solution is the paper's model: model.pressure_tension = \"wall\", "
                                  "model.axial_force = \"dynamic\", model.mass_rate_term = false");
  }
  // The Galerkin basis is the free-free modes of one uniform case: the sections may not differ.
  const SegmentSpec& s0 = deck.segments.front();
  for (std::size_t k = 1; k < deck.segments.size(); ++k) {
    const SegmentSpec& s = deck.segments[k];
    const std::pair<const char*, std::pair<double, double>> fields[] = {
        {"E", {s.E, s0.E}}, {"area", {s.area, s0.area}}, {"I", {s.I, s0.I}}, {"case_mass", {s.case_mass, s0.case_mass}}};
    for (const auto& [name, v] : fields) {
      if (v.first != v.second) {
        throw InputError(section_key(deck, k) + "." + name, format_value(v.first),
                         "the series solution needs one uniform case section: it differs from " +
                             section_key(deck, 0) + "." + name + " = " + format_value(v.second) +
                             " (only the grains may differ between segments)");
      }
    }
  }
  return paper_body(deck, build_body(deck)) && constant_loads(deck) ? SeriesKind::closed_form : SeriesKind::galerkin;
}

series::SeriesProblem series_problem(const Deck& deck) {
  if (series_kind(deck) != SeriesKind::closed_form) {
    throw InputError("segment", std::to_string(deck.segments.size()) + " segments",
                     "the closed-form series (paper Sec. V) needs the paper's body: one uniform [body] with a "
                     "uniform burn and a constant chamber pressure");
  }
  const SegmentSpec& s = deck.segments[0];
  series::SeriesProblem p;
  p.L = s.length;
  p.EA = s.E * s.area;
  p.EI = s.E * s.I;
  p.m0 = s.case_mass + s.grain.propellant_mass;
  // m(t) = m0 (1 - beta t) holds until burnout (5.15); run and series end before it.
  p.beta = s.grain.burn_rate / p.m0;
  const fem::EndForces ends = end_forces(deck, 0.0);
  p.F_f = ends.forward;
  p.F_a = ends.nozzle;
  p.n_axial = deck.series.terms;
  p.n_lateral = deck.series.lateral_terms;
  p.form = deck.series.form;
  return p;
}

std::vector<OutputTime> output_times(const Deck& deck) {
  const dyn::StepSchedule schedule = step_schedule(deck);
  const double t_end = deck.solver.t_end;
  if (!schedule.given()) throw InputError("solver.dt", format_value(deck.solver.dt), "the series is written at the steps of solver.dt: give it");
  if (!(t_end > 0.0)) throw InputError("solver.t_end", format_value(t_end), "must be positive");
  check_transient_work(deck);
  dyn::OutputClock clock(t_end, deck.output.every, deck.output.shape_times);
  std::vector<OutputTime> out;
  out.push_back({0.0, clock.shape_at_start()});
  // The same step sequence as run_transient, so run and series rows line up.
  double t = 0.0;
  long n = 0;
  while (clock.running(t)) {
    const double h = clock.clip(t, schedule.at(t));
    t += h;
    ++n;
    const auto mark = clock.after_step(t, h, n);
    if (mark.observe) out.push_back({t, mark.shape});
  }
  return out;
}

SeriesRun::SeriesRun(const Deck& deck) : deck_(deck), kind_(series_kind(deck)) {
  deck.check_mass_positive_until(deck.solver.t_end, "solver.t_end");
  if (kind_ == SeriesKind::closed_form) {
    problem_ = series_problem(deck);
    const series::SeriesProblem& p = *problem_;
    series::InitialFields ic;
    if (deck.initial.lateral_mode > 0) {
      // The FE run starts from its own discrete bending mode; here the exact free-free mode,
      // scaled the same way (largest deflection = amplitude).
      const int k = deck.initial.lateral_mode;
      const series::FreeFreeBeamModes modes(p.L, p.EI, p.m0, k);
      double peak = 0.0;
      for (int i = 0; i <= 2000; ++i) peak = std::max(peak, std::abs(modes.psi(k, -p.L / 2 + p.L * i / 2000.0)));
      const double scale = deck.initial.lateral_amplitude / peak;
      ic.y0 = [modes, k, scale](double x) { return scale * modes.psi(k, x); };
      if (p.n_lateral < k) {
        throw InputError("series.lateral_terms", std::to_string(p.n_lateral),
                         "fewer than initial.lateral_mode = " + std::to_string(k));
      }
    }
    try {
      solution_ = std::make_unique<series::SeriesSolution>(p, ic, deck.solver.t_end);
    } catch (const numerics::ParameterError& e) {
      // The series' own names of the deck's quantities (SeriesProblem, series_problem above).
      throw input_error(e, {{"L", "body.length"},
                            {"EA", "body.E"},
                            {"EI", "body.I"},
                            {"m0", "grain.m0"},
                            {"beta", "grain.burn_rate"},
                            {"F_f", "flow.chamber_pressure"},
                            {"F_a", "flow.chamber_pressure"},
                            {"n_axial", "series.terms"},
                            {"n_lateral", "series.lateral_terms"},
                            {"t_end", "solver.t_end"}},
                        "series");
    }
    static_elongation_ = series::quasi_static_elongation(p);
    return;
  }

  // The Galerkin series: the grains of the element model's body on the uniform case.
  if (deck.series.form != series::AxialForm::exact) {
    throw InputError("series.form", "", "selects a closed form of the paper's uniform body; the Galerkin series "
                                        "of this deck integrates its modal equations and takes only \"exact\"");
  }
  if (deck.series.terms > kGalerkinMaxTerms) {
    throw InputError("series.terms", std::to_string(deck.series.terms),
                     "the Galerkin series (non-uniform grain) takes at most " + std::to_string(kGalerkinMaxTerms) +
                         " axial modes: its modal mass matrix is full");
  }
  if (deck.initial.lateral_mode > deck.series.lateral_terms) {
    throw InputError("series.lateral_terms", std::to_string(deck.series.lateral_terms),
                     "fewer than initial.lateral_mode = " + std::to_string(deck.initial.lateral_mode));
  }
  body_ = std::make_shared<const fem::Body>(build_body(deck));
  const series::GalerkinProblem p = galerkin_problem(deck, *body_);
  series::GalerkinInitial ic;
  try {
    if (deck.initial.lateral_mode > 0) {
      // Mode k of the unstressed lateral problem at t = 0 in the Galerkin basis, as the FE
      // run starts from mode k of its own discretization.
      const series::GalerkinSeries modes(p);
      ic.eta = modes.lateral_mode_shape(deck.initial.lateral_mode, deck.initial.lateral_amplitude);
    }
    galerkin_ = std::make_unique<series::GalerkinSeries>(p, ic);
  } catch (const numerics::ParameterError& e) {
    throw input_error(e, {{"L", "body.length"},
                          {"EA", "body.E"},
                          {"EI", "body.I"},
                          {"mass", "grain"},
                          {"n_axial", "series.terms"},
                          {"n_lateral", "series.lateral_terms"},
                          {"t_end", "solver.t_end"}},
                      "series");
  }
  // At the time of the largest end force, as for the FE run (TransientSetup::static_elongation).
  double F = -1.0, t_peak = 0.0;
  for (int k = 0; k <= 256; ++k) {
    const double t = deck.solver.t_end * k / 256.0;
    const fem::EndForces e = p.ends(t);
    if (std::max(std::abs(e.forward), std::abs(e.nozzle)) > F) {
      F = std::max(std::abs(e.forward), std::abs(e.nozzle));
      t_peak = t;
    }
  }
  static_elongation_ = galerkin_->static_elongation(t_peak);
}

void SeriesRun::at(double t) {
  if (galerkin_ && galerkin_->time() != t) galerkin_->advance_to(t);
}

namespace {

// The station columns of a history row (aft, mid, forward) from either series, the Galerkin
// solution or a closed-form snapshot: both answer u(x), y(x), P(x) and elongation().
template <class Fields>
void sample_stations(const Fields& f, double L2, HistoryRow& r) {
  r.u_aft = f.u(-L2);
  r.u_mid = f.u(0.0);
  r.u_fwd = f.u(L2);
  r.elongation = f.elongation();
  r.y_aft = f.y(-L2);
  r.y_mid = f.y(0.0);
  r.y_fwd = f.y(L2);
  r.P_aft = f.P(-L2);
  r.P_mid = f.P(0.0);
  r.P_fwd = f.P(L2);
}

}  // namespace

HistoryRow SeriesRun::row(double t) {
  HistoryRow r{};
  r.t = t;
  r.pressure = deck_.flow.model.p(t);
  r.energy = std::nan("");
  const double g = deck_.flight.gravity * std::sin(deck_.flight.theta0_deg * std::numbers::pi / 180.0);
  if (galerkin_) {
    at(t);
    const series::GalerkinSeries& s = *galerkin_;
    const double L2 = 0.5 * s.problem().L;
    r.mass_total = s.mass();
    r.X = s.X();
    r.Xdot = s.Xdot();
    r.Xddot = s.Xddot();
    r.thrust = s.thrust();
    sample_stations(s, L2, r);
    // As dyn::mass_centre: a centre within round-off of x = 0 is the geometric centre.
    const double x_c = s.centre_of_mass();
    r.x_cm = (std::abs(x_c) < dyn::kCentreRoundOff * s.problem().L ? 0.0 : x_c) - r.u_mid;
    return r;
  }
  const series::SeriesProblem& p = *problem_;
  const auto snap = solution_->at(t);
  const double L2 = 0.5 * p.L;
  const double M0 = p.m0 * p.L;
  const double T = p.F_f - p.F_a;
  const double b = p.beta;
  r.mass_total = M0 * (1.0 - b * t);
  // Rigid flight from (5.8) with M = M0 (1 - beta t) integrated in closed form. The
  // uniform burn keeps the mean axes at the frame of (5.8) (m_t / m is uniform, so the
  // mean-axis drift of docs/moving_mass.md Sec. 3 vanishes).
  const double a0 = T / M0;
  r.Xddot = a0 / (1.0 - b * t) - g;
  if (b * t > 1e-6) {
    const double lg = std::log1p(-b * t);
    r.Xdot = -a0 / b * lg - g * t;
    r.X = a0 / (b * b) * ((1.0 - b * t) * lg + b * t) - 0.5 * g * t * t;
  } else {  // the series of the same expressions, free of 0/0 as beta -> 0
    r.Xdot = a0 * (t + 0.5 * b * t * t) - g * t;
    r.X = a0 * (0.5 * t * t + b * t * t * t / 6.0) - 0.5 * g * t * t;
  }
  r.thrust = T;
  sample_stations(snap, L2, r);
  r.x_cm = -r.u_mid;  // the uniform body's centre of mass is at x = 0
  return r;
}

void SeriesRun::write_shape(std::ostream& os, double t, const std::vector<double>& x) {
  if (galerkin_) {
    at(t);
    for (double xi : x) os << t << ',' << xi << ',' << galerkin_->u(xi) << ',' << galerkin_->y(xi) << ',' << galerkin_->P(xi) << '\n';
    return;
  }
  const auto snap = solution_->at(t);
  for (double xi : x) os << t << ',' << xi << ',' << snap.u(xi) << ',' << snap.y(xi) << ',' << snap.P(xi) << '\n';
}

nlohmann::json SeriesRun::summary() const {
  nlohmann::json j;
  j["solution"] = kind_name();
  j["terms"] = deck_.series.terms;
  j["lateral_terms"] = deck_.series.lateral_terms;
  if (galerkin_) {
    const series::AdaptiveStats& st = galerkin_->stats();
    j["form"] = "galerkin";
    j["tolerance"] = kGalerkinTolerance;
    j["integration"] = {{"steps", st.steps}, {"rejected", st.rejected}, {"evaluations", st.evaluations}, {"restarts", st.restarts}};
  } else {
    j["form"] = deck_.series.form;
  }
  return j;
}

}  // namespace vmbeam::app
