// brownout sweep: the product and listed cases, the figures against the
// metrics series they come from, a failing case, resume, MPI and the chart.
// The flights are 1.5 s of a UH-60M over a 2,000-cluster budget
// (tests/data/sweep_base.yaml): about half a second each.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "render/png_writer.h"
#include "run_program.h"
#include "tools/job/mpi_session.h"
#include "tools/sweep/sweep_case.h"
#include "tools/sweep/sweep_file.h"
#include "tools/sweep/sweep_journal.h"
#include "tools/sweep/sweep_table.h"
#include "tools/job/work_queue.h"

namespace brownout {
namespace {

namespace fs = std::filesystem;
using testing::run_brownout;

const fs::path kSource = BROWNOUT_TEST_SOURCE_DIR;

fs::path fresh_dir(const std::string& name) {
  const fs::path p = testing::fresh_dir("sweep-out", name);
  fs::create_directories(p);
  return p;
}

std::vector<std::vector<std::string>> read_csv(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(p);
  for (std::string line; std::getline(in, line);) rows.push_back(tools::split_csv_line(line));
  return rows;
}

// The CSV without its wall-time column: the one column that differs
// between two runs of the same sweep (it is measured).
std::string without_wall_time(const fs::path& p) {
  std::string out;
  for (const auto& row : read_csv(p)) {
    for (size_t i = 0; i < row.size(); ++i)
      if (i + 2 != row.size()) out += row[i] + "|";
    out += "\n";
  }
  return out;
}

size_t column(const std::vector<std::string>& header, const std::string& name) {
  return size_t(std::find(header.begin(), header.end(), name) - header.begin());
}

TEST(Sweep, ProductRunsEveryCaseAxisZeroSlowestAndDrawsTheChart) {
  const fs::path out = fresh_dir("product");
  const auto r = run_brownout("sweep tests/data/sweep_product.yaml --quiet --out " + (out / "r.csv").string() +
                              " --plot " + (out / "r.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = read_csv(out / "r.csv");
  ASSERT_EQ(rows.size(), 5u);
  const auto& h = rows[0];
  EXPECT_EQ(h[0], "case");
  EXPECT_EQ(h[1], "ground_cover.preset");
  EXPECT_EQ(h[2], "aircraft.weight");
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"fine_dust", "16000 lb"}, {"fine_dust", "22000 lb"}, {"desert_sand", "16000 lb"}, {"desert_sand", "22000 lb"}};
  for (size_t c = 0; c < 4; ++c) {
    ASSERT_EQ(rows[c + 1].size(), h.size());
    EXPECT_EQ(rows[c + 1][0], std::to_string(c));
    EXPECT_EQ(rows[c + 1][1], expected[c].first);
    EXPECT_EQ(rows[c + 1][2], expected[c].second);
    EXPECT_EQ(rows[c + 1].back(), "") << "case " << c << " failed";
  }
  // A heavier aircraft lifts more of the same dust.
  const size_t mass = column(h, "peak_airborne_mass_kg");
  EXPECT_GT(std::stod(rows[2][mass]), std::stod(rows[1][mass]));
  EXPECT_FALSE(fs::exists(out / "r.csv.journal"));

  // The chart: its size, and both series' colours on it (blue, red).
  const render::Image png = render::read_png(out / "r.png");
  EXPECT_EQ(png.width, 960);
  EXPECT_EQ(png.height, 540);
  int blue = 0, red = 0;
  for (int y = 0; y < png.height; ++y)
    for (int x = 0; x < png.width; ++x) {
      const std::uint8_t* p = png.pixel(x, y);
      blue += p[0] == 30 && p[1] == 90 && p[2] == 200;
      red += p[0] == 210 && p[1] == 50 && p[2] == 40;
    }
  EXPECT_GT(blue, 100);
  EXPECT_GT(red, 100);
}

TEST(Sweep, ListedCaseFiguresAreTheMetricsSeriesReduced) {
  // Case 0 sets the base scene's own values: its row must be the reduction
  // of what brownout metrics writes for the base scene, figure by figure.
  const fs::path out = fresh_dir("listed");
  ASSERT_EQ(run_brownout("sweep tests/data/sweep_cases.yaml --quiet --jobs 1 --out " + (out / "r.csv").string()).exit_code, 0);
  ASSERT_EQ(run_brownout("metrics tests/data/sweep_base.yaml --out " + (out / "m.csv").string()).exit_code, 0);
  const auto rows = read_csv(out / "r.csv");
  const auto series = read_csv(out / "m.csv");
  ASSERT_EQ(rows.size(), 4u);
  const auto& h = rows[0];
  EXPECT_EQ(rows[1][column(h, "trajectory.keyframes[1].position")], "[0, 0, 3]");
  EXPECT_EQ(rows[2][column(h, "wind.speed")], "10 kt");

  // The reduction done here from the printed series: first frame below 0.5
  // and 0.1, minimum, frames below 0.5 / fps, peaks.
  const size_t t = 0, alt = 1, fraction = 4, mass = 5, height = 7, radius = 8;
  std::string below_half, alt_half, below_tenth, alt_tenth;
  double min_fraction = 1, peak_mass = 0, peak_height = 0, peak_radius = 0;
  int frames_below = 0;
  for (size_t i = 1; i < series.size(); ++i) {
    const auto& s = series[i];
    const double f = std::stod(s[fraction]);
    if (f < 0.5 && below_half.empty()) below_half = s[t], alt_half = s[alt];
    if (f < 0.1 && below_tenth.empty()) below_tenth = s[t], alt_tenth = s[alt];
    frames_below += f < 0.5;
    min_fraction = std::min(min_fraction, f);
    peak_mass = std::max(peak_mass, std::stod(s[mass]));
    peak_height = std::max(peak_height, std::stod(s[height]));
    peak_radius = std::max(peak_radius, std::stod(s[radius]));
  }
  ASSERT_FALSE(below_half.empty()) << "the base flight must go below 0.5 for this test to mean something";
  const auto& row = rows[1];
  EXPECT_EQ(row[column(h, "t_below_half_s")], below_half);
  EXPECT_EQ(row[column(h, "radar_altitude_below_half_m")], alt_half);
  EXPECT_EQ(row[column(h, "t_below_tenth_s")], below_tenth);
  EXPECT_EQ(row[column(h, "radar_altitude_below_tenth_m")], alt_tenth);
  EXPECT_DOUBLE_EQ(std::stod(row[column(h, "min_visible_fraction")]), min_fraction);
  // 30 fps: the time below is a whole number of frames; %.6f prints it.
  EXPECT_NEAR(std::stod(row[column(h, "time_below_half_s")]), frames_below / 30.0, 1e-6);
  EXPECT_DOUBLE_EQ(std::stod(row[column(h, "peak_airborne_mass_kg")]), peak_mass);
  EXPECT_DOUBLE_EQ(std::stod(row[column(h, "peak_cloud_height_m")]), peak_height);
  EXPECT_DOUBLE_EQ(std::stod(row[column(h, "peak_cloud_radius_m")]), peak_radius);
  // Case 2 hovers at 8 m: the ground stays visible, so the crossings are blank.
  EXPECT_EQ(rows[3][column(h, "t_below_half_s")], "");
  EXPECT_EQ(rows[3][column(h, "radar_altitude_below_tenth_m")], "");
  EXPECT_EQ(rows[3][column(h, "min_visible_fraction")], "1.000000");
}

TEST(Sweep, FailingCaseReportsItsErrorInItsRowAndTheOthersRun) {
  // A case the physics cannot fly, as if it had passed the checks: its
  // aircraft ends below the ground. The queue must carry on around it.
  tools::SweepSpec sweep = tools::load_sweep(kSource / "tests/data/sweep_cases.yaml");
  sweep.cases[1][0].value = tools::YamlDocument::parse("[0, 0, -50]", "t.yaml");
  sweep.cases[1][0].label = "[0, 0, -50]";
  const tools::MpiSession world;  // no launcher here: a world of one
  std::map<size_t, std::string> rows;
  tools::run_work_queue(world, {0, 1, 2}, 2, [&](size_t i) { return tools::run_sweep_case(sweep, i); },
                        [&](size_t i, const std::string& row) { rows[i] = row; });
  ASSERT_EQ(rows.size(), 3u);
  const auto failed = tools::split_csv_line(rows[1]);
  EXPECT_NE(failed.back().find("trajectory.keyframes"), std::string::npos) << rows[1];
  EXPECT_NE(failed.back().find("below the ground"), std::string::npos) << rows[1];
  EXPECT_EQ(failed[column(tools::split_csv_line(tools::sweep_csv_header(sweep)), "min_visible_fraction")], "");
  EXPECT_EQ(tools::split_csv_line(rows[0]).back(), "");
  EXPECT_EQ(tools::split_csv_line(rows[2]).back(), "");
}

TEST(Sweep, ACaseOverTheTimeLimitFailsInItsRowTheOthersFlyAndTheSweepExitsOne) {
  // From the command line: the middle case of three is a 10-minute flight
  // under a 15 s limit (it takes minutes here); the 0.3 s flights take a
  // fraction of a second (a few under the sanitizers).
  const fs::path out = fresh_dir("time-limit");
  const auto r = run_brownout("sweep tests/data/sweep_time_limit.yaml --jobs 2 --out " + (out / "r.csv").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("1 of 3 case(s) failed"), std::string::npos) << r.output;
  const auto rows = read_csv(out / "r.csv");
  ASSERT_EQ(rows.size(), 4u);
  const auto& h = rows[0];
  EXPECT_EQ(rows[1].back(), "");
  EXPECT_EQ(rows[3].back(), "");
  EXPECT_NE(rows[1][column(h, "min_visible_fraction")], "");
  EXPECT_EQ(rows[2][column(h, "min_visible_fraction")], "");
  EXPECT_NE(rows[2].back().find("time limit: ran past case_time_limit_s = 15 s"), std::string::npos) << rows[2].back();
  EXPECT_NE(rows[2].back().find("of its 599.967 s flight"), std::string::npos) << rows[2].back();
  // It stopped at the limit, not at the end of its flight.
  const double wall = std::stod(rows[2][column(h, "wall_time_s")]);
  EXPECT_GE(wall, 15.0);
  EXPECT_LT(wall, 120.0);
}

TEST(Sweep, ResumeRunsOnlyWhatTheJournalLacksAndWritesTheSameCsv) {
  const fs::path out = fresh_dir("resume");
  const fs::path whole = out / "whole.csv", resumed = out / "resumed.csv";
  ASSERT_EQ(run_brownout("sweep tests/data/sweep_product.yaml --quiet --out " + whole.string()).exit_code, 0);
  const auto rows = read_csv(whole);

  // An interrupted run's journal: case 2 finished (its wall time marked so
  // a re-run would show), case 0 cut off mid-line.
  const tools::SweepSpec sweep = tools::load_sweep(kSource / "tests/data/sweep_product.yaml");
  std::ifstream in(whole);
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  std::string case2 = lines[3];
  const size_t wall = case2.rfind(',', case2.size() - 2);
  case2 = case2.substr(0, wall) + ",99.999,";
  {
    tools::SweepJournal journal(tools::SweepJournal::beside(resumed), sweep.fingerprint, sweep.cases.size(), false);
    journal.append(2, case2);
  }
  {
    std::ofstream partial(tools::SweepJournal::beside(resumed), std::ios::app);
    partial << "0 0,fine_dust,16000 lb,1.3";
  }
  const auto r = run_brownout("sweep tests/data/sweep_product.yaml --resume --out " + resumed.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("3 run now, 1 from the journal"), std::string::npos) << r.output;
  EXPECT_EQ(without_wall_time(resumed), without_wall_time(whole));
  EXPECT_EQ(read_csv(resumed)[3][column(rows[0], "wall_time_s")], "99.999");
  EXPECT_FALSE(fs::exists(tools::SweepJournal::beside(resumed)));
}

TEST(Sweep, ResumeRefusesAnotherSweepsJournal) {
  const fs::path out = fresh_dir("resume-foreign");
  const fs::path csv = out / "r.csv";
  const tools::SweepSpec other = tools::load_sweep(kSource / "tests/data/sweep_cases.yaml");
  { tools::SweepJournal journal(tools::SweepJournal::beside(csv), other.fingerprint, other.cases.size(), false); }
  const auto r = run_brownout("sweep tests/data/sweep_product.yaml --resume --out " + csv.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("belongs to another sweep"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(csv));
  // Without --resume it starts over.
  EXPECT_EQ(run_brownout("sweep tests/data/sweep_product.yaml --quiet --out " + csv.string()).exit_code, 0);
  EXPECT_EQ(read_csv(csv).size(), 5u);
}

TEST(Sweep, MpiRunWritesTheSameCsvAsOneProcess) {
  if (testing::run_command("command -v mpirun >/dev/null 2>&1").exit_code != 0)
    GTEST_SKIP() << "mpirun is not installed (tools/setup.sh installs Open MPI)";
  const fs::path out = fresh_dir("mpi");
  ASSERT_EQ(run_brownout("sweep tests/data/sweep_product.yaml --quiet --jobs 1 --out " + (out / "one.csv").string()).exit_code, 0);
  // Three ranks on however many cores: rank 0 hands out and runs cases too.
  // Open MPI's own allocations at exit are not ours to report under ASan;
  // a launcher that hangs (no usable network, say) fails within minutes.
  const auto r = testing::run_in_source_dir(
      "ASAN_OPTIONS=detect_leaks=0 timeout 300 mpirun --allow-run-as-root -np 3 --oversubscribe '" BROWNOUT_PROGRAM
      "' sweep tests/data/sweep_product.yaml --out " + (out / "mpi.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  if (tools::MpiSession::built_with_mpi())
    EXPECT_NE(r.output.find("on 3 MPI rank(s)"), std::string::npos) << r.output;
  else
    EXPECT_NE(r.output.find("this build has no MPI"), std::string::npos) << r.output;
  EXPECT_EQ(without_wall_time(out / "mpi.csv"), without_wall_time(out / "one.csv"));
}

}  // namespace
}  // namespace brownout
