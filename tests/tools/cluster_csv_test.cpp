#include "tools/scene/cluster_csv.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/error.h"
#include "run_program.h"
#include "tools/job/flight_job.h"
#include "tools/scene/scene.h"

namespace brownout::tools {
namespace {

const Eigen::Vector3f kGrey(0.5f, 0.5f, 0.5f);

TEST(ClusterCsv, ReadsRowsWithAndWithoutColour) {
  auto c = parse_cluster_csv("x,y,z,sigma,count,diameter\n1,2,3,4,5e10,1e-5\n\n", "c.csv", kGrey);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].position, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(c[0].sigma, 4);
  EXPECT_EQ(c[0].color, kGrey);
  c = parse_cluster_csv("diameter,count,sigma,z,y,x,r,g,b\r\n1e-5,1,2,3,4,5,1,0,0.25\r\n", "c.csv", kGrey);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].position, Eigen::Vector3d(5, 4, 3));
  EXPECT_EQ(c[0].color, Eigen::Vector3f(1, 0, 0.25f));
}

TEST(ClusterCsv, ErrorsNameFileLineRowAndColumn) {
  try {
    parse_cluster_csv("x,y,z,sigma,count,diameter\n1,2,3,4,5,1e-5\n1,2,3,0,5,1e-5\n", "c.csv", kGrey);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "c.csv:3: row 2: sigma: must be > 0 (got 0)");
  }
  EXPECT_THROW(parse_cluster_csv("x,y,z,sigma,count,diameter\n1,2,3,4,inf,1e-5\n", "c.csv", kGrey),
               InputError);
  EXPECT_THROW(parse_cluster_csv("x,y,z,sigma,count,diameter\n1,2,3,4,5,1e-5,7\n", "c.csv", kGrey),
               InputError);
  EXPECT_THROW(parse_cluster_csv("x,y,z,sigma,count,diameter,x\n", "c.csv", kGrey), InputError);
}

TEST(ClusterCsv, AcceptsAByteOrderMarkAndOldMacLineEnds) {
  // Spreadsheets write a UTF-8 byte-order mark; classic Mac OS ended lines with CR alone.
  auto c = parse_cluster_csv("\xef\xbb\xbfx,y,z,sigma,count,diameter\n1,2,3,4,5e10,1e-5\n", "c.csv", kGrey);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].position.x(), 1);
  c = parse_cluster_csv("x,y,z,sigma,count,diameter\r1,2,3,4,5e10,1e-5\r6,7,8,4,5e10,1e-5\r", "c.csv", kGrey);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[1].position.x(), 6);
}

TEST(ClusterCsv, MessagesShowControlCharactersPrintably) {
  try {
    parse_cluster_csv(std::string("x,y,z,sigma,count,diameter\n1,2,3\0x,4,5e10,1e-5\n", 47), "c.csv", kGrey);
    FAIL() << "a NUL in a cell was accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "c.csv:2: row 1: z: not a number ('3\\0x')");
  }
  try {
    parse_cluster_csv("x,y,z,sigma,count,diameter\n1,2,\x1b[31m,4,5e10,1e-5\n", "c.csv", kGrey);
    FAIL() << "an escape sequence was accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "c.csv:2: row 1: z: not a number ('\\x1b[31m')");
  }
}

TEST(ClusterCsv, RowsBeyondTheCapAreRefusedBeforeTheyAreStored) {
  // Blank lines cost nothing to make and are counted like rows: the cap
  // is checked on the line count, before any value is parsed.
  const std::string text = "x,y,z,sigma,count,diameter\n" + std::string(10'000'001, '\n');
  try {
    parse_cluster_csv(text, "big.csv", kGrey);
    FAIL() << "ten million and one lines were accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("at most 10000000 rows"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("MiB"), std::string::npos) << e.what();
  }
}

TEST(ClusterCsv, AFileWithTooManyRowsIsRefusedBeforeItsTextIsHeld) {
  const std::filesystem::path path = std::filesystem::path(BROWNOUT_TEST_BINARY_DIR) / "too_many_rows.csv";
  {
    std::ofstream out(path, std::ios::binary);
    out << "x,y,z,sigma,count,diameter\r\n" << std::string(10'000'001, '\n');
  }
  try {
    read_cluster_csv(path, kGrey);
    FAIL() << "ten million and one lines were accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("10000002 lines; at most 10000000 rows"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(ClusterCsv, ValuesThatBreakFloatRenderingAreRefused) {
  const std::string head = "x,y,z,sigma,count,diameter\n0,0,5,3,2e11,1e-5\n";
  for (const char* row : {"0,0,5,1e-300,2e11,1e-5", "0,0,5,3,1e308,1e-5", "1e39,0,5,3,2e11,1e-5",
                          "0,0,5,3e5,2e11,1e-5", "0,0,5,3,2e11,1e-12"})
    EXPECT_THROW(parse_cluster_csv(head + row + "\n", "c.csv", kGrey), InputError) << row;
  // The edges of the ranges are accepted.
  EXPECT_EQ(parse_cluster_csv(head + "1e6,-1e6,5,1e-3,1e20,0.01\n", "c.csv", kGrey).size(), 2u);
}

TEST(ClusterCsv, DetailColumnsAreReadAndCheckedAndOriginTakesAllThree) {
  const std::string head = "x,y,z,sigma,count,diameter,origin_x,origin_y,origin_z,age,detail_amplitude,detail_scale\n";
  auto c = parse_cluster_csv(head + "1,2,3,4,5e10,1e-5,-7,8.5,0.25,12.5,0.35,4\n", "c.csv", kGrey);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].origin, Eigen::Vector3d(-7, 8.5, 0.25));
  EXPECT_EQ(c[0].age, 12.5);
  EXPECT_EQ(c[0].detail_amplitude, 0.35f);
  EXPECT_EQ(c[0].detail_scale, 4.0f);
  // Without them a row holds still with fine_dust's lumps.
  c = parse_cluster_csv("x,y,z,sigma,count,diameter\n1,2,3,4,5e10,1e-5\n", "c.csv", kGrey);
  EXPECT_EQ(c[0].origin, c[0].position);
  EXPECT_EQ(c[0].age, 0.0);
  EXPECT_EQ(c[0].detail_amplitude, float(physics::kDefaultDetailAmplitude));
  const std::pair<const char*, const char*> bad[] = {
      {"1,2,3,4,5e10,1e-5,-7,8.5,2e6,12.5,0.35,4", "c.csv:2: row 1: origin_z: must be within"},
      {"1,2,3,4,5e10,1e-5,-7,8.5,0.25,-1,0.35,4", "c.csv:2: row 1: age: must be in [0, 86400] s (got -1)"},
      {"1,2,3,4,5e10,1e-5,-7,8.5,0.25,1e5,0.35,4", "c.csv:2: row 1: age: must be in [0, 86400] s"},
      {"1,2,3,4,5e10,1e-5,-7,8.5,0.25,1,1.5,4", "c.csv:2: row 1: detail_amplitude: must be in [0, 1] (got 1.5)"},
      {"1,2,3,4,5e10,1e-5,-7,8.5,0.25,1,0.5,0.01", "c.csv:2: row 1: detail_scale: must be in [0.1, 20] m"},
      {"1,2,3,4,5e10,1e-5,-7,8.5,0.25,1,0.5,nan", "c.csv:2: row 1: detail_scale:"}};
  for (const auto& [row, message] : bad) {
    try {
      parse_cluster_csv(head + row + "\n", "c.csv", kGrey);
      ADD_FAILURE() << row << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(message, 0), 0u) << e.what();
    }
  }
  try {
    parse_cluster_csv("x,y,z,sigma,count,diameter,origin_x,origin_y\n1,2,3,4,5e10,1e-5,1,2\n", "c.csv", kGrey);
    FAIL() << "half an origin was accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "c.csv:1: header: give all of origin_x,origin_y,origin_z or none of them");
  }
}

TEST(ClusterCsv, ASnapshotDrawnAgainIsTheFlightsClustersBitForBit) {
  // What `snapshot` writes is what the frame at that time drew: every
  // field the renderer reads, to the last bit (the lit frames' lumps read
  // origin, age and the cover's detail).
  const std::string scene = std::string(BROWNOUT_TEST_SOURCE_DIR) + "/tests/data/flight_small.yaml";
  const std::filesystem::path out = std::filesystem::path(BROWNOUT_TEST_BINARY_DIR) / "snapshot_round_trip.csv";
  ASSERT_EQ(testing::run_brownout("snapshot " + scene + " --at 1.5 --out " + out.string()).exit_code, 0);
  const std::vector<physics::Cluster> read = read_cluster_csv(out, kGrey);
  const Scene flight = load_scene(scene);  // the job keeps a reference
  FlightJob job(flight);
  job.advance_to(1.5);
  const std::vector<physics::Cluster> flown = job.simulation().render_clusters();
  ASSERT_EQ(read.size(), flown.size());
  ASSERT_GT(flown.size(), 10u);
  size_t carried = 0;
  for (size_t i = 0; i < flown.size(); ++i) {
    const physics::Cluster &a = read[i], &b = flown[i];
    EXPECT_EQ(a.position, b.position) << i;
    EXPECT_EQ(a.sigma, b.sigma) << i;
    EXPECT_EQ(a.count, b.count) << i;
    EXPECT_EQ(a.diameter, b.diameter) << i;
    EXPECT_EQ(a.color, b.color) << i;
    EXPECT_EQ(a.origin, b.origin) << i;
    EXPECT_EQ(a.age, b.age) << i;
    EXPECT_EQ(a.detail_amplitude, b.detail_amplitude) << i;
    EXPECT_EQ(a.detail_scale, b.detail_scale) << i;
    carried += (b.origin - b.position).norm() > 0.1 && b.age > 0.0;
  }
  EXPECT_GT(carried, flown.size() / 2);  // the flight's clusters moved since their release
  std::filesystem::remove(out);
}

}  // namespace
}  // namespace brownout::tools
