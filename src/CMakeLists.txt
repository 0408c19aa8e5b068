# dela_core: state layout, Model interface, config, errors, output, transient driver.
# Depends on nothing of dela; models and integrators depend on it.
add_library(dela_core STATIC
  core/coalescence.cpp
  core/config.cpp
  core/field_series.cpp
  core/interrupt.cpp
  core/model.cpp
  core/output.cpp
  core/plot.cpp
  core/registry.cpp
  core/sweep.cpp
  core/transient.cpp)
target_include_directories(dela_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dela_core PUBLIC Eigen3::Eigen Boost::program_options Threads::Threads
                      PRIVATE dela_warnings)
target_compile_definitions(dela_core PRIVATE
  DELA_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  DELA_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/core/plot_xy.py")

# dela_fem: finite-element utilities shared by models (quadrature, shape functions, meshes,
# sparse assembly, VTU output). Every .cpp in src/fem/ belongs to it.
file(GLOB _fem_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fem/*.cpp)
if(_fem_sources)
  add_library(dela_fem STATIC ${_fem_sources})
  target_include_directories(dela_fem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(dela_fem PUBLIC dela_core PRIVATE dela_warnings)
  # The fluid's geometry loops (p1_geometry.cpp) are OpenMP-parallel.
  if(OpenMP_CXX_FOUND)
    target_link_libraries(dela_fem PRIVATE OpenMP::OpenMP_CXX)
  endif()
else()
  add_library(dela_fem INTERFACE)
  target_link_libraries(dela_fem INTERFACE dela_core)
endif()

# dela_parallel: what a distributed run needs (issue 15). The halo plan (which nodes a rank owns,
# which it ghosts, what it exchanges) is plain code and always built; the MPI communicator and
# the METIS partition only with -DDELA_MPI=ON (Debian libopenmpi-dev, libmetis-dev).
add_library(dela_parallel STATIC parallel/halo_plan.cpp)
target_include_directories(dela_parallel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dela_parallel PRIVATE dela_warnings)
if(DELA_MPI)
  target_sources(dela_parallel PRIVATE parallel/communicator.cpp parallel/collective.cpp parallel/metis_partition.cpp
                 parallel/world.cpp)
  target_link_libraries(dela_parallel PUBLIC MPI::MPI_CXX ${METIS_LIBRARY})
  target_include_directories(dela_parallel PUBLIC ${METIS_INCLUDE_DIR})
  target_compile_definitions(dela_parallel PUBLIC DELA_MPI=1)
endif()
