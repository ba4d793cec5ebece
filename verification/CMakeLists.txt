# The verification layer's library: reference curves and their search path, interpolation, error
# norms, convergence fits, Richardson/GCI, verdicts, case metrics and closed-form wedge theory.
# It needs nothing from solver/ and must not link or include it.
file(GLOB SLAMSPH_VERIFICATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(slamsph_verification STATIC ${SLAMSPH_VERIFICATION_SOURCES})

# Code includes "verification/norms.hpp": the include directory is the repository root (the
# parent of this directory, which is also correct when this directory is added from elsewhere).
get_filename_component(SLAMSPH_VERIFICATION_REPO_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/.." ABSOLUTE)
target_include_directories(slamsph_verification PUBLIC ${SLAMSPH_VERIFICATION_REPO_ROOT})
# First entry of the reference search path: the project's own reference_data/.
target_compile_definitions(slamsph_verification PRIVATE
  SLAMSPH_REFERENCE_DATA_DIR="${SLAMSPH_VERIFICATION_REPO_ROOT}/reference_data")
target_link_libraries(slamsph_verification
  PUBLIC slamsph_tuning
  PRIVATE slamsph_warnings GSL::gsl fmt::fmt toml11::toml11)
