#pragma once
// What the run file's writer, XDMF writer and reader share of the HDF5 C API: identifiers that
// close themselves, errors that become RunFileError with HDF5's own innermost message, and the
// few attribute and dataset writes the layout needs. Internal to the run file's sources.
#include <hdf5.h>

#include <string>
#include <utility>

#include "solver/run_file.hpp"

namespace slamsph::hdf5 {

// Switches HDF5's automatic error-stack printing off for one scope and restores it after, so that
// failures surface only as exceptions. Every public call of the run file holds one.
class ErrorSilencer {
 public:
  ErrorSilencer() noexcept;
  ~ErrorSilencer();
  ErrorSilencer(const ErrorSilencer&) = delete;
  ErrorSilencer& operator=(const ErrorSilencer&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
  bool restore_ = false;
};

// Owns one HDF5 identifier and closes it with the matching H5?close.
class Hid {
 public:
  using Closer = herr_t (*)(hid_t);
  Hid() = default;
  Hid(hid_t id, Closer closer) noexcept : id_(id), closer_(closer) {}
  Hid(const Hid&) = delete;
  Hid& operator=(const Hid&) = delete;
  Hid(Hid&& other) noexcept
      : id_(std::exchange(other.id_, H5I_INVALID_HID)), closer_(other.closer_) {}
  Hid& operator=(Hid&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, H5I_INVALID_HID);
      closer_ = other.closer_;
    }
    return *this;
  }
  ~Hid() { reset(); }

  hid_t get() const noexcept { return id_; }
  void reset() noexcept {
    if (id_ >= 0 && closer_ != nullptr) closer_(id_);
    id_ = H5I_INVALID_HID;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

// A failure that is ours, not HDF5's: "run file '<path>': <what>".
[[noreturn]] void fail_plain(const std::string& path, const std::string& what);
// A failed HDF5 call: adds HDF5's own message (and clears its error stack).
[[noreturn]] void fail(const std::string& path, const std::string& what);
Hid checked(hid_t id, Hid::Closer closer, const std::string& path, const std::string& what);
void check(herr_t status, const std::string& path, const std::string& what);

// A variable-length UTF-8 string type.
Hid utf8_string_type(const std::string& path);

// Writes an attribute on `loc` of dataspace `space`, replacing an existing one of that name.
void write_attribute(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type,
                     hid_t space, const void* value, const std::string& path);
// The same with a scalar dataspace.
void write_scalar_attribute(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type,
                            const void* value, const std::string& path);
void write_string_attribute(hid_t loc, const std::string& name, const std::string& value,
                            const std::string& path);

Hid create_group(hid_t loc, const char* name, hid_t gcpl, const std::string& path);

// Creates a contiguous 1-D dataset of n elements in `group` and writes `data` into it.
void write_array(hid_t group, const std::string& group_name, const char* name, hid_t file_type,
                 hid_t mem_type, std::size_t n, const void* data, const std::string& path);

}  // namespace slamsph::hdf5
