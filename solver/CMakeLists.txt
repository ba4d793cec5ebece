# The WCSPH core. It knows nothing of verification or reference data.
file(GLOB SLAMSPH_SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(slamsph_solver STATIC ${SLAMSPH_SOLVER_SOURCES} ${SLAMSPH_VERSION_SOURCE})
add_dependencies(slamsph_solver slamsph_code_version)
target_include_directories(slamsph_solver PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(slamsph_solver
  PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX slamsph_tuning
  PRIVATE slamsph_warnings toml11::toml11 fmt::fmt hdf5::hdf5)
