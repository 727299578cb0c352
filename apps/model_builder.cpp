#include "apps/model_builder.h"

#include <limits>
#include <memory>


namespace vmbeam::app {

fem::Body build_body(const Deck& deck) {
  std::vector<fem::SegmentDivision> divisions;
  std::vector<fem::Section> sections;
  std::vector<std::shared_ptr<const fem::Grain>> grains;
  const auto& history = deck.flow.mass_flow;
  const double total = deck.flow_context.propellant_mass;
  for (const SegmentSpec& s : deck.segments) {
    divisions.push_back({s.length, s.elements, s.grading});
    sections.push_back({s.E, s.area, s.I, s.case_mass});
    if (s.grain.model) {
      grains.push_back(s.grain.model);  // a table, tapered or end-burner grain (deck.h)
    } else if (history && total > 0.0) {
      // The history drives the burn (docs/deck_flow.md): every grain burns the same share.
      grains.push_back(std::make_shared<fem::ProportionalGrain>(
          s.grain.propellant_mass, [h = *history, total](double t) { return h.burned(t) / total; },
          [h = *history, total](double t) { return h.rate(t) / total; },
          history->total() >= total ? history->time_to_burn(total) : std::numeric_limits<double>::infinity()));
    } else {
      grains.push_back(std::make_shared<fem::UniformGrain>(s.grain.propellant_mass, s.grain.burn_rate));
    }
  }
  std::vector<fem::PointMass> points;
  for (const PointMassSpec& p : deck.point_masses) points.push_back({p.mass, p.inertia, p.x});
  return fem::Body(fem::make_mesh(divisions), std::move(sections), std::move(grains),
                   std::move(points));
}

double grain_mass_flow(const Deck& deck, double t) {
  double rate = 0.0;
  for (const SegmentSpec& s : deck.segments) {
    if (s.grain.model) {
      // What the grain loses is what it sends to the nozzle (continuity, 4.1).
      rate -= fem::propellant_mass_rate(*s.grain.model, s.x_aft, s.x_fwd, t);
    } else if (s.grain.burn_rate > 0.0 && t < s.grain.propellant_mass / s.grain.burn_rate) {
      rate += s.grain.burn_rate * s.length;
    }
  }
  return nozzle_mass_flow(deck.flow, t, rate);
}

fem::EndForces end_forces(const Deck& deck, double t) {
  return deck.flow.model.end_forces(t, grain_mass_flow(deck, t));
}

fluid::FlowModel flow_model(const Deck& deck) { return deck.flow.model; }

dyn::PrestressModel prestress_model(const Deck& deck, double t) {
  return {deck.flow.model.p(t), deck.flow.model.flow_area(t), deck.model.pressure_tension == PressureTension::effective};
}

fem::MassScheme mass_scheme(const Deck& deck) { return deck.mesh.mass; }

dyn::LateralForceModel lateral_force_model(const Deck& deck) {
  return {deck.model.axial_force == AxialForceModel::dynamic,
          deck.model.pressure_tension == PressureTension::effective,
          deck.model.end_loads == EndLoads::follower};
}

}  // namespace vmbeam::app
