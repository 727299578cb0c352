#include "apps/summary_json.h"

#include <cmath>
#include <numbers>

namespace vmbeam::app {

namespace {

nlohmann::json omegas(const std::vector<fem::Mode>& modes, double scale = 1.0) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& m : modes) a.push_back(m.omega * scale);
  return a;
}

// The estimated relative error of each frequency: half the relative error of w^2 (0 for an
// exact rigid mode, whose w^2 = 0 by construction).
nlohmann::json relative_errors(const std::vector<fem::Mode>& modes) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& m : modes) a.push_back(m.eigenvalue == 0.0 ? 0.0 : 0.5 * m.eigenvalue_error / std::abs(m.eigenvalue));
  return a;
}

}  // namespace

nlohmann::json modes_json(const dyn::FrozenModes& m) {
  const double hz = 1.0 / (2.0 * std::numbers::pi);
  nlohmann::json j;
  j["time"] = m.time;
  j["axial_rad_s"] = omegas(m.axial.flexible);
  j["lateral_rad_s"] = omegas(m.lateral.flexible);
  j["lateral_unstressed_rad_s"] = omegas(m.lateral_unstressed.flexible);
  j["axial_hz"] = omegas(m.axial.flexible, hz);
  j["lateral_hz"] = omegas(m.lateral.flexible, hz);
  j["lateral_unstressed_hz"] = omegas(m.lateral_unstressed.flexible, hz);
  j["axial_rel_error"] = relative_errors(m.axial.flexible);
  j["lateral_rel_error"] = relative_errors(m.lateral.flexible);
  j["lateral_unstressed_rel_error"] = relative_errors(m.lateral_unstressed.flexible);
  j["rigid_modes"] = {{"axial", m.axial.rigid_count("axial")},
                      {"lateral", m.lateral.rigid_count("lateral")},
                      {"axial_rad_s", omegas(m.axial.rigid)},
                      {"lateral_rad_s", omegas(m.lateral.rigid)},
                      {"axial_rel_error", relative_errors(m.axial.rigid)},
                      {"lateral_rel_error", relative_errors(m.lateral.rigid)}};
  j["accuracy"] = {{"limit", fem::ModalOptions{}.accuracy},
                   {"a_priori", {{"axial", m.axial.accuracy_estimate},
                                 {"lateral_unstressed", m.lateral_unstressed.accuracy_estimate},
                                 {"lateral", m.lateral.accuracy_estimate}}}};
  j["basis"] = "full";
  return j;
}

}  // namespace vmbeam::app
