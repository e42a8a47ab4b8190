#include <gtest/gtest.h>

#include <cstring>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "render/image.h"
#include "render/png_writer.h"
#include "run_program.h"

namespace brownout {
namespace {

namespace fs = std::filesystem;
using testing::run_brownout;

fs::path fresh_dir(const std::string& name) { return testing::fresh_dir("cli-out", name); }
std::string bytes(const fs::path& p) { return testing::file_bytes(p); }

TEST(Cli, HelpListsCommands) {
  const auto r = run_brownout("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("render SCENE"), std::string::npos);
  EXPECT_NE(r.output.find("diff A.png B.png"), std::string::npos);
  EXPECT_EQ(run_brownout("render --help").exit_code, 0);
  EXPECT_EQ(run_brownout("diff --help").exit_code, 0);
  EXPECT_EQ(run_brownout("fly").exit_code, 2);
}

TEST(Cli, RenderWritesEveryFrameAndNoTemporaries) {
  const fs::path out = fresh_dir("all");
  const auto r = run_brownout("render tests/data/valid_scene.yaml --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(out)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"frame_000000.png", "frame_000001.png",
                                             "frame_000002.png"}));
  const render::Image image = render::read_png(out / "frame_000001.png");
  EXPECT_EQ(image.width, 64);
  EXPECT_EQ(image.height, 36);
}

TEST(Cli, FramesRangeAndSizeOverride) {
  const fs::path out = fresh_dir("range");
  const auto r = run_brownout("render tests/data/valid_scene.yaml --frames 1:2 --width 40 --height 30 --out " +
                              out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(out / "frame_000000.png"));
  ASSERT_TRUE(fs::exists(out / "frame_000001.png"));
  EXPECT_FALSE(fs::exists(out / "frame_000002.png"));
  EXPECT_EQ(render::read_png(out / "frame_000001.png").width, 40);
}

TEST(Cli, TwoRunsGiveBitIdenticalPngs) {
  const fs::path a = fresh_dir("det_a"), b = fresh_dir("det_b");
  ASSERT_EQ(run_brownout("render tests/golden/terrain_cloud.yaml --quiet --out " + a.string()).exit_code, 0);
  ASSERT_EQ(run_brownout("render tests/golden/terrain_cloud.yaml --quiet --out " + b.string()).exit_code, 0);
  EXPECT_EQ(bytes(a / "frame_000000.png"), bytes(b / "frame_000000.png"));
}

TEST(Cli, ProbeWritesMeanPeakAndRmsPerPoint) {
  // Half a second of a UH-60M hover (the wake has not reached the ground
  // yet): the columns, and per point |peak| >= |mean|, RMS >= 0 and the
  // largest speed at least the mean speed.
  const fs::path out = fresh_dir("probe");
  fs::create_directories(out);
  const auto r = run_brownout("probe scenes/probe/uh60m_hover_1r.yaml --points tests/data/probe_points.csv "
                              "--from 0.25 --to 0.5 --quiet --out " + (out / "v.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(out / "v.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "x,y,z,u,v,w,u_peak,v_peak,w_peak,speed_peak,u_rms,v_rms,w_rms");
  int rows = 0;
  for (std::string line; std::getline(in, line); ++rows) {
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 13u) << line;
    for (int c = 0; c < 3; ++c) {
      EXPECT_GE(std::abs(v[6 + c]), std::abs(v[3 + c]) - 1e-6) << line;
      EXPECT_GE(v[10 + c], 0.0) << line;
    }
    EXPECT_GE(v[9], std::hypot(v[3], v[4], v[5]) - 1e-6) << line;
  }
  EXPECT_EQ(rows, 2);
}

TEST(Cli, ExactFlagRendersTheReferencePass) {
  // --exact shades every cluster at every pixel; inside the cloud the
  // default (multi-resolution) frame differs from it, within the golden
  // tolerance, and the scene key dust.exact is the same switch.
  const fs::path fast = fresh_dir("fast"), exact = fresh_dir("exact");
  ASSERT_EQ(run_brownout("render tests/golden/eye_inside_smooth.yaml --quiet --out " + fast.string()).exit_code, 0);
  ASSERT_EQ(run_brownout("render tests/golden/eye_inside_smooth.yaml --quiet --exact --out " + exact.string()).exit_code, 0);
  EXPECT_NE(bytes(fast / "frame_000000.png"), bytes(exact / "frame_000000.png"));
  const auto d = run_brownout("diff " + (exact / "frame_000000.png").string() + " " +
                              (fast / "frame_000000.png").string());
  EXPECT_EQ(d.exit_code, 0) << d.output;
  const fs::path key = fresh_dir("exact_key");
  ASSERT_EQ(run_brownout("render tests/data/eye_inside_exact.yaml --quiet --out " + key.string()).exit_code, 0);
  EXPECT_EQ(bytes(key / "frame_000000.png"), bytes(exact / "frame_000000.png"));
}

TEST(Cli, VideoHasTheFramesSizeAndRate) {
  const fs::path out = fresh_dir("video");
  const auto r = run_brownout("render tests/data/valid_scene.yaml --quiet --out " + out.string() +
                              " --video " + (out / "v.mp4").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(fs::exists(out / "v.mp4"));
  // ffprobe (from the ffmpeg package) counts the decoded frames.
  const std::string probe = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                            "stream=nb_read_frames,width,height,r_frame_rate -of csv=p=0 '" +
                            (out / "v.mp4").string() + "' > '" + (out / "probe.txt").string() + "'";
  ASSERT_EQ(std::system(probe.c_str()), 0);
  std::ifstream in(out / "probe.txt");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "64,36,30/1,3") << line;
  // No temporary is left beside it.
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

std::string probe_video(const fs::path& video) {
  const fs::path txt = video.string() + ".probe.txt";
  const std::string probe = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                            "stream=nb_read_frames,width,height,r_frame_rate -of csv=p=0 '" +
                            video.string() + "' > '" + txt.string() + "'";
  if (std::system(probe.c_str()) != 0) return "ffprobe failed";
  std::ifstream in(txt);
  std::string line;
  std::getline(in, line);
  return line;
}

TEST(Cli, SeveralViewsGoToTheirOwnFoldersAndVideos) {
  const fs::path out = fresh_dir("views");
  const auto r = run_brownout("render tests/data/views_small.yaml --out " + out.string() + " --video " +
                              (out / "brief.mp4").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* view : {"cockpit", "chase", "observer"}) {
    for (int k = 0; k < 4; ++k) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%06d.png", k);
      EXPECT_TRUE(fs::exists(out / view / name)) << view << " " << name;
    }
    EXPECT_EQ(probe_video(out / (std::string("brief_") + view + ".mp4")), "96,54,10/1,4") << view;
  }
  // The views differ (the chase and observer cameras see the aircraft).
  EXPECT_NE(bytes(out / "chase" / "frame_000000.png"), bytes(out / "observer" / "frame_000000.png"));
  // Not a terminal: one plain progress line per 10%, then the split timing.
  EXPECT_NE(r.output.find("100%: 4/4 frames"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("per frame: physics"), std::string::npos) << r.output;
  // The render time split by stage: every stage named, and the stages
  // (timed inside the render's window) summing to no more than it.
  const size_t render_at = r.output.find("render "), split_at = r.output.find("render per frame, ms: ");
  ASSERT_NE(render_at, std::string::npos);
  ASSERT_NE(split_at, std::string::npos) << r.output;
  const double render_ms = std::stod(r.output.substr(render_at + 7));
  double stages = 0;
  for (const char* stage : {"aircraft shadow ", "lighting ", "sky/terrain/aircraft ", "discs ", "dust ",
                            "dust over discs ", "resolve ", "overlay "}) {
    const size_t at = r.output.find(stage, split_at);
    ASSERT_NE(at, std::string::npos) << stage << " missing: " << r.output;
    stages += std::stod(r.output.substr(at + std::strlen(stage)));
  }
  EXPECT_LE(stages, render_ms + 0.4) << r.output;  // each printed to 0.05 ms
  EXPECT_GT(stages, 0.0);
  const auto quiet = run_brownout("render tests/data/views_small.yaml --quiet --frames 0:1 --out " +
                                  fresh_dir("views_quiet").string());
  EXPECT_EQ(quiet.exit_code, 0);
  EXPECT_EQ(quiet.output, "");
}

TEST(Cli, AircraftModelIsDrawnInsteadOfTheOutline) {
  // The model is a red box; the built outline is olive drab.
  auto red_pixels = [](const fs::path& png) {
    const render::Image img = render::read_png(png);
    int n = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        const std::uint8_t* p = img.pixel(x, y);
        n += p[0] > 80 && p[0] > 3 * p[1] && p[0] > 3 * p[2];
      }
    return n;
  };
  const fs::path model = fresh_dir("model"), outline = fresh_dir("outline");
  ASSERT_EQ(run_brownout("render tests/data/model_aircraft.yaml --quiet --out " + model.string()).exit_code, 0);
  ASSERT_EQ(run_brownout("render tests/data/views_small.yaml --quiet --frames 0:1 --out " + outline.string()).exit_code, 0);
  EXPECT_GT(red_pixels(model / "frame_000000.png"), 20);
  EXPECT_EQ(red_pixels(outline / "observer" / "frame_000000.png"), 0);
}

TEST(Cli, OddVideoSizeIsPaddedToEven) {
  const fs::path out = fresh_dir("video_odd");
  const auto r = run_brownout("render tests/data/valid_scene.yaml --quiet --width 63 --height 35 --out " +
                              out.string() + " --video " + (out / "v.mp4").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(probe_video(out / "v.mp4"), "64,36,30/1,3");
}

TEST(Cli, EglBackendRenders) {
  const fs::path out = fresh_dir("egl");
  const auto r = run_brownout("render tests/data/valid_scene.yaml --gl egl --frames 0:1 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "frame_000000.png"));
}

TEST(Cli, DiffExitCodes) {
  const fs::path out = fresh_dir("diff");
  ASSERT_EQ(run_brownout("render tests/data/valid_scene.yaml --frames 0:1 --out " + out.string()).exit_code, 0);
  const fs::path frame = out / "frame_000000.png";
  EXPECT_EQ(run_brownout("diff " + frame.string() + " " + frame.string()).exit_code, 0);
  // A frame of another scene differs far beyond tolerance: exit 1, diff image written.
  render::Image other = render::read_png(frame);
  for (size_t i = 0; i < other.rgba.size(); i += 4) other.rgba[i] = 255 - other.rgba[i];
  render::write_png_atomic(out / "other.png", other);
  const auto r = run_brownout("diff " + frame.string() + " " + (out / "other.png").string() +
                              " --diff-out " + (out / "d.png").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("FAIL"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "d.png"));
}

}  // namespace
}  // namespace brownout

namespace brownout {
namespace {

// One column of airborne mass per cover, named after it; together they are
// the airborne mass.
TEST(Cli, MetricsGiveAirborneMassByCover) {
  const fs::path out = testing::fresh_dir("cli-out", "metrics_by_cover");
  const auto r = run_brownout("metrics tests/data/two_materials_metrics.yaml --out " + (out / "m.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::istringstream csv(testing::file_bytes(out / "m.csv"));
  std::string header, line, last;
  std::getline(csv, header);
  EXPECT_NE(header.find(",cloud_radius_m,airborne_kg_desert_pavement,airborne_kg_field"), std::string::npos)
      << header;
  int rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    last = line;
  }
  EXPECT_EQ(rows, 61);
  std::vector<double> v;
  std::stringstream cells(last);
  for (std::string cell; std::getline(cells, cell, ',');) v.push_back(std::stod(cell));
  ASSERT_EQ(v.size(), 11u);
  const double airborne = v[5], pavement = v[9], field = v[10];
  EXPECT_GT(field, 0.0);
  EXPECT_GT(field, pavement);  // the fine dust lifts, the pavement hardly
  EXPECT_NEAR(pavement + field, airborne, 1e-5 * airborne);  // %.6g in the CSV
}

}  // namespace
}  // namespace brownout
