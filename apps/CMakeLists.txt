add_library(vfbeam_cli
  lib/src/output_file.cpp
  lib/src/number_parse.cpp
  lib/src/activation_path.cpp
  lib/src/svg_plot.cpp
  lib/src/sweep_output.cpp
  lib/src/output_folder.cpp
  lib/src/interrupt.cpp
  lib/src/batch_output.cpp
  lib/src/input_file.cpp
  lib/src/branch_figures.cpp
  lib/src/paper.cpp
  lib/src/compare.cpp
  lib/src/boundaries_output.cpp
  lib/src/field_flags.cpp
  lib/src/csv_table.cpp
  lib/src/fit_input.cpp
  lib/src/fit_figure.cpp
  lib/src/fit_profile.cpp
)
add_library(vfbeam::cli ALIAS vfbeam_cli)
target_include_directories(vfbeam_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/lib/include)
target_link_libraries(vfbeam_cli
  PUBLIC vfbeam::core vfbeam::io vfbeam::maps vfbeam::phonation nlohmann_json::nlohmann_json
  PRIVATE vfbeam_project_options)

# The program: vfbeam_main.cpp is the entry point and registers the commands; each command's
# options and run are in commands/<name>_command.cpp (command_options.hpp: the options several
# share; command_output.hpp: exit codes, warnings and where the result goes).
add_executable(vfbeam vfbeam_main.cpp
  commands/beam_command.cpp
  commands/posture_command.cpp
  commands/shape_command.cpp
  commands/sweep_command.cpp
  commands/batch_command.cpp
  commands/paper_command.cpp
  commands/compare_command.cpp
  commands/boundaries_command.cpp
  commands/fit_command.cpp
  commands/params_command.cpp
  commands/phonate_command.cpp
  commands/voice_command.cpp
  commands/phonation_figures.cpp
  commands/help_command.cpp)
target_link_libraries(vfbeam PRIVATE vfbeam::cli CLI11::CLI11 vfbeam_project_options)
