# hotpress_common: units, physical constants, tables, CSV, JSON, text.
# Shared by every module; no deal.II, no Eigen.
add_library(hotpress_common
  piecewise_linear.cc
  csv.cc
  text.cc
  json_writer.cc
)
target_include_directories(hotpress_common PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(hotpress_common PRIVATE ${HOTPRESS_WARNINGS})
