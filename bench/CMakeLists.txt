# Google Benchmark executables. Run them from the build folder, e.g.
#   ./bench/beam_bench --benchmark_min_time=0.05
add_executable(beam_bench beam_bench.cpp)
target_link_libraries(beam_bench PRIVATE vfbeam::solvers benchmark::benchmark vfbeam_project_options)
add_executable(posture_bench posture_bench.cpp)
target_link_libraries(posture_bench PRIVATE vfbeam::solvers benchmark::benchmark vfbeam_project_options)
add_executable(coupled_bench coupled_bench.cpp)
target_link_libraries(coupled_bench PRIVATE vfbeam::solvers benchmark::benchmark vfbeam_project_options)
add_executable(batch_bench batch_bench.cpp)
target_link_libraries(batch_bench PRIVATE vfbeam::solvers benchmark::benchmark vfbeam_project_options)
add_executable(variants_bench variants_bench.cpp)
target_link_libraries(variants_bench PRIVATE vfbeam::solvers benchmark::benchmark vfbeam_project_options)
add_executable(fit_bench fit_bench.cpp)
target_link_libraries(fit_bench PRIVATE vfbeam::solvers benchmark::benchmark vfbeam_project_options)
add_executable(phonation_bench phonation_bench.cpp)
target_link_libraries(phonation_bench PRIVATE vfbeam::solvers benchmark::benchmark vfbeam_project_options)
# The fit's statistical study (not a timed benchmark): ./bench/fit_study [--draws N]
add_executable(fit_study fit_study.cpp)
target_link_libraries(fit_study PRIVATE vfbeam::solvers vfbeam_project_options)
