# Installation: the libraries vfbeam::core, vfbeam::continuation, the solvers' subsystems
# (vfbeam::solver_base, ::beam, ::posture, ::coupled, ::maps, ::inverse, ::phonation), the
# presentation vfbeam::io and the whole-library target vfbeam::solvers, with their headers, and
# an exported CMake package, so that another project can write
#   find_package(vfbeam REQUIRED)
#   target_link_libraries(app PRIVATE vfbeam::solvers)
include(CMakePackageConfigHelpers)

set_target_properties(vfbeam_core PROPERTIES EXPORT_NAME core)
set_target_properties(vfbeam_continuation PROPERTIES EXPORT_NAME continuation)

set(VFBEAM_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/vfbeam")

install(TARGETS vfbeam_core vfbeam_continuation vfbeam_solver_base vfbeam_beam vfbeam_posture vfbeam_coupled
                vfbeam_maps vfbeam_inverse vfbeam_phonation vfbeam_io vfbeam_solvers EXPORT vfbeamTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(dir core continuation solvers/base solvers/beam solvers/posture solvers/coupled solvers/maps solvers/inverse
            solvers/phonation io umbrella umbrella/forwarding)
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/${dir}/include/" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(FILES "${VFBEAM_GENERATED_INCLUDE_DIR}/vfbeam/version.hpp" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/vfbeam")

install(EXPORT vfbeamTargets NAMESPACE vfbeam:: DESTINATION ${VFBEAM_CMAKE_DIR})
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/vfbeamConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/vfbeamConfig.cmake" INSTALL_DESTINATION ${VFBEAM_CMAKE_DIR})
write_basic_package_version_file("${PROJECT_BINARY_DIR}/vfbeamConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/vfbeamConfig.cmake" "${PROJECT_BINARY_DIR}/vfbeamConfigVersion.cmake"
              "${PROJECT_SOURCE_DIR}/cmake/FindCHOLMOD.cmake"
        DESTINATION ${VFBEAM_CMAKE_DIR})

# The command-line program.
install(TARGETS vfbeam RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
