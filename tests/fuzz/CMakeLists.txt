# The deck fuzzer (a libFuzzer target, built with VMBEAM_FUZZ; scripts/fuzz.sh runs it) and
# the unit tests of what it found, which every build runs.
vmbeam_add_test(fuzz_findings_tests LABEL unit
  SOURCES test_deck_findings.cpp
  LIBS vmbeam_app)

if(VMBEAM_FUZZ)
  add_executable(fuzz_deck fuzz_deck.cpp)
  target_compile_options(fuzz_deck PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_deck PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_deck PRIVATE vmbeam_app vmbeam_warnings)
endif()
