# hotpress_parameters: the deal.II ParameterHandler patterns and choice tables
# shared by fem/ and scene/ (apart from common/ so that dem/ never sees deal.II).
add_library(hotpress_parameters parameters.cc)
target_link_libraries(hotpress_parameters PUBLIC hotpress_common)
hotpress_use_deal_ii(hotpress_parameters)
