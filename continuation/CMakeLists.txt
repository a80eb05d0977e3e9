add_library(vfbeam_continuation src/engine.cpp src/level_set.cpp)
add_library(vfbeam::continuation ALIAS vfbeam_continuation)
target_include_directories(vfbeam_continuation PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vfbeam_continuation PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:vfbeam_project_options>)
target_compile_features(vfbeam_continuation PUBLIC cxx_std_20)
