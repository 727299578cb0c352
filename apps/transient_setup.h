// Builds the rocket's transient from a deck: body, flow loads, the two fields, initial shape.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>

#include "apps/deck.h"
#include "dynamics/rocket_transient.h"
#include "fem/body.h"

namespace vmbeam::app {

/// Owns every object of one FE transient in dependency order (the systems refer to the
/// body and the loads, so this object is neither copied nor moved).
class TransientSetup {
 public:
  explicit TransientSetup(const Deck& deck);
  TransientSetup(const TransientSetup&) = delete;
  TransientSetup& operator=(const TransientSetup&) = delete;

  /// Runs to solver.t_end, calling the observer at every output time.
  dyn::TransientStats run(const dyn::TransientObserver& observer);
  /// summary.json fields common to run and compare.
  nlohmann::json summary(const dyn::TransientStats& stats) const;

  const fem::Body& body() const { return body_; }
  const dyn::TransientOptions& options() const { return options_; }
  /// The static elongation int P_s / EA dx under the run's largest end force (the level the
  /// elongation from rest oscillates about, from 0 to about twice it).
  double static_elongation() const;

 private:
  const Deck& deck_;
  fem::Body body_;
  dyn::RocketLoads loads_;
  // The line mass at the Gauss points, shared by both fields: a grain that is not
  // separable in time is evaluated once per step instead of once per field.
  std::shared_ptr<fem::LineMassSampler> line_mass_;
  dyn::AxialSystem axial_;
  dyn::LateralSystem lateral_;
  dyn::TransientOptions options_;
  Eigen::VectorXd y0_;
};

/// The deck's time step: solver.dt or solver.dt_schedule.
dyn::StepSchedule step_schedule(const Deck& deck);

/// The free-free bending mode k (1-based) of the unstressed lateral field at t = 0, scaled
/// so its largest deflection is `amplitude`.
Eigen::VectorXd initial_lateral_shape(const dyn::LateralSystem& lateral, int mode, double amplitude);

}  // namespace vmbeam::app
