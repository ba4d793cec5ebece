#pragma once
// Small helpers shared by the GSL-backed parts of the verification layer.
//
// GSL's default error handler calls abort(). A library that reports errors as exceptions cannot
// allow that, so every GSL call made by this layer runs inside a ScopedGslErrorHandlerOff and checks
// the returned status with check_gsl(), which throws std::runtime_error naming the operation.
// The handler is process-global state: the guard restores the previous handler on exit, but two
// threads calling GSL through this layer at the same time would race on it (the verification layer
// is single-threaded).
#include <gsl/gsl_errno.h>

#include <string>

namespace slamsph::verification {

class ScopedGslErrorHandlerOff {
 public:
  ScopedGslErrorHandlerOff() : previous_(gsl_set_error_handler_off()) {}
  ~ScopedGslErrorHandlerOff() { gsl_set_error_handler(previous_); }
  ScopedGslErrorHandlerOff(const ScopedGslErrorHandlerOff&) = delete;
  ScopedGslErrorHandlerOff& operator=(const ScopedGslErrorHandlerOff&) = delete;

 private:
  gsl_error_handler_t* previous_;
};

// Throws std::runtime_error("<what>: GSL error <code> (<gsl_strerror>)") when status != GSL_SUCCESS.
void check_gsl(int status, const std::string& what);

}  // namespace slamsph::verification
