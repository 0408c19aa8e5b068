# dela_runner: run_case, the module registration list and the research tools; links every
# module. The executable build/bin/dela is a thin command-line layer over it.
get_property(_modules GLOBAL PROPERTY DELA_MODULES)
set(DELA_MODULE_DECLS "")
set(DELA_MODULE_CALLS "")
set(_module_libs "")
foreach(m ${_modules})
  string(APPEND DELA_MODULE_DECLS "void register_module_${m}(Registry&);\n")
  string(APPEND DELA_MODULE_CALLS "    r.begin_module(\"${m}\");\n    register_module_${m}(r);\n")
  list(APPEND _module_libs dela_${m})
endforeach()
configure_file(register_modules.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/register_modules.cpp @ONLY)

add_custom_target(dela_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/git_revision.hpp -P ${CMAKE_CURRENT_SOURCE_DIR}/git_revision.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/git_revision.hpp)

add_library(dela_runner STATIC
  case_runner.cpp
  distributed_run.cpp
  tool_common.cpp
  tool_compare.cpp
  tool_convergence.cpp
  tool_neutral_point.cpp
  tool_report.cpp
  tool_spectrum.cpp
  tool_stable_step.cpp
  tool_validate.cpp
  tool_validate_rows.cpp
  tool_work_precision.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/register_modules.cpp)
target_include_directories(dela_runner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(dela_runner dela_git_revision)
target_link_libraries(dela_runner PUBLIC dela_core dela_parallel ${_module_libs} PRIVATE dela_warnings)
target_compile_definitions(dela_runner PUBLIC DELA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_compile_definitions(dela_runner PRIVATE
  DELA_CXX_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
  DELA_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

add_executable(dela main.cpp)
target_link_libraries(dela PRIVATE dela_runner dela_warnings)
