# The program as a user runs it, on decks from meshes/ and on generated bad decks.
foreach(t test_cli_modes test_cli_bad_input test_cli_run test_cli_limits test_cli_grains test_cli_vtk test_cli_series_grains test_cli_port_grain test_cli_planar)
  vmbeam_add_test(${t} LABEL cli SOURCES ${t}.cpp LIBS nlohmann_json::nlohmann_json)
  target_compile_definitions(${t} PRIVATE VMBEAM_EXE="$<TARGET_FILE:vmbeam>")
  add_dependencies(${t} vmbeam)
endforeach()

# The flow keys: the reader is also tested directly, so this one links the app library.
vmbeam_add_test(test_cli_fluid LABEL cli SOURCES test_cli_fluid.cpp LIBS vmbeam_app nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli_fluid PRIVATE VMBEAM_EXE="$<TARGET_FILE:vmbeam>")
add_dependencies(test_cli_fluid vmbeam)

# Output folders, interrupts, the -o check, the command line's options and the progress bar;
# the checked writer and the bar's estimate are also tested directly, so this links the app library.
vmbeam_add_test(test_cli_output LABEL cli SOURCES test_cli_output.cpp LIBS vmbeam_app nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli_output PRIVATE VMBEAM_EXE="$<TARGET_FILE:vmbeam>")
add_dependencies(test_cli_output vmbeam)

# The paper's comparison (FE against its series), label validation.
vmbeam_add_test(test_validation_paper LABEL validation SOURCES test_validation_paper.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_validation_paper PRIVATE VMBEAM_EXE="$<TARGET_FILE:vmbeam>")
add_dependencies(test_validation_paper vmbeam)

# The end-burner's front crossing elements: M(t) exact and the elongation's observed order that
# of a uniform grain (the program on generated decks, against its own fine-mesh reference).
vmbeam_add_test(test_cli_end_burner_order LABEL verification SOURCES test_cli_end_burner_order.cpp)
target_compile_definitions(test_cli_end_burner_order PRIVATE VMBEAM_EXE="$<TARGET_FILE:vmbeam>")
add_dependencies(test_cli_end_burner_order vmbeam)

# meshes/paper_fast.toml against the paper case's exact solution, and the mass-scheme keys.
vmbeam_add_test(test_accuracy_paper_fast LABEL validation SOURCES test_accuracy_paper_fast.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_accuracy_paper_fast PRIVATE VMBEAM_EXE="$<TARGET_FILE:vmbeam>")
add_dependencies(test_accuracy_paper_fast vmbeam)

# series and compare on moving breakpoints and the port grain (docs/moving_mass.md Sec. 6).
vmbeam_add_test(test_cli_series_moving LABEL cli SOURCES test_cli_series_moving.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli_series_moving PRIVATE VMBEAM_EXE="$<TARGET_FILE:vmbeam>")
add_dependencies(test_cli_series_moving vmbeam)
