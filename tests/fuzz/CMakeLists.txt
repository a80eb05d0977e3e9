# libFuzzer targets (clang only): configure with CXX=clang++ -DVFBEAM_FUZZ=ON. With
# -DVFBEAM_SANITIZE=ON too, as scripts/sanitize-build.sh does in build-sanitize/ (for
# scripts/run-tests.sh and scripts/run-fuzz.sh), the same tree builds the Catch2 suites under
# ASan/UBSan.
#
# Only the parsers under test (vfbeam_fuzz_parsers) carry libFuzzer's coverage instrumentation
# (-fsanitize=fuzzer-no-link); the libraries they call (vfbeam::core) and the Catch2 suites of the
# same tree are built without it, so the suites run at ASan/UBSan speed. Only the fuzz
# executables link -fsanitize=fuzzer (libFuzzer's main); the suites keep Catch's main.
# vfbeam_project_options brings the warnings and, with VFBEAM_SANITIZE, the project's
# sanitizer flags, among them -fno-sanitize-recover=undefined: a UBSan report aborts the input,
# which libFuzzer reports as a crash.
add_library(vfbeam_fuzz_parsers STATIC
  ${CMAKE_SOURCE_DIR}/io/src/parameter_file.cpp
  ${CMAKE_SOURCE_DIR}/apps/lib/src/input_file.cpp
  ${CMAKE_SOURCE_DIR}/apps/lib/src/number_parse.cpp
  ${CMAKE_SOURCE_DIR}/apps/lib/src/activation_path.cpp
  ${CMAKE_SOURCE_DIR}/apps/lib/src/csv_table.cpp
  ${CMAKE_SOURCE_DIR}/apps/lib/src/fit_input.cpp
  ${CMAKE_SOURCE_DIR}/solvers/inverse/src/glottis_observation.cpp
  ${CMAKE_SOURCE_DIR}/io/src/observation_json.cpp)
target_include_directories(vfbeam_fuzz_parsers PUBLIC ${CMAKE_SOURCE_DIR}/apps/lib/include ${CMAKE_SOURCE_DIR}/io/include
  ${CMAKE_SOURCE_DIR}/solvers/base/include ${CMAKE_SOURCE_DIR}/solvers/beam/include ${CMAKE_SOURCE_DIR}/solvers/posture/include
  ${CMAKE_SOURCE_DIR}/solvers/coupled/include ${CMAKE_SOURCE_DIR}/solvers/inverse/include ${CMAKE_SOURCE_DIR}/continuation/include)
target_link_libraries(vfbeam_fuzz_parsers PUBLIC vfbeam::core nlohmann_json::nlohmann_json
  PRIVATE vfbeam_project_options)
set(fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
target_compile_options(vfbeam_fuzz_parsers PRIVATE ${fuzz_flags})
foreach(name fuzz_parameter_file fuzz_activation_path fuzz_fit_inputs)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE vfbeam_fuzz_parsers vfbeam_project_options)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
