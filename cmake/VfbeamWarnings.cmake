# vfbeam_project_options: an interface target that carries the warning flags and, with
# VFBEAM_SANITIZE, the sanitizer flags. Every vfbeam target links it PRIVATE.
add_library(vfbeam_project_options INTERFACE)
target_compile_options(vfbeam_project_options INTERFACE -Wall -Wextra -Wpedantic)
if(VFBEAM_SANITIZE)
  target_compile_options(vfbeam_project_options INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(vfbeam_project_options INTERFACE -fsanitize=address,undefined)
endif()
