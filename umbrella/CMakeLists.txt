# vfbeam::solvers: the whole library in one target, for existing users (the installed package's
# consumers, the benchmarks, the library test suites, the Python module), with the umbrella
# header vfbeam/vfbeam.hpp. It compiles nothing: it links the subsystems and the presentation.
# The forwarding headers of the old flat paths vfbeam/solvers/<name>.hpp (forwarding/include/)
# come with every subsystem target (solvers/CMakeLists.txt).
add_library(vfbeam_solvers INTERFACE)
add_library(vfbeam::solvers ALIAS vfbeam_solvers)
set_target_properties(vfbeam_solvers PROPERTIES EXPORT_NAME solvers)
target_include_directories(vfbeam_solvers INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vfbeam_solvers INTERFACE
  vfbeam::solver_base vfbeam::beam vfbeam::posture vfbeam::coupled vfbeam::maps vfbeam::inverse vfbeam::phonation
  vfbeam::io)
