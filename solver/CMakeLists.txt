# The TOML reading layer (toml_*.cpp) that case files, case metrics and suite results share; the
# verification library links it without linking the solver.
file(GLOB SLAMSPH_TOML_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/toml_*.cpp)
add_library(slamsph_toml STATIC ${SLAMSPH_TOML_SOURCES})
target_include_directories(slamsph_toml PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(slamsph_toml PUBLIC toml11::toml11 PRIVATE slamsph_warnings slamsph_tuning)

# The WCSPH core. It knows nothing of verification or reference data.
file(GLOB SLAMSPH_SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM SLAMSPH_SOLVER_SOURCES ${SLAMSPH_TOML_SOURCES})
add_library(slamsph_solver STATIC ${SLAMSPH_SOLVER_SOURCES} ${SLAMSPH_VERSION_SOURCE})
add_dependencies(slamsph_solver slamsph_code_version)
target_include_directories(slamsph_solver PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(slamsph_solver
  PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX slamsph_tuning
  PRIVATE slamsph_warnings slamsph_toml fmt::fmt hdf5::hdf5)

# The pair loops' per-particle sums (the force passes with L_i and the body load; the kernel
# sums and the other gradient passes) may be reassociated, so that GCC vectorises them as partial
# sums across a particle's neighbour list instead of one serial chain per sum: a thesis step takes
# about a quarter less time (reports/performance.md). The order is fixed by the binary, not by the
# thread count; the sums' last bits differ from the serial order's. These files hold the passes
# and nothing else: the equation of state and the integration (equal to the last bit wherever
# they are evaluated) are compiled without it.
set_source_files_properties(scheme_passes.cpp scheme_forces.cpp scheme_forces_presets.cpp
  PROPERTIES COMPILE_OPTIONS "-fassociative-math;-fno-signed-zeros")
