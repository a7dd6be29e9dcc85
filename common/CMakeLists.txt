# hotpress_common: units, physical constants, tables, CSV and JSON I/O.
# Shared by dem/ and fem/ without making either depend on the other; no
# deal.II, no Eigen.
add_library(hotpress_common
  piecewise_linear.cc
  csv.cc
  text.cc
  json_writer.cc
)
target_include_directories(hotpress_common PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(hotpress_common PRIVATE ${HOTPRESS_WARNINGS})

# hotpress_parameters: deal.II ParameterHandler patterns shared by fem/ and
# coupling/ (kept out of hotpress_common so that dem/ never sees deal.II).
add_library(hotpress_parameters parameters.cc)
target_link_libraries(hotpress_parameters PUBLIC hotpress_common)
hotpress_use_deal_ii(hotpress_parameters)
