// The HDF5 run file and its XDMF description. See run_file.hpp for the layout.
//
// Implementation notes:
// - HDF5 C API only. Every identifier is owned by a Hid, which closes it; every failure becomes a
//   RunFileError naming the file, the operation and HDF5's own innermost message. HDF5's automatic
//   error printing is switched off for the duration of each public call (and restored after), so
//   failures surface only as exceptions.
// - The file is created with library-version bounds [1.8, 1.10]: the 1.8 object-header format gives
//   dense attribute storage (no 64 KiB limit on an object's attributes), 1.10 gives virtual datasets
//   (below), and pinning the upper bound keeps the file readable by any HDF5 >= 1.10 whichever
//   library version wrote it. String attributes are scalar variable-length UTF-8 strings; their
//   bytes live in the global heap, so a case text of hundreds of KiB is fine.
// - HDF5's default file locking is kept: while a run is writing, another process can open the file
//   only with HDF5_USE_FILE_LOCKING=FALSE in its environment (and may then see data up to the last
//   flush: after each snapshot and status change). In this process, RunFileReader can read a file
//   that a RunFile still holds open; it sees what has been flushed.
// - XDMF, checked with ParaView 5.11's three XDMF readers (XDMF Reader, Xdmf3ReaderS/T):
//   * Geometry is "XY" from one n x 2 array, /xdmf/xy_<NNNNNN>: an HDF5 virtual dataset whose two
//     columns map onto /snapshots/<NNNNNN>/x and /y, so no coordinate is stored twice. (Geometry
//     "X_Y" with the two arrays directly works in the XDMF 2 reader but crashes ParaView's XDMF 3
//     readers, and so does a JOIN function.)
//   * Polyvertex topology with an explicit connectivity array 0..n-1, stored once per distinct
//     particle count as /xdmf/connectivity_<n>: the XDMF 2 reader would default it, but the XDMF 3
//     readers make no cells without it.
#include "solver/run_file.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <limits>
#include <set>
#include <sstream>
#include <utility>

namespace slamsph {
namespace {

constexpr std::size_t kSeriesBlockRows = 1024;  // rows buffered before a write
constexpr hsize_t kSeriesChunkRows = 1024;      // chunk size of the series datasets (8 KiB)

// Switches HDF5's automatic error-stack printing off for one scope and restores it after.
class ErrorSilencer {
 public:
  ErrorSilencer() noexcept {
    restore_ = H5Eget_auto2(H5E_DEFAULT, &func_, &data_) >= 0;
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~ErrorSilencer() {
    if (restore_) H5Eset_auto2(H5E_DEFAULT, func_, data_);
  }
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

herr_t keep_innermost(unsigned n, const H5E_error2_t* err, void* data) {
  if (n == 0 && err != nullptr && err->desc != nullptr) {
    *static_cast<std::string*>(data) = err->desc;
  }
  return 0;
}

// The most specific message on HDF5's error stack (then clears the stack).
std::string hdf5_detail() {
  std::string detail;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, keep_innermost, &detail);
  H5Eclear2(H5E_DEFAULT);
  return detail;
}

std::string prefix(const std::string& path) { return "run file '" + path + "': "; }

// A failure that is ours, not HDF5's.
[[noreturn]] void fail_plain(const std::string& path, const std::string& what) {
  throw RunFileError(prefix(path) + what);
}

// A failed HDF5 call: adds HDF5's own message.
[[noreturn]] void fail(const std::string& path, const std::string& what) {
  std::string message = prefix(path) + what;
  const std::string detail = hdf5_detail();
  if (!detail.empty()) message += " (HDF5: " + detail + ")";
  throw RunFileError(message);
}

Hid checked(hid_t id, Hid::Closer closer, const std::string& path, const std::string& what) {
  if (id < 0) fail(path, what);
  return Hid(id, closer);
}

void check(herr_t status, const std::string& path, const std::string& what) {
  if (status < 0) fail(path, what);
}

Hid utf8_string_type(const std::string& path) {
  Hid type = checked(H5Tcopy(H5T_C_S1), H5Tclose, path, "cannot copy the string datatype");
  check(H5Tset_size(type.get(), H5T_VARIABLE), path, "cannot make a variable-length string type");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), path, "cannot set the UTF-8 character set");
  return type;
}

// Writes one scalar attribute on `loc`, replacing an existing one of that name.
void write_scalar_attribute(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type,
                            const void* value, const std::string& path) {
  if (name.empty()) fail_plain(path, "attribute name is empty");
  const htri_t exists = H5Aexists(loc, name.c_str());
  if (exists < 0) fail(path, "cannot look up attribute '" + name + "'");
  if (exists > 0) {
    check(H5Adelete(loc, name.c_str()), path, "cannot delete attribute '" + name + "' to overwrite it");
  }
  Hid space = checked(H5Screate(H5S_SCALAR), H5Sclose, path, "cannot create a scalar dataspace");
  Hid acpl = checked(H5Pcreate(H5P_ATTRIBUTE_CREATE), H5Pclose, path,
                     "cannot create an attribute property list");
  check(H5Pset_char_encoding(acpl.get(), H5T_CSET_UTF8), path, "cannot set UTF-8 attribute names");
  Hid attr = checked(H5Acreate2(loc, name.c_str(), file_type, space.get(), acpl.get(), H5P_DEFAULT),
                     H5Aclose, path, "cannot create attribute '" + name + "'");
  check(H5Awrite(attr.get(), mem_type, value), path, "cannot write attribute '" + name + "'");
}

void write_string_attribute(hid_t loc, const std::string& name, const std::string& value,
                            const std::string& path) {
  if (value.find('\0') != std::string::npos) {
    fail_plain(path, "string attribute '" + name + "' contains a NUL character");
  }
  Hid type = utf8_string_type(path);
  const char* text = value.c_str();
  write_scalar_attribute(loc, name, type.get(), type.get(), &text, path);
}

Hid create_group(hid_t loc, const char* name, hid_t gcpl, const std::string& path) {
  return checked(H5Gcreate2(loc, name, H5P_DEFAULT, gcpl, H5P_DEFAULT), H5Gclose, path,
                 std::string("cannot create group '") + name + "'");
}

// Creates a contiguous 1-D dataset of n elements in `group` and writes `data` into it.
void write_array(hid_t group, const std::string& group_name, const char* name, hid_t file_type,
                 hid_t mem_type, std::size_t n, const void* data, const std::string& path) {
  const std::string where = group_name + "/" + name;
  const hsize_t dims[1] = {static_cast<hsize_t>(n)};
  Hid space = checked(H5Screate_simple(1, dims, nullptr), H5Sclose, path,
                      "cannot create the dataspace of " + where);
  Hid dset = checked(H5Dcreate2(group, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                                H5P_DEFAULT),
                     H5Dclose, path, "cannot create dataset " + where);
  if (n > 0) {
    check(H5Dwrite(dset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), path,
          "cannot write dataset " + where);
  }
}

std::string make_xdmf_path(const std::string& path) {
  const std::string ext = ".h5";
  if (path.size() >= ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0) {
    return path.substr(0, path.size() - ext.size()) + ".xmf";
  }
  return path + ".xmf";
}

std::string base_name(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

// The shortest decimal form that reads back as exactly `value`.
std::string format_double(double value) {
  char buffer[40];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

std::string snapshot_name(std::size_t index) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%06zu", index);
  return buffer;
}

}  // namespace

// ------------------------------------------------------------------------------------------------
// RunFile

struct RunFile::Impl {
  struct SnapshotRecord {
    std::string name;
    double time;
    std::size_t n;
    std::string connectivity;  // HDF5 path of the 0..n-1 index array
    std::string xy;            // HDF5 path of the n x 2 virtual coordinate array
  };

  std::string path;
  std::string xdmf_path;
  std::string h5_name;  // basename of path, as the .xmf refers to it

  // Declaration order is closing order reversed: datasets and groups close before the file.
  Hid file;
  Hid series_group;
  Hid snapshots_group;
  Hid xdmf_group;
  std::vector<Hid> series_datasets;

  std::vector<std::string> columns;
  bool series_defined = false;
  std::vector<std::vector<double>> series_buffer;  // one vector per column
  std::size_t buffered_rows = 0;
  hsize_t written_rows = 0;

  std::size_t next_snapshot = 0;
  std::vector<SnapshotRecord> snapshots;
  std::set<std::size_t> connectivity_sizes;

  explicit Impl(const std::string& file_path)
      : path(file_path), xdmf_path(make_xdmf_path(file_path)), h5_name(base_name(file_path)) {
    Hid fcpl = checked(H5Pcreate(H5P_FILE_CREATE), H5Pclose, path,
                       "cannot create a file-creation property list");
    // Keep the root attributes in the order they were set (h5py lists them in that order).
    check(H5Pset_attr_creation_order(fcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
          path, "cannot track attribute creation order");
    Hid fapl = checked(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, path,
                       "cannot create a file-access property list");
    check(H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V18, H5F_LIBVER_V110), path,
          "cannot set the library-version bounds");
    file = checked(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()), H5Fclose, path,
                   "cannot create the file (does its directory exist and is it writable?)");

    // /series keeps its columns in the order they were declared.
    Hid gcpl = checked(H5Pcreate(H5P_GROUP_CREATE), H5Pclose, path,
                       "cannot create a group-creation property list");
    check(H5Pset_link_creation_order(gcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
          path, "cannot track link creation order");
    series_group = create_group(file.get(), "series", gcpl.get(), path);
    snapshots_group = create_group(file.get(), "snapshots", H5P_DEFAULT, path);

    // A .xmf left by an earlier run of the same name describes snapshots that no longer exist.
    std::remove(xdmf_path.c_str());

#ifdef SLAMSPH_CODE_VERSION
    write_string_attribute(file.get(), "code_version", SLAMSPH_CODE_VERSION, path);
#endif
    write_string_attribute(file.get(), "status", "running", path);
    write_string_attribute(file.get(), "diagnosis", "", path);
  }

  void define_series(const std::vector<std::string>& names) {
    if (series_defined) fail_plain(path, "define_series called twice");
    if (names.empty()) fail_plain(path, "define_series needs at least one column");
    std::set<std::string> seen;
    for (const std::string& name : names) {
      if (name.empty() || name == "." || name.find('/') != std::string::npos) {
        fail_plain(path, "invalid series column name '" + name + "'");
      }
      if (!seen.insert(name).second) fail_plain(path, "duplicate series column '" + name + "'");
    }

    const double nan = std::numeric_limits<double>::quiet_NaN();
    const hsize_t dims[1] = {0};
    const hsize_t max_dims[1] = {H5S_UNLIMITED};
    const hsize_t chunk[1] = {kSeriesChunkRows};
    Hid space = checked(H5Screate_simple(1, dims, max_dims), H5Sclose, path,
                        "cannot create an extendible dataspace");
    Hid dcpl = checked(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, path,
                       "cannot create a dataset-creation property list");
    check(H5Pset_chunk(dcpl.get(), 1, chunk), path, "cannot set the series chunk size");
    // Rows that were allocated but never written read as NaN, not as a plausible 0.
    check(H5Pset_fill_value(dcpl.get(), H5T_NATIVE_DOUBLE, &nan), path,
          "cannot set the series fill value");

    std::vector<Hid> datasets;
    datasets.reserve(names.size());
    for (const std::string& name : names) {
      datasets.push_back(checked(H5Dcreate2(series_group.get(), name.c_str(), H5T_IEEE_F64LE,
                                            space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                                 H5Dclose, path, "cannot create dataset /series/" + name));
    }
    series_datasets = std::move(datasets);
    columns = names;
    series_buffer.assign(names.size(), {});
    for (auto& column : series_buffer) column.reserve(kSeriesBlockRows);
    series_defined = true;
  }

  void append_series(const std::vector<double>& row) {
    if (!series_defined) fail_plain(path, "append_series called before define_series");
    if (row.size() != columns.size()) {
      fail_plain(path, "append_series got " + std::to_string(row.size()) + " values for " +
                           std::to_string(columns.size()) + " columns");
    }
    for (std::size_t c = 0; c < row.size(); ++c) series_buffer[c].push_back(row[c]);
    ++buffered_rows;
    if (buffered_rows >= kSeriesBlockRows) flush_series();
  }

  void flush_series() {
    if (buffered_rows == 0) return;
    const hsize_t start[1] = {written_rows};
    const hsize_t count[1] = {static_cast<hsize_t>(buffered_rows)};
    const hsize_t new_size[1] = {written_rows + count[0]};
    // Extend every column first, then write: on failure the buffer is kept, and a later flush
    // writes the same rows to the same place again.
    for (std::size_t c = 0; c < series_datasets.size(); ++c) {
      check(H5Dset_extent(series_datasets[c].get(), new_size), path,
            "cannot extend dataset /series/" + columns[c]);
    }
    Hid mem_space = checked(H5Screate_simple(1, count, nullptr), H5Sclose, path,
                            "cannot create the series memory dataspace");
    for (std::size_t c = 0; c < series_datasets.size(); ++c) {
      const std::string where = "/series/" + columns[c];
      Hid file_space = checked(H5Dget_space(series_datasets[c].get()), H5Sclose, path,
                               "cannot get the dataspace of " + where);
      check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr),
            path, "cannot select rows of " + where);
      check(H5Dwrite(series_datasets[c].get(), H5T_NATIVE_DOUBLE, mem_space.get(), file_space.get(),
                     H5P_DEFAULT, series_buffer[c].data()),
            path, "cannot write rows of " + where);
    }
    written_rows = new_size[0];
    for (auto& column : series_buffer) column.clear();
    buffered_rows = 0;
  }

  void flush_file() {
    check(H5Fflush(file.get(), H5F_SCOPE_LOCAL), path, "cannot flush the file");
  }

  // Flushes the series buffer and the file; the file is flushed even if the series write failed.
  void flush_all() {
    std::exception_ptr series_error;
    try {
      flush_series();
    } catch (...) {
      series_error = std::current_exception();
    }
    flush_file();
    if (series_error) std::rethrow_exception(series_error);
  }

  // The HDF5 path of an int32 array 0..n-1, written the first time a snapshot has n particles.
  std::string connectivity(std::size_t n) {
    const std::string name = "connectivity_" + std::to_string(n);
    const std::string full = "/xdmf/" + name;
    if (connectivity_sizes.count(n) != 0) return full;
    if (n > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
      fail_plain(path, "snapshot of " + std::to_string(n) + " particles is too large for XDMF");
    }
    std::vector<std::int32_t> index(n);
    for (std::size_t i = 0; i < n; ++i) index[i] = static_cast<std::int32_t>(i);
    write_array(xdmf(), "/xdmf", name.c_str(), H5T_STD_I32LE, H5T_NATIVE_INT32, n,
                index.data(), path);
    connectivity_sizes.insert(n);
    return full;
  }

  hid_t xdmf() {
    if (xdmf_group.get() < 0) xdmf_group = create_group(file.get(), "xdmf", H5P_DEFAULT, path);
    return xdmf_group.get();
  }

  // An n x 2 virtual dataset /xdmf/xy_<name> whose columns are /snapshots/<name>/x and /y.
  std::string virtual_xy(const std::string& name, std::size_t n) {
    const std::string xy_name = "xy_" + name;
    const std::string where = "/xdmf/" + xy_name;
    const hsize_t dims[2] = {static_cast<hsize_t>(n), 2};
    const hsize_t source_dims[1] = {static_cast<hsize_t>(n)};
    Hid virtual_space = checked(H5Screate_simple(2, dims, nullptr), H5Sclose, path,
                                "cannot create the dataspace of " + where);
    Hid source_space = checked(H5Screate_simple(1, source_dims, nullptr), H5Sclose, path,
                               "cannot create the source dataspace of " + where);
    Hid dcpl = checked(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, path,
                       "cannot create a dataset-creation property list");
    const char* columns_of[2] = {"x", "y"};
    for (hsize_t c = 0; c < 2; ++c) {
      const hsize_t start[2] = {0, c};
      const hsize_t count[2] = {static_cast<hsize_t>(n), 1};
      const std::string source = "/snapshots/" + name + "/" + columns_of[c];
      check(H5Sselect_hyperslab(virtual_space.get(), H5S_SELECT_SET, start, nullptr, count,
                                nullptr),
            path, "cannot select a column of " + where);
      // "." is this file, whatever it is called later.
      check(H5Pset_virtual(dcpl.get(), virtual_space.get(), ".", source.c_str(),
                           source_space.get()),
            path, "cannot map " + source + " into " + where);
    }
    check(H5Sselect_all(virtual_space.get()), path, "cannot select all of " + where);
    checked(H5Dcreate2(xdmf(), xy_name.c_str(), H5T_IEEE_F64LE, virtual_space.get(), H5P_DEFAULT,
                       dcpl.get(), H5P_DEFAULT),
            H5Dclose, path, "cannot create virtual dataset " + where);  // closed at once
    return where;
  }

  void write_snapshot(const SnapshotView& s) {
    if (s.n > 0) {
      const std::pair<const char*, const void*> required[] = {
          {"x", s.x}, {"y", s.y},     {"vx", s.vx},       {"vy", s.vy},
          {"p", s.p}, {"rho", s.rho}, {"phase", s.phase}, {"id", s.id}};
      for (const auto& field : required) {
        if (field.second == nullptr) {
          fail_plain(path, std::string("write_snapshot: field '") + field.first + "' is null");
        }
      }
    }
    // Series rows up to now go to disk together with the snapshot.
    flush_series();

    const std::string name = snapshot_name(next_snapshot);
    const std::string where = "/snapshots/" + name;
    ++next_snapshot;  // even if what follows fails: the name may already be taken in the file
    {
      Hid group = create_group(snapshots_group.get(), name.c_str(), H5P_DEFAULT, path);
      write_scalar_attribute(group.get(), "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &s.time, path);
      const hid_t g = group.get();
      write_array(g, where, "x", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, s.n, s.x, path);
      write_array(g, where, "y", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, s.n, s.y, path);
      write_array(g, where, "vx", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, s.n, s.vx, path);
      write_array(g, where, "vy", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, s.n, s.vy, path);
      write_array(g, where, "p", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, s.n, s.p, path);
      write_array(g, where, "rho", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, s.n, s.rho, path);
      write_array(g, where, "phase", H5T_STD_U8LE, H5T_NATIVE_UINT8, s.n, s.phase, path);
      if (s.free_surface != nullptr) {
        write_array(g, where, "free_surface", H5T_STD_U8LE, H5T_NATIVE_UINT8, s.n, s.free_surface,
                    path);
      } else {
        const std::vector<std::uint8_t> zeros(s.n, 0);
        write_array(g, where, "free_surface", H5T_STD_U8LE, H5T_NATIVE_UINT8, s.n, zeros.data(),
                    path);
      }
      write_array(g, where, "id", H5T_STD_U32LE, H5T_NATIVE_UINT32, s.n, s.id, path);
    }
    // A grid of no points is not valid XDMF: such a snapshot is in the .h5 but not in the .xmf.
    std::string conn = s.n > 0 ? connectivity(s.n) : std::string();
    std::string xy = s.n > 0 ? virtual_xy(name, s.n) : std::string();
    flush_file();
    if (s.n > 0) {
      snapshots.push_back(SnapshotRecord{name, s.time, s.n, std::move(conn), std::move(xy)});
      write_xdmf();
    }
  }

  std::string xdmf_text() const {
    const std::string h5 = xml_escape(h5_name);
    std::ostringstream x;
    x << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
      << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
      << "<Xdmf xmlns:xi=\"http://www.w3.org/2001/XInclude\" Version=\"3.0\">\n"
      << "  <Domain>\n"
      << "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const SnapshotRecord& r : snapshots) {
      const std::string n = std::to_string(r.n);
      const std::string base = h5 + ":/snapshots/" + r.name + "/";
      auto item = [&](const std::string& indent, const char* number_type, int precision,
                      const std::string& ref, const std::string& dims) {
        x << indent << "<DataItem Dimensions=\"" << dims << "\" NumberType=\"" << number_type
          << "\" Precision=\"" << precision << "\" Format=\"HDF\">" << ref << "</DataItem>\n";
      };
      x << "      <Grid Name=\"" << r.name << "\" GridType=\"Uniform\">\n"
        << "        <Time Value=\"" << format_double(r.time) << "\"/>\n"
        << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n
        << "\" NodesPerElement=\"1\">\n";
      item("          ", "Int", 4, h5 + ":" + r.connectivity, n);
      x << "        </Topology>\n"
        << "        <Geometry GeometryType=\"XY\">\n";
      item("          ", "Float", 8, h5 + ":" + r.xy, n + " 2");
      x << "        </Geometry>\n";
      struct Field {
        const char* name;
        const char* number_type;
        int precision;
      };
      const Field fields[] = {{"vx", "Float", 8},   {"vy", "Float", 8},
                              {"p", "Float", 8},    {"rho", "Float", 8},
                              {"phase", "UChar", 1}, {"free_surface", "UChar", 1},
                              {"id", "UInt", 4}};
      for (const Field& f : fields) {
        x << "        <Attribute Name=\"" << f.name
          << "\" AttributeType=\"Scalar\" Center=\"Node\">\n";
        item("          ", f.number_type, f.precision, base + f.name, n);
        x << "        </Attribute>\n";
      }
      x << "      </Grid>\n";
    }
    x << "    </Grid>\n"
      << "  </Domain>\n"
      << "</Xdmf>\n";
    return x.str();
  }

  // Writes the .xmf to a temporary file beside it and renames it into place, so that a reader
  // sees either the old or the new description, never half of one.
  void write_xdmf() const {
    const std::string text = xdmf_text();
    const std::string tmp = xdmf_path + ".tmp";
    std::FILE* out = std::fopen(tmp.c_str(), "wb");
    if (out == nullptr) {
      fail_plain(path, "cannot create '" + tmp + "': " + std::strerror(errno));
    }
    const bool written = std::fwrite(text.data(), 1, text.size(), out) == text.size();
    const int write_errno = errno;
    const bool closed = std::fclose(out) == 0;
    if (!written || !closed) {
      const int err = written ? errno : write_errno;
      std::remove(tmp.c_str());
      fail_plain(path, "cannot write '" + tmp + "': " + std::strerror(err));
    }
    if (std::rename(tmp.c_str(), xdmf_path.c_str()) != 0) {
      const int err = errno;
      std::remove(tmp.c_str());
      fail_plain(path, "cannot rename '" + tmp + "' to '" + xdmf_path + "': " + std::strerror(err));
    }
  }
};

RunFile::RunFile(const std::string& path) {
  ErrorSilencer quiet;
  impl_ = std::make_unique<Impl>(path);
}

RunFile::~RunFile() {
  ErrorSilencer quiet;
  try {
    impl_->flush_all();
  } catch (...) {
    // A destructor must not throw; what could be saved has been.
  }
  impl_.reset();  // closes every identifier while errors are still silenced
}

const std::string& RunFile::path() const { return impl_->path; }
const std::string& RunFile::xdmf_path() const { return impl_->xdmf_path; }

void RunFile::set_attribute(const std::string& name, const std::string& value) {
  ErrorSilencer quiet;
  write_string_attribute(impl_->file.get(), name, value, impl_->path);
}

void RunFile::set_attribute(const std::string& name, double value) {
  ErrorSilencer quiet;
  write_scalar_attribute(impl_->file.get(), name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value,
                         impl_->path);
}

void RunFile::set_attribute(const std::string& name, std::int64_t value) {
  ErrorSilencer quiet;
  write_scalar_attribute(impl_->file.get(), name, H5T_STD_I64LE, H5T_NATIVE_INT64, &value,
                         impl_->path);
}

void RunFile::define_series(const std::vector<std::string>& columns) {
  ErrorSilencer quiet;
  impl_->define_series(columns);
}

void RunFile::append_series(const std::vector<double>& row) {
  ErrorSilencer quiet;
  impl_->append_series(row);
}

void RunFile::flush_series() {
  ErrorSilencer quiet;
  impl_->flush_series();
}

void RunFile::write_snapshot(const SnapshotView& snapshot) {
  ErrorSilencer quiet;
  impl_->write_snapshot(snapshot);
}

void RunFile::set_status(const std::string& status, const std::string& diagnosis) {
  ErrorSilencer quiet;
  write_string_attribute(impl_->file.get(), "status", status, impl_->path);
  write_string_attribute(impl_->file.get(), "diagnosis", diagnosis, impl_->path);
  impl_->flush_all();
}

void RunFile::flush() {
  ErrorSilencer quiet;
  impl_->flush_all();
}

// ------------------------------------------------------------------------------------------------
// RunFileReader

namespace {

Hid open_for_reading(const std::string& path) {
  return checked(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, path,
                 "cannot open the file for reading");
}

// True when every link on the absolute path `object` exists (H5Lexists needs the parents).
bool object_exists(hid_t file, const std::string& object) {
  std::size_t pos = 0;
  while (pos < object.size()) {
    std::size_t next = object.find('/', pos + 1);
    if (next == std::string::npos) next = object.size();
    const std::string prefix_path = object.substr(0, next);
    if (prefix_path != "/") {
      if (H5Lexists(file, prefix_path.c_str(), H5P_DEFAULT) <= 0) {
        H5Eclear2(H5E_DEFAULT);
        return false;
      }
    }
    pos = next;
  }
  return true;
}

Hid open_object(hid_t file, const std::string& object, const std::string& path) {
  if (!object_exists(file, object)) fail_plain(path, "no object " + object);
  return checked(H5Oopen(file, object.c_str(), H5P_DEFAULT), H5Oclose, path,
                 "cannot open " + object);
}

Hid open_attribute(hid_t file, const std::string& object, const std::string& name,
                   const std::string& path) {
  Hid obj = open_object(file, object, path);
  const std::string where = "attribute '" + name + "' of " + object;
  const htri_t exists = H5Aexists(obj.get(), name.c_str());
  if (exists < 0) fail(path, "cannot look up " + where);
  if (exists == 0) fail_plain(path, "no " + where);
  return checked(H5Aopen(obj.get(), name.c_str(), H5P_DEFAULT), H5Aclose, path,
                 "cannot open " + where);
}

void require_single_value(hid_t attr, const std::string& where, const std::string& path) {
  Hid space = checked(H5Aget_space(attr), H5Sclose, path, "cannot get the dataspace of " + where);
  const hssize_t points = H5Sget_simple_extent_npoints(space.get());
  if (points != 1) fail_plain(path, where + " holds " + std::to_string(points) + " values, not 1");
}

std::string read_string_attribute(const std::string& path, const std::string& object,
                                  const std::string& name) {
  ErrorSilencer quiet;
  Hid file = open_for_reading(path);
  Hid attr = open_attribute(file.get(), object, name, path);
  const std::string where = "attribute '" + name + "' of " + object;
  Hid file_type = checked(H5Aget_type(attr.get()), H5Tclose, path, "cannot get the type of " + where);
  if (H5Tget_class(file_type.get()) != H5T_STRING) fail_plain(path, where + " is not a string");
  require_single_value(attr.get(), where, path);

  const htri_t variable = H5Tis_variable_str(file_type.get());
  if (variable < 0) fail(path, "cannot inspect the string type of " + where);
  if (variable > 0) {
    Hid mem_type = checked(H5Tcopy(H5T_C_S1), H5Tclose, path, "cannot copy the string datatype");
    check(H5Tset_size(mem_type.get(), H5T_VARIABLE), path, "cannot make a variable-length type");
    check(H5Tset_cset(mem_type.get(), H5Tget_cset(file_type.get())), path,
          "cannot set the character set");
    char* text = nullptr;
    check(H5Aread(attr.get(), mem_type.get(), &text), path, "cannot read " + where);
    struct Free {
      void operator()(char* p) const { H5free_memory(p); }
    };
    const std::unique_ptr<char, Free> owner(text);
    return text != nullptr ? std::string(text) : std::string();
  }
  const std::size_t size = H5Tget_size(file_type.get());
  if (size == 0) fail(path, "cannot get the size of " + where);
  std::vector<char> buffer(size + 1, '\0');
  check(H5Aread(attr.get(), file_type.get(), buffer.data()), path, "cannot read " + where);
  std::string value(buffer.data(), size);
  if (H5Tget_strpad(file_type.get()) == H5T_STR_SPACEPAD) {
    value.erase(value.find_last_not_of(' ') + 1);
  } else {
    value.erase(std::find(value.begin(), value.end(), '\0'), value.end());
  }
  return value;
}

double read_double_attribute(const std::string& path, const std::string& object,
                             const std::string& name) {
  ErrorSilencer quiet;
  Hid file = open_for_reading(path);
  Hid attr = open_attribute(file.get(), object, name, path);
  const std::string where = "attribute '" + name + "' of " + object;
  Hid file_type = checked(H5Aget_type(attr.get()), H5Tclose, path, "cannot get the type of " + where);
  const H5T_class_t type_class = H5Tget_class(file_type.get());
  if (type_class != H5T_FLOAT && type_class != H5T_INTEGER) {
    fail_plain(path, where + " is not a number");
  }
  require_single_value(attr.get(), where, path);
  double value = 0.0;
  check(H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &value), path, "cannot read " + where);
  return value;
}

std::vector<double> read_doubles(const std::string& path, const std::string& object) {
  ErrorSilencer quiet;
  Hid file = open_for_reading(path);
  if (!object_exists(file.get(), object)) fail_plain(path, "no dataset " + object);
  Hid dset = checked(H5Dopen2(file.get(), object.c_str(), H5P_DEFAULT), H5Dclose, path,
                     "cannot open dataset " + object);
  Hid type = checked(H5Dget_type(dset.get()), H5Tclose, path, "cannot get the type of " + object);
  const H5T_class_t type_class = H5Tget_class(type.get());
  if (type_class != H5T_FLOAT && type_class != H5T_INTEGER) {
    fail_plain(path, "dataset " + object + " is not numeric");
  }
  Hid space = checked(H5Dget_space(dset.get()), H5Sclose, path,
                      "cannot get the dataspace of " + object);
  if (H5Sget_simple_extent_ndims(space.get()) != 1) {
    fail_plain(path, "dataset " + object + " is not one-dimensional");
  }
  const hssize_t points = H5Sget_simple_extent_npoints(space.get());
  if (points < 0) fail(path, "cannot get the size of " + object);
  std::vector<double> values(static_cast<std::size_t>(points));
  if (!values.empty()) {
    check(H5Dread(dset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
          path, "cannot read dataset " + object);
  }
  return values;
}

std::string snapshot_object(const std::string& group) {
  return group.rfind("/", 0) == 0 ? group : "/snapshots/" + group;
}

}  // namespace

std::string RunFileReader::string_attribute(const std::string& path, const std::string& name) {
  return read_string_attribute(path, "/", name);
}

double RunFileReader::double_attribute(const std::string& path, const std::string& name) {
  return read_double_attribute(path, "/", name);
}

std::vector<double> RunFileReader::series(const std::string& path, const std::string& column) {
  return read_doubles(path, "/series/" + column);
}

bool RunFileReader::has_series(const std::string& path, const std::string& column) {
  ErrorSilencer quiet;
  Hid file = open_for_reading(path);
  return object_exists(file.get(), "/series") && object_exists(file.get(), "/series/" + column);
}

std::vector<std::string> RunFileReader::snapshot_groups(const std::string& path) {
  ErrorSilencer quiet;
  Hid file = open_for_reading(path);
  if (!object_exists(file.get(), "/snapshots")) fail_plain(path, "no group /snapshots");
  Hid group = checked(H5Gopen2(file.get(), "/snapshots", H5P_DEFAULT), H5Gclose, path,
                      "cannot open group /snapshots");
  H5G_info_t info;
  check(H5Gget_info(group.get(), &info), path, "cannot list group /snapshots");
  std::vector<std::string> names;
  names.reserve(static_cast<std::size_t>(info.nlinks));
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t length = H5Lget_name_by_idx(group.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i,
                                              nullptr, 0, H5P_DEFAULT);
    if (length < 0) fail(path, "cannot get a link name in /snapshots");
    std::vector<char> buffer(static_cast<std::size_t>(length) + 1, '\0');
    if (H5Lget_name_by_idx(group.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, buffer.data(),
                           buffer.size(), H5P_DEFAULT) < 0) {
      fail(path, "cannot get a link name in /snapshots");
    }
    std::string name(buffer.data(), static_cast<std::size_t>(length));
    Hid object = checked(H5Oopen(group.get(), name.c_str(), H5P_DEFAULT), H5Oclose, path,
                         "cannot open /snapshots/" + name);
    if (H5Iget_type(object.get()) == H5I_GROUP) names.push_back(std::move(name));
  }
  // Numeric order for the zero-padded counters, also past 999999.
  std::sort(names.begin(), names.end(), [](const std::string& a, const std::string& b) {
    return a.size() != b.size() ? a.size() < b.size() : a < b;
  });
  return names;
}

std::vector<double> RunFileReader::snapshot_dataset(const std::string& path,
                                                    const std::string& group,
                                                    const std::string& name) {
  return read_doubles(path, snapshot_object(group) + "/" + name);
}

double RunFileReader::snapshot_time(const std::string& path, const std::string& group) {
  return read_double_attribute(path, snapshot_object(group), "time");
}

}  // namespace slamsph
