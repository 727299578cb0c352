# vmbeam_fluid: chamber pressure, propellant mass flow, the gas along the chamber, end and
# nozzle forces, distributed fluid loads. Knows nothing of fem or dynamics.
add_library(vmbeam_fluid
  input_check.cpp
  gas.cpp
  pressure_history.cpp
  mass_flow_history.cpp
  chamber_flow.cpp
  end_forces.cpp
  distributed_forces.cpp
  flow_model.cpp
  port_burn.cpp
)
vmbeam_export_headers(vmbeam_fluid fluid INSTALL)
target_link_libraries(vmbeam_fluid PUBLIC vmbeam_numerics PRIVATE fmt::fmt vmbeam_warnings)
