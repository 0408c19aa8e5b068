dela_add_test(test_euler_geometry SOURCES test_geometry.cpp LABELS unit LIBS dela_fem)
dela_add_test(test_euler_rhs SOURCES test_rhs.cpp LABELS unit verification LIBS dela_euler)
dela_add_test(test_euler_integrators SOURCES test_integrators.cpp LABELS verification LIBS dela_euler)
dela_add_test(test_euler_cases SOURCES test_cases.cpp LABELS verification LIBS dela_euler)
if(OpenMP_CXX_FOUND)
  target_link_libraries(test_euler_rhs PRIVATE OpenMP::OpenMP_CXX)  # omp_set_num_threads
endif()
dela_add_test(test_euler_dissipation SOURCES test_dissipation.cpp LABELS unit LIBS dela_euler dela_fem)
if(OpenMP_CXX_FOUND)
  target_link_libraries(test_euler_dissipation PRIVATE OpenMP::OpenMP_CXX)  # the kernels' pragmas
endif()
dela_add_test(test_euler_steady SOURCES test_steady.cpp LABELS verification LIBS dela_euler)
dela_add_test(test_euler_moving SOURCES test_moving.cpp LABELS verification LIBS dela_euler dela_fem)
dela_add_test(test_euler_validation_cuts SOURCES test_validation_cuts.cpp LABELS unit LIBS dela_euler)
