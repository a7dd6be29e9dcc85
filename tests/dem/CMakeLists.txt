# The contact laws and the contact kinematics against closed forms and hand
# computations; the engine (pairs, walls, threads,
# state restore); the specimen's size distributions and random numbers.
hotpress_add_gtest(test_dem_contact
  SOURCES contact/test_contact_laws.cc contact/test_contact_kinematics.cc contact/test_kelvin_voigt.cc
          contact/test_fast_math.cc contact/test_triple_overlap.cc
  LIBS hotpress_dem_contact LABELS unit)
hotpress_add_gtest(test_dem_engine SOURCES engine/test_dem_system.cc engine/test_neighbour_lists.cc engine/test_contact_kernels.cc engine/test_core_region.cc LIBS hotpress_dem LABELS unit)
hotpress_add_gtest(test_size_distribution SOURCES specimen/test_size_distribution.cc LIBS hotpress_dem LABELS unit)
# specimen files: each defect refused with the file and line
hotpress_add_gtest(test_specimen_file SOURCES specimen/test_specimen_file.cc LIBS hotpress_dem LABELS unit)
