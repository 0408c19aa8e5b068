dela_add_test(test_halo_plan SOURCES test_halo_plan.cpp LABELS unit LIBS dela_parallel)
dela_add_test(test_checkpoint_piece SOURCES test_checkpoint_piece.cpp LABELS unit)
dela_add_test(test_local_setup SOURCES test_local_setup.cpp LABELS unit LIBS dela_euler)
dela_add_test(test_steady_interrupt SOURCES test_steady_interrupt.cpp LABELS unit LIBS dela_coupled)
dela_add_test(test_gmres SOURCES test_gmres.cpp LABELS verification)

# MPI tests: one executable run by mpiexec on 2 and 3 ranks (label mpi), only with DELA_MPI.
# OpenMPI refuses to run as root without its two opt-in variables (CI and setup run as root).
if(DELA_MPI)
  add_executable(test_mpi_halo test_mpi_halo.cpp mpi_test_main.cpp)
  target_link_libraries(test_mpi_halo PRIVATE dela_parallel GTest::gtest dela_warnings)
  add_executable(test_mpi_integrators test_mpi_integrators.cpp mpi_test_main.cpp)
  target_link_libraries(test_mpi_integrators PRIVATE dela_runner dela_parallel GTest::gtest dela_warnings)
  add_executable(test_mpi_euler test_mpi_euler.cpp mpi_test_main.cpp)
  target_link_libraries(test_mpi_euler PRIVATE dela_runner dela_euler dela_parallel GTest::gtest dela_warnings)
  add_executable(test_mpi_coupled test_mpi_coupled.cpp mpi_test_main.cpp)
  target_link_libraries(test_mpi_coupled PRIVATE dela_runner dela_coupled dela_parallel GTest::gtest dela_warnings)
  target_compile_definitions(test_mpi_coupled PRIVATE DELA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  foreach(t halo integrators euler coupled)
    set_target_properties(test_mpi_${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
    foreach(np 2 3)
      add_test(NAME mpi_${t}_np${np}
               COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --oversubscribe
                       ${MPIEXEC_PREFLAGS} $<TARGET_FILE:test_mpi_${t}> ${MPIEXEC_POSTFLAGS})
      set_tests_properties(mpi_${t}_np${np} PROPERTIES LABELS "mpi" TIMEOUT 120
                           ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
    endforeach()
  endforeach()
  # `mpirun -np N dela run` of Euler cases against the serial run (files, numbers, bad input).
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND)
    foreach(np 2 3)
      add_test(NAME mpi_dela_run_np${np}
               COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mpi_run_compare.py $<TARGET_FILE:dela>
                       ${MPIEXEC_EXECUTABLE} ${np} ${CMAKE_SOURCE_DIR}/input/euler_wedge.cfg
                       ${CMAKE_BINARY_DIR}/tests/mpi_dela_run_np${np} --case.analysis=euler.transient
                       --run.t_end=0.05 --run.output_dt=0.025 --integrator.dt=0.001
               WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
      set_tests_properties(mpi_dela_run_np${np} PROPERTIES LABELS "mpi" TIMEOUT 300)
      # euler.steady on ranks: a converged run stops at the serial iteration with the serial
      # files (flow.pvtu pieces holding every serial cell once); 40 pseudo-steps with consistent
      # mass and residual smoothing (both exchange inside the step) stop at max_iterations
      # (exit 2 on both) with the serial summary to 1e-12.
      add_test(NAME mpi_steady_np${np}
               COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mpi_run_compare.py $<TARGET_FILE:dela>
                       ${MPIEXEC_EXECUTABLE} ${np} ${CMAKE_SOURCE_DIR}/input/euler_wedge.cfg
                       ${CMAKE_BINARY_DIR}/tests/mpi_steady_np${np} --euler_mesh.h=0.1
                       --euler_steady.residual_drop=1e-3 --euler.vtu=pieces
               WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
      add_test(NAME mpi_steady_smoothed_np${np}
               COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mpi_run_compare.py $<TARGET_FILE:dela>
                       ${MPIEXEC_EXECUTABLE} ${np} ${CMAKE_SOURCE_DIR}/input/euler_wedge.cfg
                       ${CMAKE_BINARY_DIR}/tests/mpi_steady_smoothed_np${np} --euler_mesh.h=0.1
                       --euler_steady.max_iterations=40 --euler_steady.residual_drop=1e-12 --euler.mass=consistent
                       --euler_steady.irs_epsilon=0.5 --euler_steady.irs_sweeps=2 --integrator.cfl=2.5
               WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
      set_tests_properties(mpi_steady_np${np} mpi_steady_smoothed_np${np} PROPERTIES LABELS "mpi" TIMEOUT 300)
      # The coupled model on ranks: the coarse panel case cut short, fixed-step native scheme,
      # with field frames (fields/, the .pvd series, flow.vtu and plate.vtu written by rank 0).
      add_test(NAME mpi_coupled_run_np${np}
               COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mpi_run_compare.py $<TARGET_FILE:dela>
                       ${MPIEXEC_EXECUTABLE} ${np} ${CMAKE_SOURCE_DIR}/input/coupled_panel_euler.cfg
                       ${CMAKE_BINARY_DIR}/tests/mpi_coupled_run_np${np} --run.t_end=0.004 --run.output_dt=0.001
                       --run.fields_dt=0.002 --integrator.method=multistage --integrator.table=SEBER_BENDIKSEN_4STAGE --integrator.dt=1e-4
               WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
      # The case's own adaptive Dormand-Prince (global error norms: the ranks step together).
      add_test(NAME mpi_coupled_adaptive_np${np}
               COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mpi_run_compare.py $<TARGET_FILE:dela>
                       ${MPIEXEC_EXECUTABLE} ${np} ${CMAKE_SOURCE_DIR}/input/coupled_panel_euler.cfg
                       ${CMAKE_BINARY_DIR}/tests/mpi_coupled_adaptive_np${np} --run.t_end=0.02
               WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
      add_test(NAME mpi_coupled_restart_np${np}
               COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mpi_restart.py $<TARGET_FILE:dela>
                       ${MPIEXEC_EXECUTABLE} ${np} ${CMAKE_SOURCE_DIR}/input/coupled_panel_euler.cfg
                       ${CMAKE_BINARY_DIR}/tests/mpi_coupled_restart_np${np} --run.output_dt=0.01
                       --integrator.method=multistage --integrator.table=SEBER_BENDIKSEN_4STAGE --integrator.dt=2e-4
               WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
      # IMEX (the structure implicit on rank 0, KLU on each rank's block, global Newton norms)
      # against the serial IMEX run, and its restart on N ranks against the uninterrupted run.
      add_test(NAME mpi_coupled_imex_np${np}
               COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mpi_run_compare.py $<TARGET_FILE:dela>
                       ${MPIEXEC_EXECUTABLE} ${np} ${CMAKE_SOURCE_DIR}/input/coupled_panel_euler.cfg
                       ${CMAKE_BINARY_DIR}/tests/mpi_coupled_imex_np${np} --run.t_end=0.01 --run.output_dt=0.002
                       --integrator.method=imex --integrator.table=ARKODE_ARK436L2SA_DIRK_6_3_4 --integrator.linear_solver=klu
               WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
      add_test(NAME mpi_coupled_imex_restart_np${np}
               COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mpi_restart.py $<TARGET_FILE:dela>
                       ${MPIEXEC_EXECUTABLE} ${np} ${CMAKE_SOURCE_DIR}/input/coupled_panel_euler.cfg
                       ${CMAKE_BINARY_DIR}/tests/mpi_coupled_imex_restart_np${np} --run.output_dt=0.01
                       --integrator.method=imex --integrator.table=ARKODE_ARK436L2SA_DIRK_6_3_4 --integrator.linear_solver=klu
               WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
      # The fully implicit methods on ranks, matrix-free (linear_solver = gmres: SPGMR with the
      # integrator's difference-quotient J v on the parallel vector; dirk preconditioned by the
      # structure block's KLU on each rank), and IMEX with the dense solver of each rank's block.
      add_test(NAME mpi_coupled_dirk_gmres_np${np}
               COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mpi_run_compare.py $<TARGET_FILE:dela>
                       ${MPIEXEC_EXECUTABLE} ${np} ${CMAKE_SOURCE_DIR}/input/coupled_panel_euler.cfg
                       ${CMAKE_BINARY_DIR}/tests/mpi_coupled_dirk_gmres_np${np} --run.t_end=0.004 --run.output_dt=0.002
                       --integrator.method=dirk --integrator.table=ARKODE_SDIRK_5_3_4 --integrator.linear_solver=gmres
                       --integrator.preconditioner=model
               WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
      add_test(NAME mpi_coupled_bdf_gmres_np${np}
               COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mpi_run_compare.py $<TARGET_FILE:dela>
                       ${MPIEXEC_EXECUTABLE} ${np} ${CMAKE_SOURCE_DIR}/input/coupled_panel_euler.cfg
                       ${CMAKE_BINARY_DIR}/tests/mpi_coupled_bdf_gmres_np${np} --run.t_end=0.004 --run.output_dt=0.002
                       --integrator.method=cvode-bdf --integrator.linear_solver=gmres
               WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
      add_test(NAME mpi_coupled_imex_dense_np${np}
               COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mpi_run_compare.py $<TARGET_FILE:dela>
                       ${MPIEXEC_EXECUTABLE} ${np} ${CMAKE_SOURCE_DIR}/input/coupled_panel_euler.cfg
                       ${CMAKE_BINARY_DIR}/tests/mpi_coupled_imex_dense_np${np} --run.t_end=0.01 --run.output_dt=0.002
                       --integrator.method=imex --integrator.table=ARKODE_ARK436L2SA_DIRK_6_3_4 --integrator.linear_solver=dense
               WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
      set_tests_properties(mpi_coupled_dirk_gmres_np${np} mpi_coupled_bdf_gmres_np${np} mpi_coupled_imex_dense_np${np}
                           PROPERTIES LABELS "mpi" TIMEOUT 300)
      # The ONERA M6 plate wing (closed wall on both plate sides, fairing offsets, symmetry
      # plane, symmetric dissipation) on a coarse mesh (890 nodes), cut short, fixed-step native
      # scheme (its own adaptive IMEX turns the fluid's round-off, 1e-12 of the rhs, into 4e-10
      # of the small strain-energy column by t = 2e-4: test_mpi_coupled checks its two parts).
      add_test(NAME mpi_coupled_wing_np${np}
               COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mpi_run_compare.py $<TARGET_FILE:dela>
                       ${MPIEXEC_EXECUTABLE} ${np} ${CMAKE_SOURCE_DIR}/input/coupled_m6_plate_wing.cfg
                       ${CMAKE_BINARY_DIR}/tests/mpi_coupled_wing_np${np} --euler_mesh.h=4 --coupled_wing.far_field=8
                       --run.t_end=2e-4 --run.output_dt=1e-4
                       --integrator.method=multistage --integrator.table=SEBER_BENDIKSEN_4STAGE --integrator.dt=4e-6
               WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
      # The same wing with the strong symmetry condition (euler/symmetry.hpp) at its root.
      add_test(NAME mpi_coupled_wing_strong_symmetry_np${np}
               COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mpi_run_compare.py $<TARGET_FILE:dela>
                       ${MPIEXEC_EXECUTABLE} ${np} ${CMAKE_SOURCE_DIR}/input/coupled_m6_plate_wing.cfg
                       ${CMAKE_BINARY_DIR}/tests/mpi_coupled_wing_strong_symmetry_np${np} --euler_mesh.h=4
                       --coupled_wing.far_field=8 --coupled.strong_symmetry=true --run.t_end=2e-4 --run.output_dt=1e-4
                       --integrator.method=multistage --integrator.table=SEBER_BENDIKSEN_4STAGE --integrator.dt=4e-6
               WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
      # coupled.start = steady on ranks: the panel loaded by 1 % over p_inf below the plate,
      # relaxed to 5e-2 (the serial march's pseudo-steps, global norms), then 1e-3 s of the run.
      add_test(NAME mpi_coupled_steady_np${np}
               COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mpi_run_compare.py $<TARGET_FILE:dela>
                       ${MPIEXEC_EXECUTABLE} ${np} ${CMAKE_SOURCE_DIR}/input/coupled_panel_euler.cfg
                       ${CMAKE_BINARY_DIR}/tests/mpi_coupled_steady_np${np} --run.t_end=0.001 --run.output_dt=0.0005
                       --coupled.start=steady --coupled.lower_pressure=1.01 --coupled.steady_tolerance=5e-2
               WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
      # The same with the quasi-static structure (its rates from K0^-1 (F - f(q)) on rank 0).
      add_test(NAME mpi_coupled_steady_static_np${np}
               COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mpi_run_compare.py $<TARGET_FILE:dela>
                       ${MPIEXEC_EXECUTABLE} ${np} ${CMAKE_SOURCE_DIR}/input/coupled_panel_euler.cfg
                       ${CMAKE_BINARY_DIR}/tests/mpi_coupled_steady_static_np${np} --run.t_end=0.001
                       --run.output_dt=0.0005 --coupled.start=steady --coupled.lower_pressure=1.01
                       --coupled.steady_tolerance=5e-2 --coupled.steady_structure=static
               WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
      # A periodic fluid mesh in the coupled model (the panel under a span-periodic box: one
      # fluid dof, two mesh nodes; the node-level exchange): against serial, and its restart.
      add_test(NAME mpi_coupled_periodic_np${np}
               COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mpi_run_compare.py $<TARGET_FILE:dela>
                       ${MPIEXEC_EXECUTABLE} ${np} ${CMAKE_CURRENT_SOURCE_DIR}/coupled_periodic_box.cfg
                       ${CMAKE_BINARY_DIR}/tests/mpi_coupled_periodic_np${np}
               WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
      add_test(NAME mpi_coupled_periodic_restart_np${np}
               COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mpi_restart.py $<TARGET_FILE:dela>
                       ${MPIEXEC_EXECUTABLE} ${np} ${CMAKE_CURRENT_SOURCE_DIR}/coupled_periodic_box.cfg
                       ${CMAKE_BINARY_DIR}/tests/mpi_coupled_periodic_restart_np${np} --run.output_dt=0.01
               WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
      set_tests_properties(mpi_coupled_periodic_np${np} mpi_coupled_periodic_restart_np${np}
                           PROPERTIES LABELS "mpi" TIMEOUT 300)
      # SIGINT to the last rank only of a long euler.steady run: every rank stops at one iteration.
      add_test(NAME mpi_steady_interrupt_np${np}
               COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mpi_interrupt.py $<TARGET_FILE:dela>
                       ${MPIEXEC_EXECUTABLE} ${np} ${CMAKE_SOURCE_DIR}/input/euler_wedge.cfg
                       ${CMAKE_BINARY_DIR}/tests/mpi_steady_interrupt_np${np} --euler_mesh.h=0.05
                       --euler_steady.max_iterations=1000000 --euler_steady.residual_drop=1e-15
               WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
      # The same for a transient run (the driver agrees the signal between its advance calls).
      add_test(NAME mpi_transient_interrupt_np${np}
               COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mpi_interrupt.py $<TARGET_FILE:dela>
                       ${MPIEXEC_EXECUTABLE} ${np} ${CMAKE_SOURCE_DIR}/input/euler_wedge.cfg
                       ${CMAKE_BINARY_DIR}/tests/mpi_transient_interrupt_np${np} --case.analysis=euler.transient
                       --euler_mesh.h=0.05 --run.t_end=1e4 --run.output_dt=0.01 --integrator.dt=0.001
                       --integrator.max_steps=100000000
               WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
      set_tests_properties(mpi_steady_interrupt_np${np} mpi_transient_interrupt_np${np} PROPERTIES LABELS "mpi" TIMEOUT 200)
      set_tests_properties(mpi_coupled_run_np${np} mpi_coupled_adaptive_np${np} mpi_coupled_restart_np${np}
                           mpi_coupled_imex_np${np} mpi_coupled_imex_restart_np${np} mpi_coupled_wing_np${np}
                           mpi_coupled_wing_strong_symmetry_np${np}
                           mpi_coupled_steady_np${np} mpi_coupled_steady_static_np${np} PROPERTIES LABELS "mpi" TIMEOUT 300)
      # Per-rank checkpoints: a restart on N ranks equals the uninterrupted N-rank run (bit for
      # bit, fixed-step multistage scheme), and a checkpoint of another rank count is refused.
      add_test(NAME mpi_restart_np${np}
               COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mpi_restart.py $<TARGET_FILE:dela>
                       ${MPIEXEC_EXECUTABLE} ${np} ${CMAKE_SOURCE_DIR}/input/euler_wedge.cfg
                       ${CMAKE_BINARY_DIR}/tests/mpi_restart_np${np} --case.analysis=euler.transient
                       --run.output_dt=0.01 --integrator.dt=0.001
               WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
      set_tests_properties(mpi_restart_np${np} PROPERTIES LABELS "mpi" TIMEOUT 300)
    endforeach()
  endif()
endif()
