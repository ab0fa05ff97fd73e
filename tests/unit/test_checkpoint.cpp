#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <unistd.h>
#include <filesystem>
#include <fstream>

#include "core/checkpoint.hpp"
#include "core/errors.hpp"

using namespace crater;
namespace fs = std::filesystem;

namespace {

struct Fixture {
  Grid g;
  FieldRegistry reg;
  std::vector<double> a, b;
  std::vector<Front> fronts;
  CheckpointHeader h;
  Fixture() {
    g.cells = {7, 5};
    g.upper = {0.7, 0.5};
    reg.add("levelset/x", Location::cell, a, g);
    reg.add("kinematics/u", Location::node, b, g);
    for (std::size_t k = 0; k < a.size(); ++k) a[k] = std::sin(double(k)) * 1e-3;
    for (std::size_t k = 0; k < b.size(); ++k) b[k] = 1.0 / (1.0 + double(k));
    Front f;
    f.name = "x";
    f.body = "x";
    f.x = {0.1, 0.2, 0.15};
    f.y = {0.1, 0.1, 0.2};
    f.attributes.push_back({"label", {1, 2, 3}});
    Front empty;
    empty.name = "crack";
    empty.closed = false;
    fronts = {f, empty};
    h.cycle = 12;
    h.time = 0.125;
    h.dt = 1e-3;
    h.output_index = 3;
    h.scene_text = "[scene]\nname = \"x\"\n";
    h.producer = "test";
  }
};

fs::path temp_dir(const char* name) {
  fs::path d = fs::temp_directory_path() / ("crater_unit_" + std::string(name) + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST(Checkpoint, RoundTripIsBitForBitAndLeavesNoTemporary) {
  Fixture w;
  fs::path d = temp_dir("rt");
  std::string p = (d / "0003.h5").string();
  write_checkpoint(p, w.h, w.g, w.reg, w.fronts);
  std::size_t files = 0;
  for (auto& e : fs::directory_iterator(d)) { (void)e; ++files; }
  EXPECT_EQ(files, 1u);  // the temporary was renamed

  Grid g;
  CheckpointHeader h = read_checkpoint_header(p, &g);
  EXPECT_EQ(h.cycle, 12);
  EXPECT_EQ(h.time, 0.125);
  EXPECT_EQ(h.scene_text, w.h.scene_text);
  EXPECT_EQ(g.cells, w.g.cells);
  Fixture r;
  std::fill(r.a.begin(), r.a.end(), 0.0);
  std::fill(r.b.begin(), r.b.end(), 0.0);
  std::vector<Front> fronts;
  read_checkpoint_data(p, r.reg, fronts);
  EXPECT_EQ(0, std::memcmp(r.a.data(), w.a.data(), w.a.size() * sizeof(double)));
  EXPECT_EQ(0, std::memcmp(r.b.data(), w.b.data(), w.b.size() * sizeof(double)));
  ASSERT_EQ(fronts.size(), 2u);
  EXPECT_EQ(fronts[1].name, "x");  // read back in name order
  EXPECT_EQ(fronts[1].x, w.fronts[0].x);
  EXPECT_EQ(fronts[1].attributes.at(0).second, w.fronts[0].attributes[0].second);
  EXPECT_FALSE(fronts[0].closed);
  EXPECT_TRUE(fronts[0].x.empty());
  fs::remove_all(d);
}

TEST(Checkpoint, ReaderRefusesMissingFieldTruncationAndForeignFiles) {
  Fixture w;
  fs::path d = temp_dir("bad");
  std::string p = (d / "0000.h5").string();
  write_checkpoint(p, w.h, w.g, w.reg, w.fronts);
  // A registry asking for a field the file lacks.
  Fixture r;
  std::vector<double> extra;
  r.reg.add("materials/al/rho", Location::cell, extra, r.g);
  std::vector<Front> fronts;
  try {
    read_checkpoint_data(p, r.reg, fronts);
    FAIL() << "missing field accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("materials/al/rho: missing"), std::string::npos) << e.what();
  }
  // Truncated to half its size.
  auto size = fs::file_size(p);
  fs::resize_file(p, size / 2);
  EXPECT_THROW(read_checkpoint_header(p), InputError);
  // Not HDF5 at all.
  std::ofstream(d / "junk.h5") << "not a checkpoint";
  EXPECT_THROW(read_checkpoint_header((d / "junk.h5").string()), InputError);
  fs::remove_all(d);
}

// A time series (the budget log) round-trips with its columns, empty or not, and a reader
// whose scene has other columns, or a file of the previous schema, is refused by name.
TEST(Checkpoint, SeriesRoundTripAndColumnsChecked) {
  fs::path d = temp_dir("series");
  for (int rows : {0, 3}) {
    Fixture w;
    std::vector<std::string> cols = {"time", "cycle", "al_mass"};
    std::vector<double> data;
    for (int k = 0; k < rows * 3; ++k) data.push_back(0.1 * k + 1e-17);
    w.reg.add_series("multimaterial/budget", cols, data);
    const std::string p = (d / ("s" + std::to_string(rows) + ".h5")).string();
    write_checkpoint(p, w.h, w.g, w.reg, w.fronts);
    Fixture r;
    std::vector<double> back = {42.0};
    r.reg.add_series("multimaterial/budget", cols, back);
    std::vector<Front> fronts;
    read_checkpoint_data(p, r.reg, fronts);
    EXPECT_EQ(back, data) << rows << " rows";
    Fixture o;
    std::vector<std::string> other = {"time", "cycle", "cu_mass"};
    o.reg.add_series("multimaterial/budget", other, back);
    try {
      read_checkpoint_data(p, o.reg, fronts);
      FAIL() << "mismatched columns accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("/series/multimaterial/budget: columns 'time,cycle,al_mass'"), std::string::npos)
          << e.what();
    }
  }
  fs::remove_all(d);
}
