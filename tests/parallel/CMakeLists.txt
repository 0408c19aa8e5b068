dela_add_test(test_halo_plan SOURCES test_halo_plan.cpp LABELS unit LIBS dela_parallel)

# MPI tests: one executable run by mpiexec on 2 and 3 ranks (label mpi), only with DELA_MPI.
# OpenMPI refuses to run as root without its two opt-in variables (CI and setup run as root).
if(DELA_MPI)
  add_executable(test_mpi_halo test_mpi_halo.cpp mpi_test_main.cpp)
  target_link_libraries(test_mpi_halo PRIVATE dela_parallel GTest::gtest dela_warnings)
  add_executable(test_mpi_integrators test_mpi_integrators.cpp mpi_test_main.cpp)
  target_link_libraries(test_mpi_integrators PRIVATE dela_runner dela_parallel GTest::gtest dela_warnings)
  add_executable(test_mpi_euler test_mpi_euler.cpp mpi_test_main.cpp)
  target_link_libraries(test_mpi_euler PRIVATE dela_runner dela_euler dela_parallel GTest::gtest dela_warnings)
  foreach(t halo integrators euler)
    set_target_properties(test_mpi_${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
    foreach(np 2 3)
      add_test(NAME mpi_${t}_np${np}
               COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --oversubscribe
                       ${MPIEXEC_PREFLAGS} $<TARGET_FILE:test_mpi_${t}> ${MPIEXEC_POSTFLAGS})
      set_tests_properties(mpi_${t}_np${np} PROPERTIES LABELS "mpi" TIMEOUT 120
                           ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
    endforeach()
  endforeach()
endif()
