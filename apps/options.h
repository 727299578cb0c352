// The deck's choice options: each one enum, its names in one table, parsed once here in apps.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <utility>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "dynamics/integrators/make_integrator.h"
#include "dynamics/series/series_problem.h"
#include "fem/structural_matrices.h"

namespace vmbeam::app {

/// model.axial_force: the force in the lateral equation.
enum class AxialForceModel {
  dynamic,       ///< P = EA u_x of the axial solution (paper 5.11)
  quasi_static,  ///< P_s(x, t) from the end forces and the inertial relief
};

/// model.pressure_tension: which axial force bends the pressurized tube (README Physics notes).
enum class PressureTension {
  wall,       ///< the wall force P (the paper's model)
  effective,  ///< the effective tension P - p A_F (Paidoussis 1998, 4.13-4.17)
};

/// output.frame: the frame the output fields are measured in (README "Output frames").
enum class OutputFrame {
  mean_axes,   ///< elastic displacements from the mean axes (paper Sec. III), rigid modes out
  case_frame,  ///< from the case's undeformed position in the frame that moves with X
};

/// Each option's enum values and their deck names, in the order the messages list them.
template <class E>
struct OptionNames;

template <>
struct OptionNames<fem::MassScheme> {
  static constexpr std::array<std::pair<fem::MassScheme, std::string_view>, 2> table{
      {{fem::MassScheme::consistent, "consistent"}, {fem::MassScheme::lumped, "lumped"}}};
};
template <>
struct OptionNames<AxialForceModel> {
  static constexpr std::array<std::pair<AxialForceModel, std::string_view>, 2> table{
      {{AxialForceModel::dynamic, "dynamic"}, {AxialForceModel::quasi_static, "quasi-static"}}};
};
template <>
struct OptionNames<PressureTension> {
  static constexpr std::array<std::pair<PressureTension, std::string_view>, 2> table{
      {{PressureTension::wall, "wall"}, {PressureTension::effective, "effective"}}};
};
template <>
struct OptionNames<OutputFrame> {
  static constexpr std::array<std::pair<OutputFrame, std::string_view>, 2> table{
      {{OutputFrame::mean_axes, "mean-axes"}, {OutputFrame::case_frame, "case"}}};
};
template <>
struct OptionNames<dyn::Method> {
  static constexpr std::array<std::pair<dyn::Method, std::string_view>, 4> table{
      {{dyn::Method::newmark, "newmark"},
       {dyn::Method::hht, "hht"},
       {dyn::Method::generalized_alpha, "generalized-alpha"},
       {dyn::Method::central_difference, "central-difference"}}};
};
template <>
struct OptionNames<series::AxialForm> {
  static constexpr std::array<std::pair<series::AxialForm, std::string_view>, 3> table{
      {{series::AxialForm::exact, "exact"},
       {series::AxialForm::asymptotic, "asymptotic"},
       {series::AxialForm::small_time, "small-time"}}};
};

/// The deck name of an option value.
template <class E>
std::string_view option_name(E value) {
  for (const auto& [v, name] : OptionNames<E>::table) {
    if (v == value) return name;
  }
  return "?";
}

/// "a | b | c": the names an option takes, for messages.
template <class E>
std::string option_list() {
  std::string s;
  for (const auto& [v, name] : OptionNames<E>::table) {
    if (!s.empty()) s += " | ";
    s += name;
  }
  return s;
}

/// The value named `name`, or false if there is none.
template <class E>
bool parse_option(std::string_view name, E& out) {
  for (const auto& [v, n] : OptionNames<E>::table) {
    if (n == name) {
      out = v;
      return true;
    }
  }
  return false;
}

/// Options are written by their deck names in JSON.
template <class E>
void to_json(nlohmann::json& j, E value)
  requires requires { OptionNames<E>::table; }
{
  j = std::string(option_name(value));
}

}  // namespace vmbeam::app

namespace vmbeam::fem {
/// JSON of the mass scheme by its deck name (found by argument-dependent lookup).
inline void to_json(nlohmann::json& j, MassScheme m) { app::to_json(j, m); }
}  // namespace vmbeam::fem
namespace vmbeam::dyn {
/// JSON of the integration method by its deck name.
inline void to_json(nlohmann::json& j, Method m) { app::to_json(j, m); }
}  // namespace vmbeam::dyn
namespace vmbeam::series {
/// JSON of the axial closed form by its deck name.
inline void to_json(nlohmann::json& j, AxialForm f) { app::to_json(j, f); }
}  // namespace vmbeam::series

/// Options print by their deck names.
template <class E>
  requires requires { vmbeam::app::OptionNames<E>::table; }
struct fmt::formatter<E> : fmt::formatter<std::string_view> {
  template <class Context>
  auto format(E value, Context& ctx) const {
    return fmt::formatter<std::string_view>::format(vmbeam::app::option_name(value), ctx);
  }
};
