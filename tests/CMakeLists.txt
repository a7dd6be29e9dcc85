# Two tiers (ARCHITECTURE.md 10): unit tests per module against analytic
# results, and whole runs from .prm files checked with tolerances and
# physical assertions. Every test is registered with CTest.

include(GoogleTest)

# hotpress_add_gtest(NAME SOURCES... LIBS libs... [LABELS labels...])
function(hotpress_add_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS;DEAL_II" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    HOTPRESS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HOTPRESS_BINARY_DIR="${PROJECT_BINARY_DIR}"
    HOTPRESS_EXECUTABLE="$<TARGET_FILE:hotpress>")
  if(T_DEAL_II)
    target_link_libraries(${name} PRIVATE hotpress_deal_ii)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}")
endfunction()

add_subdirectory(support)
add_subdirectory(common)
add_subdirectory(params)
add_subdirectory(material)
add_subdirectory(dem)
add_subdirectory(fem)
add_subdirectory(coupling)
add_subdirectory(scene)
add_subdirectory(run)
add_subdirectory(viz)
add_subdirectory(app)
