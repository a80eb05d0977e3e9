# The presentation (docs/layout.md): JSON summaries, result tables (CSV and a binding's columns)
# and the parameter file's I/O, above the numerics, shared by the command line (apps/) and the
# Python package (python/). No numerics target links it.
add_library(vfbeam_io
  src/result_table.cpp
  src/parameter_file.cpp
  src/beam_summary.cpp
  src/posture_summary.cpp
  src/shape_summary.cpp
  src/fit_summary.cpp
  src/beam_json.cpp
  src/posture_json.cpp
  src/coupled_json.cpp
  src/fit_json.cpp
  src/observation_json.cpp
  src/phonation_json.cpp
  src/option_names.cpp
)
add_library(vfbeam::io ALIAS vfbeam_io)
set_target_properties(vfbeam_io PROPERTIES EXPORT_NAME io)
target_include_directories(vfbeam_io PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vfbeam_io
  PUBLIC vfbeam::beam vfbeam::posture vfbeam::coupled vfbeam::inverse vfbeam::phonation nlohmann_json::nlohmann_json
  PRIVATE $<BUILD_INTERFACE:vfbeam_project_options>)
target_compile_features(vfbeam_io PUBLIC cxx_std_20)
