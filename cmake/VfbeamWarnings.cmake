# vfbeam_project_options: an interface target that carries the warning and code-generation
# flags and, with VFBEAM_SANITIZE, the sanitizer flags. Every vfbeam target links it PRIVATE.
add_library(vfbeam_project_options INTERFACE)
target_compile_options(vfbeam_project_options INTERFACE -Wall -Wextra -Wpedantic)
# The libraries are position-independent (CMAKE_POSITION_INDEPENDENT_CODE). With -fPIC GCC
# assumes any exported function may be replaced at load time and stops inlining across them:
# the coupled solves ran 1.3x slower. vfbeam's functions are never meant to be interposed.
target_compile_options(vfbeam_project_options INTERFACE -fno-semantic-interposition)
if(VFBEAM_SANITIZE)
  target_compile_options(vfbeam_project_options INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(vfbeam_project_options INTERFACE -fsanitize=address,undefined)
endif()
