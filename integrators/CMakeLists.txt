# SUNDIALS adapters: the only code of dela that includes SUNDIALS headers.
dela_add_module(integrators
  SOURCES
    arkode_integrator.cpp
    butcher_tables.cpp
    cvode_integrator.cpp
    integrator_options.cpp
    kinsol_solver.cpp
    native_rk.cpp
    newton_linear_solver.cpp
    register.cpp
    threaded_vector.cpp
  LIBS
    SUNDIALS::arkode_shared SUNDIALS::cvode_shared SUNDIALS::kinsol_shared
    SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared
    SUNDIALS::sunmatrixsparse_shared SUNDIALS::sunlinsoldense_shared
    SUNDIALS::sunlinsolklu_shared SUNDIALS::sunlinsolspgmr_shared SUNDIALS::sunnonlinsolfixedpoint_shared
    SUNDIALS::sunnonlinsolnewton_shared dela_klu)

# The state vector's operations on the threads (threaded_vector.hpp).
if(OpenMP_CXX_FOUND)
  target_link_libraries(dela_integrators PRIVATE OpenMP::OpenMP_CXX)
endif()

# Distributed state (issue 15): SUNDIALS' parallel vector over the model's communicator.
if(DELA_MPI)
  target_link_libraries(dela_integrators PUBLIC dela_parallel SUNDIALS::nvecparallel_shared)
endif()
