// brownout render SCENE --out DIR [--frames A:B] [--width W] [--height H]
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>

#include "common/error.h"
#include "render/atomic_file.h"
#include "render/png_writer.h"
#include "render/video_writer.h"
#include "tools/cli/cli_args.h"
#include "tools/cli/commands.h"
#include "tools/job/mpi_session.h"
#include "tools/job/output_folder.h"
#include "tools/job/png_write_queue.h"
#include "tools/cli/progress.h"
#include "tools/job/render_job.h"

namespace brownout::tools {
namespace {

const char* kHelp = R"(usage: brownout render SCENE --out DIR [options]

Renders the frames of SCENE to DIR/frame_NNNNNN.png.

options:
  --out DIR          output folder (created if missing)
  --frames A:B       render frames A to B-1 only (default: all the scene's frames)
  --width W          override the scene's image width (pixels)
  --height H         override the scene's image height (pixels)
  --gl osmesa|egl    OpenGL backend (default osmesa; egl for Mesa >= 25.1)
  --shaders DIR      folder of the GLSL sources (default: the source tree's shaders/)
  --video FILE.mp4   also write the frames as an H.264 MP4 through ffmpeg (odd
                     sizes are padded by a pixel); frames and video from one run
  --crf N            video quality, 0 (lossless) to 51 (default 18)
  --exact            shade every dust cluster at full resolution (the reference
                     pass; slower inside the cloud), as the scene key dust.exact
  --resume           keep the frames already complete in DIR, render the rest
                     (the physics is re-simulated up to the first missing one,
                     or read from --physics)
  --physics F.bin    draw the dust physics stored by brownout simulate instead
                     of simulating it: any frame range, in any order
  --quiet            print nothing but errors (no progress bar)

A scene with several views writes DIR/NAME/frame_NNNNNN.png per view and,
with --video, FILE_NAME.mp4 per view. Progress goes to stderr.

Under an MPI launcher (mpirun -np N brownout render SCENE --physics F.bin
--out DIR) the frames are split between the ranks (frame k to rank k mod N
within the range); each writes its own PNGs. No --video there.
)";

struct FrameRange {
  int first, last;  // [first, last)
};

FrameRange parse_frames(const std::string& text, int count) {
  const auto colon = text.find(':');
  auto number = [&](const std::string& s, int* out) {
    const char* end = s.data() + s.size();
    auto [p, e] = std::from_chars(s.data(), end, *out);
    return !s.empty() && e == std::errc() && p == end;
  };
  FrameRange r{0, count};
  if (colon == std::string::npos || !number(text.substr(0, colon), &r.first) ||
      !number(text.substr(colon + 1), &r.last))
    throw InputError("command line: --frames: must be A:B with whole numbers (got '" + text + "')");
  if (r.first < 0 || r.first >= r.last || r.last > count)
    throw InputError("command line: --frames: " + text + " is not within the scene's " +
                     std::to_string(count) + " frames (0 <= A < B <= " + std::to_string(count) +
                     ")");
  return r;
}

}  // namespace

int command_render(int argc, char** argv) {
  const CliArgs args =
      parse_cli(argc, argv, 2,
                {"--out", "--frames", "--width", "--height", "--gl", "--shaders", "--video", "--crf", "--physics"},
                {"--help", "--quiet", "--resume", "--exact"}, "render");
  if (args.flag("--help")) {
    std::cout << kHelp;
    return 0;
  }
  if (args.positional.size() != 1)
    throw InputError("command line: render takes one SCENE file (see brownout render --help)");
  const auto out = args.option("--out");
  if (!out) throw InputError("command line: --out: required (see brownout render --help)");
  render::GlBackend backend = render::GlBackend::kOsmesa;
  if (const auto gl = args.option("--gl"); gl && !render::parse_gl_backend(*gl, &backend))
    throw InputError("command line: --gl: must be osmesa or egl (got '" + *gl + "')");

  // Validate everything before the first pixel: scene, sizes, frames, folder.
  Scene scene = load_scene(args.positional[0]);
  if (!scene.has_view)
    throw InputError(FileLoc{scene.file.string(), 0}, "camera",
                     "brownout render needs image and camera sections");
  const long width = args.integer_option("--width", 1, kMaxImageSide).value_or(scene.camera.width);
  const long height =
      args.integer_option("--height", 1, kMaxImageSide).value_or(scene.camera.height);
  validate_image_size(width, height, {"command line", 0}, "--width/--height");
  scene.camera.width = int(width);
  scene.camera.height = int(height);
  if (args.flag("--exact")) scene.settings.exact_dust = true;
  validate_render_memory(scene, {"command line", 0}, "--width/--height");
  const FrameRange frames = args.option("--frames")
                                ? parse_frames(*args.option("--frames"), scene.frame_count)
                                : FrameRange{0, scene.frame_count};
  const std::filesystem::path shader_dir = resolve_shader_dir(args.option("--shaders").value_or(""));
  const auto video_path = args.option("--video");
  const int crf = int(args.integer_option("--crf", 0, 51).value_or(18));
  // One folder (and video) per view when the scene lists views.
  const size_t view_count = scene.views.size();
  std::vector<std::filesystem::path> folders, videos;
  for (const ViewSpec& v : scene.views) {
    folders.push_back(scene.views_in_folders ? std::filesystem::path(*out) / v.name : std::filesystem::path(*out));
    if (video_path) {
      std::filesystem::path p = *video_path;
      if (scene.views_in_folders) p.replace_filename(p.stem().string() + "_" + v.name + ".mp4");
      videos.push_back(p);
    }
  }
  if (video_path) {
    if (std::filesystem::path(*video_path).extension() != ".mp4")
      throw InputError("command line: --video: " + *video_path + ": must end in .mp4");
    if (render::find_ffmpeg().empty())
      throw SystemError("--video: the ffmpeg program is not on PATH (install it: apt-get install ffmpeg)");
    const std::filesystem::path folder = std::filesystem::path(*video_path).parent_path();
    prepare_output_folder(folder.empty() ? "." : folder, "--video");
  }
  // A physics file must be this scene's, whole, and sound over the frames
  // drawn (a comparison's strip reads every frame before them).
  std::optional<PhysicsFileReader> stored;
  if (const auto physics = args.option("--physics")) {
    if (!scene.flow || !scene.dust)
      throw InputError("command line: --physics: " + scene.file.string() + " has no dust physics to read "
                       "(it needs aircraft and ground_cover sections)");
    stored.emplace(*physics);
    const PhysicsFileInfo& info = stored->info();
    if (info.scene_fingerprint != scene_fingerprint(scene.file))
      throw InputError("command line: --physics: " + *physics + " was simulated from another scene, or " +
                       scene.file.string() + " changed since (run brownout simulate again)");
    if (info.frame_count != scene.frame_count || info.fps != scene.fps ||
        info.sides != int(scene.compare.empty() ? 1 : 2))
      throw InputError("command line: --physics: " + *physics + " does not hold this scene's frames");
    stored->verify(scene.compare.empty() ? frames.first : 0, frames.last);
  }
  // Under MPI the frames are dealt out: each rank draws every size-th.
  const MpiSession mpi;
  if (mpi.size() > 1 && !stored)
    throw InputError("command line: --physics: required under MPI (each rank draws frames from the stored physics; "
                     "make it with brownout simulate)");
  if (mpi.size() > 1 && video_path)
    throw InputError("command line: --video: not under MPI (the frames are written by several processes)");
  // The mesh is read (and the context made) before the folder is created,
  // so a bad mesh leaves nothing behind.
  RenderJob job(scene, backend, shader_dir);
  if (stored) job.use_physics_file(&*stored);
  const int out_w = job.output_width(), out_h = job.output_height();
  prepare_output_folder(*out, "--out");
  for (const auto& f : folders) prepare_output_folder(f, "--out");
  const bool quiet = args.flag("--quiet") || mpi.rank() != 0, resume = args.flag("--resume");
  const int first = frames.first + mpi.rank(), step = mpi.size();
  const int mine = first < frames.last ? (frames.last - first + step - 1) / step : 0;
  // Temporaries of an interrupted run (".frame_NNNNNN.png.tmpPID", the
  // video's ".NAME.tmpPID.mp4") are stale once their process is gone;
  // another live run's are left alone.
  for (const auto& f : folders)
    render::remove_stale_temporaries(f, [](const std::string& n) {
      return n.rfind("frame_", 0) == 0 && n.size() > 4 && n.compare(n.size() - 4, 4, ".png") == 0;
    });
  for (const auto& v : videos)
    render::remove_stale_temporaries(v.parent_path().empty() ? "." : v.parent_path(),
                                     [&](const std::string& n) { return n == v.filename().string(); });
  std::vector<std::unique_ptr<render::VideoWriter>> video;
  for (const auto& v : videos) video.push_back(std::make_unique<render::VideoWriter>(v, out_w, out_h, scene.fps, crf));
  using Clock = std::chrono::steady_clock;
  double encode_seconds = 0;
  // PNGs are encoded on a writer thread while the next frame is simulated
  // and drawn; two frames in the queue at most.
  PngWriteQueue png_queue(2);
  int rendered = 0, kept = 0, frames_drawn = 0;
  Progress progress(mine, quiet);
  for (int k = first; k < frames.last; k += step) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.png", k);
    // Complete means it decodes at the right size; anything else is redone.
    std::vector<bool> wanted(view_count, true);
    std::vector<render::Image> done(view_count);
    for (size_t v = 0; v < view_count && resume; ++v) {
      const std::filesystem::path path = folders[v] / name;
      if (!std::filesystem::exists(path)) continue;
      try {
        done[v] = render::read_png(path);
        wanted[v] = !(done[v].width == out_w && done[v].height == out_h);
      } catch (const InputError&) {
      }
    }
    std::vector<render::Image> images;
    if (std::count(wanted.begin(), wanted.end(), true) > 0) {
      images = job.render_views(k, wanted);
      ++frames_drawn;
    }
    for (size_t v = 0; v < view_count; ++v) {
      render::Image& image = wanted[v] ? images[v] : done[v];
      const auto t0 = Clock::now();
      if (!video.empty()) video[v]->write(image);
      encode_seconds += std::chrono::duration<double>(Clock::now() - t0).count();
      if (wanted[v]) png_queue.push(folders[v] / name, std::move(image));
      wanted[v] ? ++rendered : ++kept;
    }
    progress.update((k - first) / step + 1);
  }
  // Every PNG on disk before the video is closed and success reported.
  png_queue.finish();
  const auto t_finish = Clock::now();
  for (auto& v : video) v->finish();
  encode_seconds += std::chrono::duration<double>(Clock::now() - t_finish).count();
  progress.finish();
  // Every rank's frames are on disk before rank 0 reports them all.
  const long rendered_all = mpi.sum(rendered), kept_all = mpi.sum(kept);
  mpi.barrier();
  if (!quiet && kept_all) std::cout << "kept " << kept_all << " complete frame(s)\n";
  if (!quiet) {
    std::cout << "rendered " << rendered_all << " frame(s) of " << scene.file.string() << " to " << *out << " ("
              << out_w << "x" << out_h << ", " << job.context().renderer()
              << (mpi.size() > 1 ? ", " + std::to_string(mpi.size()) + " MPI ranks" : std::string())
              << (stored ? ", physics from " + *args.option("--physics") : std::string()) << ")\n";
    // Per frame drawn (all its views; rank 0's frames under MPI); encoding
    // per frame written.
    const int n = std::max(frames_drawn, 1);
    char line[200];
    std::snprintf(line, sizeof line,
                  "per frame: physics %.1f ms, render %.1f ms, png %.1f ms (writer thread; %.1f ms waited for), "
                  "encode %.1f ms\n",
                  1e3 * job.physics_seconds() / n, 1e3 * job.render_seconds() / n,
                  1e3 * png_queue.encode_seconds() / std::max(rendered, 1), 1e3 * png_queue.wait_seconds() / n,
                  1e3 * encode_seconds / std::max(mine, 1));
    std::cout << line << "render per frame, ms: " << job.stage_times().per_frame_ms(n) << "\n";
  }
  return 0;
}

}  // namespace brownout::tools
