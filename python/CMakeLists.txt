# The Python package vfbeam: the extension module _vfbeam (pybind11) and the pure-Python
# files, assembled in ${PROJECT_BINARY_DIR}/python/vfbeam, importable with
# PYTHONPATH=${PROJECT_BINARY_DIR}/python. Built whenever Debian's pybind11 is installed.
set(VFBEAM_PYTHON_DIR "${PROJECT_BINARY_DIR}/python/vfbeam")

pybind11_add_module(vfbeam_python_module MODULE NO_EXTRAS src/vfbeam_module.cpp)
target_link_libraries(vfbeam_python_module PRIVATE vfbeam::solvers vfbeam_project_options)
set_target_properties(vfbeam_python_module PROPERTIES OUTPUT_NAME _vfbeam LIBRARY_OUTPUT_DIRECTORY "${VFBEAM_PYTHON_DIR}")

# The pure-Python part, copied at build time (edits show up with the next build).
file(GLOB_RECURSE VFBEAM_PYTHON_SOURCES CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}/vfbeam"
     "${CMAKE_CURRENT_SOURCE_DIR}/vfbeam/*.py")
set(copied "")
foreach(name IN LISTS VFBEAM_PYTHON_SOURCES)
  set(src "${CMAKE_CURRENT_SOURCE_DIR}/vfbeam/${name}")
  add_custom_command(OUTPUT "${VFBEAM_PYTHON_DIR}/${name}"
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different "${src}" "${VFBEAM_PYTHON_DIR}/${name}"
                     DEPENDS "${src}" COMMENT "python/vfbeam/${name}")
  list(APPEND copied "${VFBEAM_PYTHON_DIR}/${name}")
endforeach()
add_custom_target(vfbeam_python ALL DEPENDS ${copied} vfbeam_python_module)
