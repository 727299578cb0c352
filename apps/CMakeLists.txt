# The vmbeam program: vmbeam_app wires decks to the libraries (deck parsing, verbs, output);
# main.cpp only parses the command line.
add_library(vmbeam_app
  input_error.cpp
  deck_reader.cpp
  deck.cpp
  deck_flow.cpp
  deck_limits.cpp
  deck_modes.cpp
  flow_report.cpp
  model_builder.cpp
  summary_json.cpp
  verb_check.cpp
  verb_modes.cpp
  verb_run.cpp
  output_sinks.cpp
  vtk_writer.cpp
  mode_shapes_output.cpp
  transient_setup.cpp
  field_sampling.cpp
  checked_file.cpp
  interrupt.cpp
  output_target.cpp
  output_folder.cpp
  progress_bar.cpp
  series_setup.cpp
  verb_series.cpp
  compare_measures.cpp
  verb_compare.cpp
  study.cpp
  study_table.cpp
  sweep_ranks.cpp
  sweep_cases.cpp
  verb_sweep.cpp
)
vmbeam_export_headers(vmbeam_app apps)
target_link_libraries(vmbeam_app
  PUBLIC vmbeam_dynamics vmbeam_fem vmbeam_fluid tomlplusplus::tomlplusplus fmt::fmt
         nlohmann_json::nlohmann_json
  PRIVATE vmbeam_warnings)

add_executable(vmbeam main.cpp)
target_link_libraries(vmbeam PRIVATE vmbeam_app CLI11::CLI11 vmbeam_warnings)

# vmbeam sweep: CLI11 for its own options, and MPI (cmake/VmbeamMPI.cmake) to share its cases
# among ranks when VMBEAM_MPI is ON.
include(VmbeamMPI)
target_link_libraries(vmbeam_app PRIVATE CLI11::CLI11)
if(VMBEAM_MPI)
  target_link_libraries(vmbeam_app PRIVATE MPI::MPI_CXX)
  set_source_files_properties(sweep_ranks.cpp PROPERTIES COMPILE_DEFINITIONS VMBEAM_HAVE_MPI)
endif()

if(VMBEAM_PYTHON)
  add_subdirectory(python)
endif()
