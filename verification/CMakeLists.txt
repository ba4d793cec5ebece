# The verification layer's library: reference curves and their search path, interpolation, error
# norms, convergence fits, Richardson/GCI, verdicts, case metrics and closed-form wedge theory.
# Of solver/ it links only the TOML reading layer (slamsph_toml), never the solver itself.
# One folder a concept: metrics/ (norms, convergence, verdicts, the metric book), references/
# (curves, their search path, interpolation), theory/ (Wagner, MLM, momentum theory) and report/
# (the results model, figures, Markdown, HTML). The suites (suites/) are a library of their own.
set(SLAMSPH_VERIFICATION_SOURCES)
foreach(concept metrics references theory report)
  file(GLOB concept_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${concept}/*.cpp)
  list(APPEND SLAMSPH_VERIFICATION_SOURCES ${concept_sources})
endforeach()
add_library(slamsph_verification STATIC ${SLAMSPH_VERIFICATION_SOURCES})

# Code includes "verification/metrics/norms.hpp": the include directory is the repository root (the
# parent of this directory, which is also correct when this directory is added from elsewhere).
get_filename_component(SLAMSPH_VERIFICATION_REPO_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/.." ABSOLUTE)
target_include_directories(slamsph_verification PUBLIC ${SLAMSPH_VERIFICATION_REPO_ROOT})
# First entry of the reference search path: the project's own reference_data/.
target_compile_definitions(slamsph_verification PRIVATE
  SLAMSPH_REFERENCE_DATA_DIR="${SLAMSPH_VERIFICATION_REPO_ROOT}/reference_data")
target_link_libraries(slamsph_verification
  PUBLIC slamsph_tuning
  PRIVATE slamsph_warnings GSL::gsl fmt::fmt slamsph_toml)
