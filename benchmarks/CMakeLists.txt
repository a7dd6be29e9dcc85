# benchmarks: long studies and speed measurements (own targets, not tests)

# Cost of one tooling solve per coupling step (direct and CG-AMG):
#   ninja -C build bench_tooling && build/benchmarks/bench_tooling
add_executable(bench_tooling EXCLUDE_FROM_ALL bench_tooling.cc)
target_include_directories(bench_tooling PRIVATE ${PROJECT_SOURCE_DIR}/tests/fem)
target_link_libraries(bench_tooling PRIVATE hotpress_fem)
