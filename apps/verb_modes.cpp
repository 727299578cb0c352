// `vmbeam modes`: frozen-time frequencies of the axial and lateral fields, and with -o their shapes.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "apps/deck_modes.h"
#include "apps/input_error.h"
#include "apps/mode_shapes_output.h"
#include "apps/model_builder.h"
#include "apps/output_folder.h"
#include "apps/summary_json.h"
#include "apps/verbs.h"
#include "dynamics/frozen_modes.h"

namespace vmbeam::app {

int verb_modes(const Deck& deck, const VerbOptions& opt) {
  const double t = opt.time >= 0.0 ? opt.time : deck.modes.time;
  const int count = opt.count > 0 ? opt.count : deck.modes.count;
  deck.check_mass_positive_until(t, opt.time >= 0.0 ? "--time" : "modes.time");
  const fem::Body body = build_body(deck);
  // The axial field has one dof per node and one rigid mode; Lanczos needs nev < n.
  if (count > body.mesh().node_count() - 2) {
    throw InputError(opt.count > 0 ? "--count" : "modes.count", std::to_string(count),
                     "more flexible modes than the mesh carries (" + std::to_string(body.mesh().node_count() - 2) +
                         " axial at most); refine " + deck.elements_key(0));
  }
  const dyn::FrozenModes modes = deck_frozen_modes(deck, body, t, count);
  const RigidRotation rot = rigid_rotation(deck, body, t);
  nlohmann::json j = modes_json(modes);
  // The rotation about the centre of mass in the rigid subspace, for both end-load models
  // (docs/flow_terms.md Sec. 6): w^2 = int P dx / I axis-fixed, 0 with follower loads.
  j["end_loads"] = std::string(option_name(deck.model.end_loads));
  j["rigid_rotation"] = {{"inertia", rot.inertia},
                         {"integral_P", rot.integral_P},
                         {"end_moment", rot.end_moment},
                         {"axis_fixed_omega2", rot.axis_fixed_omega2},
                         {"follower_omega2", rot.follower_omega2}};
  if (opt.out) {
    OutputFolder folder(*opt.out);
    write_mode_shapes(folder, body.mesh(), modes);
    folder.write_json("modes.json", j);
    folder.commit();
  }
  if (opt.json) {
    fmt::print("{}\n", j.dump());
    return 0;
  }
  fmt::print("Frozen-time modes at t = {:g} ({} elements, {} mass)\n", t,
             body.mesh().element_count(), deck.mesh.mass);
  auto rel = [](const fem::Mode& m) { return m.eigenvalue == 0.0 ? 0.0 : 0.5 * m.eigenvalue_error / std::abs(m.eigenvalue); };
  auto table = [&](const char* title, const fem::ModalResult& r) {
    fmt::print("\n{}\n  {:>4} {:>16} {:>14} {:>12}\n", title, "mode", "rad/time", "Hz", "rel. error");
    for (std::size_t k = 0; k < r.flexible.size(); ++k)
      fmt::print("  {:>4} {:>16.6f} {:>14.6f} {:>12.1e}\n", k + 1, r.flexible[k].omega,
                 r.flexible[k].omega / (2 * std::numbers::pi), rel(r.flexible[k]));
    for (const auto& m : r.rigid)
      fmt::print("  rigid {:>14.6f} {:>14.6f} {:>12.1e}   ({} rigid content {:.4f})\n", m.omega,
                 m.omega / (2 * std::numbers::pi), rel(m), m.field, m.rigid_content);
  };
  table("Axial", modes.axial);
  table("Lateral, unstressed", modes.lateral_unstressed);
  table("Lateral, prestressed by the quasi-static axial force", modes.lateral);
  auto signed_sqrt = [](double w2) { return std::copysign(std::sqrt(std::abs(w2)), w2); };
  fmt::print("\nRigid rotation about the centre of mass in the rigid subspace (r^T K r / r^T M r):\n"
             "  axis-fixed end loads  {:.6f} rad/time  (int P dx = {:.6g}, inertia {:.6g})\n"
             "  follower end loads    {:.6f} rad/time  (int P dx - [P (x - x_cm)] = {:.3g})\n",
             signed_sqrt(rot.axis_fixed_omega2), rot.integral_P, rot.inertia, signed_sqrt(rot.follower_omega2),
             rot.integral_P - rot.end_moment);
  if (deck.model.end_loads == EndLoads::axis_fixed) {
    fmt::print("\nUnder the axis-fixed prestress (model.end_loads = \"axis-fixed\") the rigid rotation is no longer a\n"
               "zero-frequency mode: its frequency above is the stiffness of int P dx acting on a rigid turn, not a\n"
               "flexible mode.\n");
  } else {
    fmt::print("\nWith follower end loads (model.end_loads = \"follower\") the prestressed lateral problem is\n"
               "non-symmetric (dense eigen-solve, the rigid subspace deflated); the rigid rotation is a zero mode\n"
               "again, a defective pair with the translation, and its printed frequency is the round-off of K on a\n"
               "rigid turn.\n");
  }
  fmt::print("Frequencies are those of the full basis (rigid modes included). \"rel. error\" is the\n"
             "estimated round-off of each frequency against the exact eigenvalue of the element model (not the\n"
             "discretization error); a translation, and the rotation without prestress, are exact zeros.\n");
  if (opt.out) fmt::print("\nWrote {}/modes.json, axial_modes.csv, lateral_modes.csv and modes.pvd with its .vtu files\n", opt.out->given());
  return 0;
}

}  // namespace vmbeam::app
