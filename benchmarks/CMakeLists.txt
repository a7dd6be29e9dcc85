# benchmarks: speed measurements (own targets, not tests).

# `hotpress bench`: the DEM loop on packed specimens, cold and bonded, and the whole
# process I (linked into the executable).
add_library(hotpress_bench dem_bench.cc)
target_include_directories(hotpress_bench PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hotpress_bench PUBLIC hotpress_scene hotpress_dem hotpress_run)
hotpress_use_deal_ii(hotpress_bench)

# Cost of one tooling solve per coupling step (direct and CG-AMG):
#   ninja -C build bench_tooling && build/benchmarks/bench_tooling
add_executable(bench_tooling EXCLUDE_FROM_ALL bench_tooling.cc)
target_include_directories(bench_tooling PRIVATE ${PROJECT_SOURCE_DIR}/tests/fem)
target_link_libraries(bench_tooling PRIVATE hotpress_fem)
