// The run file's XDMF description (see run_file_xdmf.hpp).
#include "solver/run_file_xdmf.hpp"

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <sstream>

#include "solver/run_file_hdf5.hpp"

namespace slamsph::xdmf {
namespace {

using hdf5::check;
using hdf5::checked;
using hdf5::fail_plain;
using hdf5::Hid;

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

void data_item(std::ostringstream& x, const char* number_type, int precision,
               const std::string& ref, const std::string& dims) {
  x << "          <DataItem Dimensions=\"" << dims << "\" NumberType=\"" << number_type
    << "\" Precision=\"" << precision << "\" Format=\"HDF\">" << ref << "</DataItem>\n";
}

void grid(std::ostringstream& x, const std::string& h5, const SnapshotEntry& r) {
  const std::string n = std::to_string(r.n);
  const std::string base = h5 + ":/snapshots/" + r.name + "/";
  x << "      <Grid Name=\"" << r.name << "\" GridType=\"Uniform\">\n"
    << "        <Time Value=\"" << format_double(r.time) << "\"/>\n"
    << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n
    << "\" NodesPerElement=\"1\">\n";
  data_item(x, "Int", 4, h5 + ":" + r.connectivity, n);
  x << "        </Topology>\n"
    << "        <Geometry GeometryType=\"XY\">\n";
  data_item(x, "Float", 8, h5 + ":" + r.xy, n + " 2");
  x << "        </Geometry>\n";
  struct Field {
    const char* name;
    const char* number_type;
    int precision;
  };
  const Field fields[] = {{"vx", "Float", 8},    {"vy", "Float", 8},
                          {"p", "Float", 8},     {"rho", "Float", 8},
                          {"phase", "UChar", 1}, {"free_surface", "UChar", 1},
                          {"id", "UInt", 4}};
  for (const Field& f : fields) {
    x << "        <Attribute Name=\"" << f.name << "\" AttributeType=\"Scalar\" Center=\"Node\">\n";
    data_item(x, f.number_type, f.precision, base + f.name, n);
    x << "        </Attribute>\n";
  }
  x << "      </Grid>\n";
}

}  // namespace

std::string write_connectivity(hid_t group, std::size_t n, const std::string& path) {
  const std::string name = "connectivity_" + std::to_string(n);
  if (n > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
    fail_plain(path, "snapshot of " + std::to_string(n) + " particles is too large for XDMF");
  }
  std::vector<std::int32_t> index(n);
  for (std::size_t i = 0; i < n; ++i) index[i] = static_cast<std::int32_t>(i);
  hdf5::write_array(group, "/xdmf", name.c_str(), H5T_STD_I32LE, H5T_NATIVE_INT32, n, index.data(),
                    path);
  return "/xdmf/" + name;
}

std::string write_virtual_xy(hid_t group, const std::string& name, std::size_t n,
                             const std::string& path) {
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
    check(H5Sselect_hyperslab(virtual_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr),
          path, "cannot select a column of " + where);
    // "." is this file, whatever it is called later.
    check(H5Pset_virtual(dcpl.get(), virtual_space.get(), ".", source.c_str(), source_space.get()),
          path, "cannot map " + source + " into " + where);
  }
  check(H5Sselect_all(virtual_space.get()), path, "cannot select all of " + where);
  checked(H5Dcreate2(group, xy_name.c_str(), H5T_IEEE_F64LE, virtual_space.get(), H5P_DEFAULT,
                     dcpl.get(), H5P_DEFAULT),
          H5Dclose, path, "cannot create virtual dataset " + where);  // closed at once
  return where;
}

std::string xdmf_text(const std::string& h5_name, const std::vector<SnapshotEntry>& snapshots) {
  const std::string h5 = xml_escape(h5_name);
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
    << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
    << "<Xdmf xmlns:xi=\"http://www.w3.org/2001/XInclude\" Version=\"3.0\">\n"
    << "  <Domain>\n"
    << "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const SnapshotEntry& r : snapshots) grid(x, h5, r);
  x << "    </Grid>\n"
    << "  </Domain>\n"
    << "</Xdmf>\n";
  return x.str();
}

void write_xdmf_file(const std::string& xmf_path, const std::string& text, const std::string& path) {
  const std::string tmp = xmf_path + ".tmp";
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
  if (std::rename(tmp.c_str(), xmf_path.c_str()) != 0) {
    const int err = errno;
    std::remove(tmp.c_str());
    fail_plain(path, "cannot rename '" + tmp + "' to '" + xmf_path + "': " + std::strerror(err));
  }
}

}  // namespace slamsph::xdmf
