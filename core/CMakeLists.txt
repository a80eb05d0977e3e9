add_library(vfbeam_core
  src/invalid_input.cpp
  src/muscle.cpp
  src/layer_law.cpp
  src/beam_parameters.cpp
  src/section.cpp
  src/plausible_strain.cpp
  src/glottal_pattern.cpp
  src/pattern_indicators.cpp
  src/posture_parameters.cpp
  src/posture_model.cpp
  src/vocal_process_load.cpp
  # Phonation (docs/phonation.md; namespace vfbeam::phonation): the triangular body-cover model,
  # the glottal flow, the aspiration noise and the wave-reflection tracts.
  src/phonation/body_cover_parameters.cpp
  src/phonation/tbcm_geometry.cpp
  src/phonation/driving_pressures.cpp
  src/phonation/tbcm_forces.cpp
  src/phonation/profile_glottis.cpp
  src/phonation/glottal_flow.cpp
  src/phonation/aspiration_noise.cpp
  src/phonation/wave_reflection_tract.cpp
  src/phonation/tract_area_function.cpp
  src/phonation/tract_area_data.cpp
)
add_library(vfbeam::core ALIAS vfbeam_core)
target_include_directories(vfbeam_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${VFBEAM_GENERATED_INCLUDE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vfbeam_core PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:vfbeam_project_options>)
target_compile_features(vfbeam_core PUBLIC cxx_std_20)
