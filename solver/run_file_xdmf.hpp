#pragma once
// The run file's XDMF description for ParaView: the arrays it needs inside the .h5 (/xdmf/) and
// the .xmf beside it. Internal to the run file's sources.
//
// Checked with ParaView 5.11's three XDMF readers (XDMF Reader, Xdmf3ReaderS/T):
// - Geometry is "XY" from one n x 2 array, /xdmf/xy_<NNNNNN>: an HDF5 virtual dataset whose two
//   columns map onto /snapshots/<NNNNNN>/x and /y, so no coordinate is stored twice. (Geometry
//   "X_Y" with the two arrays directly works in the XDMF 2 reader but crashes ParaView's XDMF 3
//   readers, and so does a JOIN function.)
// - Polyvertex topology with an explicit connectivity array 0..n-1, stored once per distinct
//   particle count as /xdmf/connectivity_<n>: the XDMF 2 reader would default it, but the XDMF 3
//   readers make no cells without it.
#include <hdf5.h>

#include <cstddef>
#include <string>
#include <vector>

namespace slamsph::xdmf {

// One snapshot as the .xmf refers to it.
struct SnapshotEntry {
  std::string name;          // the group under /snapshots
  double time;
  std::size_t n;
  std::string connectivity;  // HDF5 path of the 0..n-1 index array
  std::string xy;            // HDF5 path of the n x 2 virtual coordinate array
};

// Writes /xdmf/connectivity_<n> (int32 0..n-1) into `group`; returns its HDF5 path. `path` names
// the run file in errors.
std::string write_connectivity(hid_t group, std::size_t n, const std::string& path);
// Creates /xdmf/xy_<name> in `group`, an n x 2 virtual dataset over /snapshots/<name>/x and /y;
// returns its HDF5 path.
std::string write_virtual_xy(hid_t group, const std::string& name, std::size_t n,
                             const std::string& path);

// The .xmf of the snapshots, referring to the .h5 by its base name `h5_name`.
std::string xdmf_text(const std::string& h5_name, const std::vector<SnapshotEntry>& snapshots);
// Writes `text` to `xmf_path` through a temporary file renamed into place, so that a reader sees
// either the old or the new description, never half of one.
void write_xdmf_file(const std::string& xmf_path, const std::string& text, const std::string& path);

}  // namespace slamsph::xdmf
