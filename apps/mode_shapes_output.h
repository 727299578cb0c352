// The frozen-time mode shapes of `vmbeam modes -o DIR`: CSV tables and a ParaView series.
#pragma once

#include "apps/output_folder.h"
#include "dynamics/frozen_modes.h"
#include "fem/mesh.h"

namespace vmbeam::app {

/// Writes axial_modes.csv (x and one column per axial mode, rigid first), lateral_modes.csv
/// (x and the deflection y of each prestressed lateral mode, then of each unstressed one),
/// one .vtu per mode (the line of nodes displaced by the shape scaled to 5 % of the length,
/// with the unscaled u, y, theta as point data) and modes.pvd, which steps through them in
/// the order of the CSV columns. Shapes are mass-normalized (phi^T M phi = 1), y(+L/2) > 0.
void write_mode_shapes(const OutputFolder& folder, const fem::Mesh& mesh, const dyn::FrozenModes& modes);

}  // namespace vmbeam::app
