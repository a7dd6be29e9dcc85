# hotpress_app: the commands of the hotpress executable (run, check, params,
# material, generate, calibrate, plot, snapshot, study; bench comes from benchmarks/).
add_library(hotpress_app
  cli.cc
  cli_calibrate.cc
  cli_generate.cc
  cli_plot.cc
  cli_snapshot.cc
  cli_study.cc
)
target_include_directories(hotpress_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hotpress_app PUBLIC hotpress_run hotpress_bench hotpress_scene hotpress_viz_render)
hotpress_use_deal_ii(hotpress_app)

add_executable(hotpress main.cc)
# deal.II first on the link line, so that it comes first among the
# executable's libraries: the dynamic loader resolves deal.II's own ~10^5
# symbol relocations at start-up by searching the libraries in that order
# (measured: 0.34 against 0.37 s for a program that only loads them)
target_link_libraries(hotpress PRIVATE hotpress_deal_ii hotpress_app)
# build/hotpress: one place for the executable, whatever module holds main()
set_target_properties(hotpress PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
