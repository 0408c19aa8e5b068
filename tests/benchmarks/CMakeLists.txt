# Performance programs (not tests): every tests/benchmarks/*.cpp becomes build/bin/bench_<name>.
# They print throughputs and ratios against a baseline measured in the same invocation.
# A benchmark whose name starts with a module left out by DELA_SKIP is left out too.
file(GLOB _bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(_src ${_bench_sources})
  get_filename_component(_name ${_src} NAME_WE)
  dela_skipped(${_name} _skip)
  if(_skip)
    continue()
  endif()
  # *_mpi_* benchmarks run under mpirun and need the MPI build (-DDELA_MPI=ON).
  if(_name MATCHES "_mpi_" AND NOT DELA_MPI)
    continue()
  endif()
  add_executable(bench_${_name} ${_src})
  target_link_libraries(bench_${_name} PRIVATE dela_runner dela_warnings)
endforeach()
