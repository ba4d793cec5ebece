// Unit tests of the HDF5 run file: written through RunFile, read back through RunFileReader and
// RunRecord.
#include "solver/run_file.hpp"
#include "solver/run_record.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using slamsph::RunFileError;
using slamsph::RunFileReader;
using slamsph::RunRecord;
using slamsph::SnapshotView;

// The fixture is named RunFile so that the suite is "RunFile"; inside the tests the writer class
// is therefore spelled slamsph::RunFile.
class RunFile : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = ::testing::TempDir();
    if (pattern.empty() || pattern.back() != '/') pattern += '/';
    pattern += "slamsph_run_file_XXXXXX";
    std::vector<char> buffer(pattern.begin(), pattern.end());
    buffer.push_back('\0');
    ASSERT_NE(mkdtemp(buffer.data()), nullptr) << "mkdtemp failed for " << pattern;
    dir_ = buffer.data();
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  std::string file(const std::string& name) const { return (fs::path(dir_) / name).string(); }

  static std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  static std::size_t count(const std::string& text, const std::string& needle) {
    std::size_t n = 0;
    for (std::size_t pos = text.find(needle); pos != std::string::npos;
         pos = text.find(needle, pos + needle.size())) {
      ++n;
    }
    return n;
  }

  std::string dir_;
};

// One particle set of n particles, with values that differ per field and per snapshot.
struct Particles {
  explicit Particles(std::size_t n, double shift) {
    for (std::size_t i = 0; i < n; ++i) {
      const double d = static_cast<double>(i);
      x.push_back(0.1 * d + shift);
      y.push_back(-0.2 * d + shift);
      vx.push_back(std::sin(d) + shift);
      vy.push_back(std::cos(d) - shift);
      p.push_back(1.0e5 * d + shift);
      rho.push_back(1000.0 + d / 3.0 + shift);
      phase.push_back(static_cast<std::uint8_t>(i % 3));
      free_surface.push_back(static_cast<std::uint8_t>(i % 2));
      id.push_back(static_cast<std::uint32_t>(4000000000u - i));
    }
  }
  SnapshotView view(double time, bool with_free_surface) const {
    SnapshotView v;
    v.time = time;
    v.n = x.size();
    v.x = x.data();
    v.y = y.data();
    v.vx = vx.data();
    v.vy = vy.data();
    v.p = p.data();
    v.rho = rho.data();
    v.phase = phase.data();
    v.free_surface = with_free_surface ? free_surface.data() : nullptr;
    v.id = id.data();
    return v;
  }
  std::vector<double> x, y, vx, vy, p, rho;
  std::vector<std::uint8_t> phase, free_surface;
  std::vector<std::uint32_t> id;
};

template <class T>
std::vector<double> as_doubles(const std::vector<T>& values) {
  return std::vector<double>(values.begin(), values.end());
}

// The HDF5 class and size of a root attribute, read with the C API directly.
std::pair<H5T_class_t, std::size_t> root_attribute_type(const std::string& path,
                                                        const std::string& name) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t attr = H5Aopen(file, name.c_str(), H5P_DEFAULT);
  const hid_t type = H5Aget_type(attr);
  const std::pair<H5T_class_t, std::size_t> result{H5Tget_class(type), H5Tget_size(type)};
  H5Tclose(type);
  H5Aclose(attr);
  H5Fclose(file);
  return result;
}

std::int64_t root_int64_attribute(const std::string& path, const std::string& name) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t attr = H5Aopen(file, name.c_str(), H5P_DEFAULT);
  std::int64_t value = 0;
  H5Aread(attr, H5T_NATIVE_INT64, &value);
  H5Aclose(attr);
  H5Fclose(file);
  return value;
}

TEST_F(RunFile, PathsAndXdmfPath) {
  {
    slamsph::RunFile run(file("run.h5"));
    EXPECT_EQ(run.path(), file("run.h5"));
    EXPECT_EQ(run.xdmf_path(), file("run.xmf"));
  }
  {
    slamsph::RunFile run(file("other.hdf"));
    EXPECT_EQ(run.xdmf_path(), file("other.hdf.xmf"));
  }
}

TEST_F(RunFile, NewFileSaysRunning) {
  const std::string path = file("run.h5");
  { slamsph::RunFile run(path); }
  EXPECT_EQ(RunFileReader::string_attribute(path, "status"), "running");
  EXPECT_EQ(RunFileReader::string_attribute(path, "diagnosis"), "");
  EXPECT_TRUE(RunFileReader::snapshot_groups(path).empty());
}

TEST_F(RunFile, StringDoubleAndIntAttributes) {
  const std::string path = file("run.h5");
  {
    slamsph::RunFile run(path);
    run.set_attribute("scene_name", std::string("dam_break"));
    run.set_attribute("unicode", std::string("\xCE\xB7 = 0.1 m/s\xC2\xB2"));
    run.set_attribute("empty", std::string());
    run.set_attribute("wall_time_s", 12.75);
    run.set_attribute("tiny", 4.9e-324);
    run.set_attribute("threads", static_cast<std::int64_t>(16));
    run.set_attribute("big_int", static_cast<std::int64_t>(-9007199254740993LL));
  }
  EXPECT_EQ(RunFileReader::string_attribute(path, "scene_name"), "dam_break");
  EXPECT_EQ(RunFileReader::string_attribute(path, "unicode"), "\xCE\xB7 = 0.1 m/s\xC2\xB2");
  EXPECT_EQ(RunFileReader::string_attribute(path, "empty"), "");
  EXPECT_EQ(RunFileReader::double_attribute(path, "wall_time_s"), 12.75);
  EXPECT_EQ(RunFileReader::double_attribute(path, "tiny"), 4.9e-324);
  EXPECT_EQ(RunFileReader::double_attribute(path, "threads"), 16.0);

  EXPECT_EQ(root_attribute_type(path, "threads"), std::make_pair(H5T_INTEGER, std::size_t{8}));
  EXPECT_EQ(root_attribute_type(path, "wall_time_s"), std::make_pair(H5T_FLOAT, std::size_t{8}));
  EXPECT_EQ(root_attribute_type(path, "scene_name").first, H5T_STRING);
  EXPECT_EQ(root_int64_attribute(path, "big_int"), -9007199254740993LL);

  EXPECT_THROW(RunFileReader::double_attribute(path, "scene_name"), RunFileError);
  EXPECT_THROW(RunFileReader::string_attribute(path, "threads"), RunFileError);
}

TEST_F(RunFile, NumericListAttributeIsAFloat64Array) {
  const std::string path = file("run.h5");
  const std::vector<double> arcs{0.0, 0.0123456789012345678, 1.0 / 3.0, -2.5e-310};
  {
    slamsph::RunFile run(path);
    run.set_attribute("sensor_arc_lengths", arcs);
    run.set_attribute("none", std::vector<double>{});
    run.set_attribute("one", 0.5);
  }
  EXPECT_EQ(RunFileReader::doubles_attribute(path, "sensor_arc_lengths"), arcs);
  EXPECT_EQ(root_attribute_type(path, "sensor_arc_lengths"),
            std::make_pair(H5T_FLOAT, std::size_t{8}));
  const RunRecord run(path);
  EXPECT_EQ(run.numbers("sensor_arc_lengths"), arcs);
  EXPECT_TRUE(run.numbers("none").empty());
  EXPECT_EQ(run.numbers("one"), std::vector<double>{0.5});  // a single value is a list of one
  EXPECT_THROW(run.number("sensor_arc_lengths"), RunFileError);  // four values, not one
  EXPECT_THROW(run.numbers("status"), RunFileError);
}

TEST_F(RunFile, RunRecordReadsTypedAttributesAndColumnsInOrder) {
  const std::string path = file("run.h5");
  {
    slamsph::RunFile run(path);
    run.set_attribute("scene_name", std::string("tank"));
    run.set_attribute("threads", static_cast<std::int64_t>(3));
    run.set_attribute("sound_speed", 14.5);
    run.define_series({"time", "dt", "a_last_by_name"});
    run.append_series({0.0, 1e-3, 7.0});
    run.set_status("completed");
  }
  const RunRecord run(path);
  EXPECT_EQ(run.path(), path);
  // In the order they were set; set_status writes status and diagnosis again, last.
  EXPECT_EQ(run.attribute_names(),
            (std::vector<std::string>{"scene_name", "threads", "sound_speed", "status", "diagnosis"}));
  EXPECT_TRUE(run.has_attribute("threads"));
  EXPECT_FALSE(run.has_attribute("steps"));
  EXPECT_EQ(run.status(), "completed");
  EXPECT_EQ(run.text("scene_name"), "tank");
  EXPECT_EQ(run.integer("threads"), 3);
  EXPECT_EQ(run.number("threads"), 3.0);
  EXPECT_EQ(run.number("sound_speed"), 14.5);
  EXPECT_THROW(run.integer("sound_speed"), RunFileError);
  EXPECT_THROW(run.text("threads"), RunFileError);
  EXPECT_THROW(run.number("steps"), RunFileError);
  EXPECT_EQ(run.series_columns(), (std::vector<std::string>{"time", "dt", "a_last_by_name"}));
  EXPECT_TRUE(run.has_series("dt"));
  EXPECT_FALSE(run.has_series("body_z"));
  EXPECT_EQ(run.series("a_last_by_name"), std::vector<double>{7.0});
  EXPECT_TRUE(run.snapshot_groups().empty());
  EXPECT_THROW(run.scene(), RunFileError);  // no resolved_options
  EXPECT_THROW(RunRecord(file("missing.h5")), RunFileError);
}

TEST_F(RunFile, SettingAnAttributeTwiceOverwritesIt) {
  const std::string path = file("run.h5");
  {
    slamsph::RunFile run(path);
    run.set_attribute("overrides", std::string("a long first value that is replaced"));
    run.set_attribute("overrides", std::string("dx=0.01"));
    run.set_attribute("wall_time_s", 1.0);
    run.set_attribute("wall_time_s", 2.5);
    run.set_attribute("changes_type", std::string("text"));
    run.set_attribute("changes_type", 3.0);
  }
  EXPECT_EQ(RunFileReader::string_attribute(path, "overrides"), "dx=0.01");
  EXPECT_EQ(RunFileReader::double_attribute(path, "wall_time_s"), 2.5);
  EXPECT_EQ(RunFileReader::double_attribute(path, "changes_type"), 3.0);
}

TEST_F(RunFile, LargeStringAttribute) {
  const std::string path = file("run.h5");
  std::string big;
  big.reserve(200 * 1024);
  for (std::size_t i = 0; big.size() < 200 * 1024; ++i) {
    big += "line " + std::to_string(i) + " = \"" + std::string(i % 50, 'x') + "\"\n";
  }
  big.resize(200 * 1024);
  {
    slamsph::RunFile run(path);
    run.set_attribute("case_text", big);
    run.set_attribute("resolved_options", big.substr(0, 70 * 1024));
    run.set_attribute("case_text", big);  // overwrite of a big one
  }
  EXPECT_EQ(RunFileReader::string_attribute(path, "case_text"), big);
  EXPECT_EQ(RunFileReader::string_attribute(path, "resolved_options"), big.substr(0, 70 * 1024));
}

TEST_F(RunFile, StringWithNulIsRejected) {
  slamsph::RunFile run(file("run.h5"));
  EXPECT_THROW(run.set_attribute("bad", std::string("a\0b", 3)), RunFileError);
}

TEST_F(RunFile, SeriesRoundTripExactly) {
  const std::string path = file("run.h5");
  const std::size_t rows = 3000;
  std::vector<double> t, energy, probe;
  for (std::size_t i = 0; i < rows; ++i) {
    const double d = static_cast<double>(i);
    t.push_back(d * 1.0e-4);
    energy.push_back(std::exp(-d / 700.0) * 1.0 / 3.0);
    probe.push_back(i % 7 == 0 ? -0.0 : std::sin(d) * 1.0e-300);
  }
  {
    slamsph::RunFile run(path);
    run.define_series({"t", "kinetic_energy", "probe_p"});
    for (std::size_t i = 0; i < rows; ++i) run.append_series({t[i], energy[i], probe[i]});
    // The destructor writes the last partial block.
  }
  EXPECT_EQ(RunFileReader::series(path, "t"), t);
  EXPECT_EQ(RunFileReader::series(path, "kinetic_energy"), energy);
  const std::vector<double> read_probe = RunFileReader::series(path, "probe_p");
  ASSERT_EQ(read_probe.size(), rows);
  for (std::size_t i = 0; i < rows; ++i) {
    EXPECT_EQ(read_probe[i], probe[i]) << "row " << i;
    EXPECT_EQ(std::signbit(read_probe[i]), std::signbit(probe[i])) << "row " << i;
  }
  EXPECT_THROW(RunFileReader::series(path, "no_such_column"), RunFileError);
}

TEST_F(RunFile, SeriesVisibleAfterFlushWhileOpen) {
  const std::string path = file("run.h5");
  slamsph::RunFile run(path);
  run.define_series({"t", "e"});
  for (int i = 0; i < 10; ++i) run.append_series({i * 0.5, i * 2.0});
  run.flush_series();
  EXPECT_EQ(RunFileReader::series(path, "t").size(), 10u);
  for (int i = 10; i < 15; ++i) run.append_series({i * 0.5, i * 2.0});
  run.flush();
  const std::vector<double> e = RunFileReader::series(path, "e");
  ASSERT_EQ(e.size(), 15u);
  EXPECT_EQ(e[14], 28.0);
}

TEST_F(RunFile, SeriesMisuseThrows) {
  slamsph::RunFile run(file("run.h5"));
  EXPECT_THROW(run.append_series({1.0}), RunFileError);  // before define_series
  EXPECT_THROW(run.define_series({}), RunFileError);
  EXPECT_THROW(run.define_series({"a", "a"}), RunFileError);
  EXPECT_THROW(run.define_series({"a/b"}), RunFileError);
  run.define_series({"a", "b", "c"});
  EXPECT_THROW(run.define_series({"d"}), RunFileError);
  EXPECT_THROW(run.append_series({1.0, 2.0}), RunFileError);
  EXPECT_THROW(run.append_series({1.0, 2.0, 3.0, 4.0}), RunFileError);
  EXPECT_THROW(run.append_series({}), RunFileError);
  run.append_series({1.0, 2.0, 3.0});  // still usable after a rejected row
  run.flush();
  EXPECT_EQ(RunFileReader::series(run.path(), "c"), std::vector<double>{3.0});
}

TEST_F(RunFile, SnapshotsRoundTrip) {
  const std::string path = file("run.h5");
  const Particles first(5, 0.0);
  const Particles second(7, 0.5);
  {
    slamsph::RunFile run(path);
    run.write_snapshot(first.view(0.0, /*with_free_surface=*/false));
    run.write_snapshot(second.view(0.125, /*with_free_surface=*/true));
  }
  const std::vector<std::string> groups = RunFileReader::snapshot_groups(path);
  ASSERT_EQ(groups, (std::vector<std::string>{"000000", "000001"}));

  EXPECT_EQ(RunFileReader::snapshot_time(path, "000000"), 0.0);
  EXPECT_EQ(RunFileReader::snapshot_time(path, "000001"), 0.125);

  struct Expect {
    const Particles& data;
    const std::string group;
    const bool free_surface;
  };
  for (const Expect& e : {Expect{first, "000000", false}, Expect{second, "000001", true}}) {
    SCOPED_TRACE(e.group);
    EXPECT_EQ(RunFileReader::snapshot_dataset(path, e.group, "x"), e.data.x);
    EXPECT_EQ(RunFileReader::snapshot_dataset(path, e.group, "y"), e.data.y);
    EXPECT_EQ(RunFileReader::snapshot_dataset(path, e.group, "vx"), e.data.vx);
    EXPECT_EQ(RunFileReader::snapshot_dataset(path, e.group, "vy"), e.data.vy);
    EXPECT_EQ(RunFileReader::snapshot_dataset(path, e.group, "p"), e.data.p);
    EXPECT_EQ(RunFileReader::snapshot_dataset(path, e.group, "rho"), e.data.rho);
    EXPECT_EQ(RunFileReader::snapshot_dataset(path, e.group, "phase"), as_doubles(e.data.phase));
    EXPECT_EQ(RunFileReader::snapshot_dataset(path, e.group, "id"), as_doubles(e.data.id));
    const std::vector<double> fs_expected =
        e.free_surface ? as_doubles(e.data.free_surface) : std::vector<double>(e.data.x.size());
    EXPECT_EQ(RunFileReader::snapshot_dataset(path, e.group, "free_surface"), fs_expected);
  }
  EXPECT_THROW(RunFileReader::snapshot_dataset(path, "000002", "x"), RunFileError);
  EXPECT_THROW(RunFileReader::snapshot_dataset(path, "000000", "temperature"), RunFileError);
  EXPECT_THROW(RunFileReader::snapshot_time(path, "000009"), RunFileError);
}

TEST_F(RunFile, SnapshotWithMissingFieldThrows) {
  slamsph::RunFile run(file("run.h5"));
  const Particles particles(3, 0.0);
  SnapshotView view = particles.view(0.0, true);
  view.rho = nullptr;
  EXPECT_THROW(run.write_snapshot(view), RunFileError);
}

TEST_F(RunFile, XdmfDescribesEverySnapshot) {
  const std::string path = file("case.h5");
  const Particles first(4, 0.0);
  const Particles second(6, 1.0);
  slamsph::RunFile run(path);
  EXPECT_FALSE(fs::exists(run.xdmf_path()));
  run.write_snapshot(first.view(0.0, false));
  ASSERT_TRUE(fs::exists(run.xdmf_path()));
  EXPECT_EQ(count(slurp(run.xdmf_path()), "<Grid Name=\"0000"), 1u);
  run.write_snapshot(second.view(0.02, true));

  const std::string xmf = slurp(file("case.xmf"));
  EXPECT_NE(xmf.find("<Xdmf"), std::string::npos);
  EXPECT_NE(xmf.find("CollectionType=\"Temporal\""), std::string::npos);
  EXPECT_EQ(count(xmf, "TopologyType=\"Polyvertex\""), 2u);
  EXPECT_EQ(count(xmf, "GeometryType=\"XY\""), 2u);
  EXPECT_NE(xmf.find("Dimensions=\"6 2\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
                     "case.h5:/xdmf/xy_000001</DataItem>"),
            std::string::npos);
  EXPECT_NE(xmf.find("NumberOfElements=\"4\""), std::string::npos);
  EXPECT_NE(xmf.find("NumberOfElements=\"6\""), std::string::npos);
  EXPECT_NE(xmf.find(">case.h5:/snapshots/000000/vx</DataItem>"), std::string::npos);
  EXPECT_NE(xmf.find(">case.h5:/snapshots/000000/rho</DataItem>"), std::string::npos);
  EXPECT_NE(xmf.find(">case.h5:/snapshots/000001/vy</DataItem>"), std::string::npos);
  EXPECT_NE(xmf.find(">case.h5:/snapshots/000001/id</DataItem>"), std::string::npos);
  EXPECT_NE(xmf.find("<Time Value=\"0.02\"/>"), std::string::npos);
  EXPECT_EQ(xmf.find(dir_), std::string::npos) << "the .xmf must refer to the .h5 relatively";
  for (const char* name : {"vx", "vy", "p", "rho", "phase", "free_surface", "id"}) {
    EXPECT_EQ(count(xmf, std::string("<Attribute Name=\"") + name + "\""), 2u) << name;
  }
  EXPECT_EQ(count(xmf, "NumberType=\"UChar\" Precision=\"1\""), 4u);
  EXPECT_EQ(count(xmf, "NumberType=\"UInt\" Precision=\"4\""), 2u);
  EXPECT_FALSE(fs::exists(run.xdmf_path() + ".tmp"));

  // The connectivity arrays the .xmf refers to exist and count 0..n-1.
  run.flush();
  EXPECT_NE(xmf.find(">case.h5:/xdmf/connectivity_4</DataItem>"), std::string::npos);
  const hid_t h5 = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(h5, 0);
  const hid_t conn = H5Dopen2(h5, "/xdmf/connectivity_6", H5P_DEFAULT);
  ASSERT_GE(conn, 0);
  std::vector<std::int32_t> index(6, -1);
  EXPECT_GE(H5Dread(conn, H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, index.data()), 0);
  EXPECT_EQ(index, (std::vector<std::int32_t>{0, 1, 2, 3, 4, 5}));
  H5Dclose(conn);

  // The geometry array is the snapshot's x and y, interleaved.
  const hid_t xy = H5Dopen2(h5, "/xdmf/xy_000001", H5P_DEFAULT);
  ASSERT_GE(xy, 0);
  std::vector<double> coordinates(12, -1.0);
  EXPECT_GE(H5Dread(xy, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, coordinates.data()), 0);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(coordinates[2 * i], second.x[i]) << i;
    EXPECT_EQ(coordinates[2 * i + 1], second.y[i]) << i;
  }
  H5Dclose(xy);
  H5Fclose(h5);
}

TEST_F(RunFile, RecreatingAFileDropsTheOldRun) {
  const std::string path = file("run.h5");
  const Particles particles(3, 0.0);
  {
    slamsph::RunFile run(path);
    run.write_snapshot(particles.view(0.0, true));
  }
  ASSERT_TRUE(fs::exists(file("run.xmf")));
  {
    slamsph::RunFile run(path);
    EXPECT_FALSE(fs::exists(file("run.xmf")));
  }
  EXPECT_TRUE(RunFileReader::snapshot_groups(path).empty());
}

TEST_F(RunFile, StatusSurvivesTheWriter) {
  const std::string path = file("run.h5");
  {
    slamsph::RunFile run(path);
    run.define_series({"t"});
    run.append_series({0.5});
    run.set_status("failed", "NaN in x");
    // Readable while the writer is still open: set_status flushed.
    EXPECT_EQ(RunFileReader::string_attribute(path, "status"), "failed");
    EXPECT_EQ(RunFileReader::series(path, "t"), std::vector<double>{0.5});
  }
  EXPECT_EQ(RunFileReader::string_attribute(path, "status"), "failed");
  EXPECT_EQ(RunFileReader::string_attribute(path, "diagnosis"), "NaN in x");
}

TEST_F(RunFile, CreatingInMissingDirectoryThrows) {
  const std::string path = file("no/such/dir/run.h5");
  try {
    slamsph::RunFile run(path);
    FAIL() << "expected RunFileError";
  } catch (const RunFileError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST_F(RunFile, ReaderThrowsOnMissingThings) {
  const std::string path = file("run.h5");
  { slamsph::RunFile run(path); }
  EXPECT_THROW(RunFileReader::string_attribute(path, "no_such_attribute"), RunFileError);
  EXPECT_THROW(RunFileReader::double_attribute(path, "no_such_attribute"), RunFileError);
  EXPECT_THROW(RunFileReader::series(path, "t"), RunFileError);
  EXPECT_THROW(RunFileReader::snapshot_dataset(path, "000000", "x"), RunFileError);
  EXPECT_THROW(RunFileReader::string_attribute(file("missing.h5"), "status"), RunFileError);
  EXPECT_THROW(RunFileReader::snapshot_groups(file("missing.h5")), RunFileError);
}

}  // namespace
