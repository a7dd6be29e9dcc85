# The particle engine. Eigen and OpenMP only, never deal.II (ARCHITECTURE.md):
#   contact/   the contact laws, pure functions of a contact's inputs
#              (header-only: hotpress_dem_contact)
#   engine/    particles, neighbour search, walls, integration, servo,
#              measurements (hotpress_dem)
#   specimen/  specimen files, size distributions, the generator (hotpress_dem)
add_library(hotpress_dem_contact INTERFACE)
target_include_directories(hotpress_dem_contact INTERFACE ${PROJECT_SOURCE_DIR})

add_library(hotpress_dem
  engine/particles.cc
  engine/walls.cc
  engine/dem_system.cc
  engine/pair_forces.cc
  engine/pair_kernel.cc
  engine/wall_kernel.cc
  engine/wall_forces.cc
  engine/integration.cc
  engine/time_step.cc
  engine/dem_state.cc
  engine/neighbor_search.cc
  engine/measurements.cc
  engine/core_region.cc
  engine/mass_conservation.cc
  engine/triple_kernel.cc
  specimen/specimen.cc
  specimen/specimen_generator.cc
  specimen/size_distribution.cc
)
target_include_directories(hotpress_dem PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hotpress_dem PUBLIC hotpress_dem_contact hotpress_material hotpress_common
  Eigen3::Eigen OpenMP::OpenMP_CXX)
target_compile_options(hotpress_dem PRIVATE ${HOTPRESS_WARNINGS} ${HOTPRESS_FAST_FLAGS})
# z += v dt of the punch faces rounds the product and the sum separately, as
# the callers did before the engine moved the faces (engine/walls.cc).
set_source_files_properties(engine/walls.cc PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# The contact kernel runs on vector registers: no errno or trap semantics to
# keep its square roots and selects scalar, and no FMA contraction, so that
# its vector body and scalar remainder round alike (results independent of
# the thread count; engine/pair_kernel.cc). The compiler's report of the
# loops it vectorised goes to pair_kernel.vec.txt in the build directory.
# (-Wno-maybe-uninitialized: GCC 12's own AVX-512 intrinsics warn about the
# undefined vector they start from, __Y in avx512fintrin.h, GCC bug 105593.)
set_source_files_properties(engine/pair_kernel.cc PROPERTIES COMPILE_OPTIONS
  "-ffp-contract=off;-fno-math-errno;-fno-trapping-math;-Wno-maybe-uninitialized;-fopt-info-vec-optimized=${CMAKE_BINARY_DIR}/pair_kernel.vec.txt")
set_source_files_properties(engine/wall_kernel.cc PROPERTIES COMPILE_OPTIONS
  "-ffp-contract=off;-fno-math-errno;-fno-trapping-math;-fopt-info-vec-optimized=${CMAKE_BINARY_DIR}/wall_kernel.vec.txt")
set_source_files_properties(engine/triple_kernel.cc PROPERTIES COMPILE_OPTIONS
  "-ffp-contract=off;-fno-math-errno;-fno-trapping-math;-fopt-info-vec-optimized=${CMAKE_BINARY_DIR}/triple_kernel.vec.txt")
