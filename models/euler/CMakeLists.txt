# Galerkin P1 finite-element Euler fluid on moving triangle/tetrahedron meshes
# (Seber & Bendiksen 2008, Sec. II.B).
dela_add_module(euler
  SOURCES boundary_conditions.cpp mesh_motion.cpp initial_conditions.cpp euler_model.cpp
          euler_rhs.cpp residual_smoothing.cpp euler_config.cpp euler_output.cpp symmetry.cpp euler_transient.cpp harmonic_fit.cpp euler_steady.cpp
          euler_mesh_study.cpp steady_checkpoint.cpp distributed_mesh.cpp distributed_transient.cpp distributed_steady.cpp
          register.cpp
  LIBS dela_fem dela_parallel)
target_compile_definitions(dela_euler PRIVATE DELA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
if(OpenMP_CXX_FOUND)
  target_link_libraries(dela_euler PRIVATE OpenMP::OpenMP_CXX)
endif()
# Distributed runs (issue 15): the model on a METIS partition with MPI halo exchanges.
if(DELA_MPI)
  target_sources(dela_euler PRIVATE distributed_model.cpp distributed_config.cpp distributed_output.cpp)
endif()
