#include "tools/cli/progress.h"

#include <unistd.h>

#include <cstdio>

namespace brownout::tools {

Progress::Progress(int total, bool quiet)
    : total_(total), quiet_(quiet), terminal_(isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()) {}

void Progress::update(int done) {
  if (quiet_ || total_ <= 0) return;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double fps = seconds > 0 ? done / seconds : 0;
  const double eta = fps > 0 ? (total_ - done) / fps : 0;
  if (terminal_) {
    constexpr int kWidth = 30;
    const int filled = done * kWidth / total_;
    std::fprintf(stderr, "\r[%.*s%*s] %d/%d frames  %.2f fps  ETA %d:%02d ", filled,
                 "##############################", kWidth - filled, "", done, total_, fps, int(eta) / 60,
                 int(eta) % 60);
    std::fflush(stderr);
    drew_ = true;
  } else {
    const int decile = done * 10 / total_;
    if (decile > last_decile_) {
      last_decile_ = decile;
      std::fprintf(stderr, "%d%%: %d/%d frames, %.2f fps, ETA %d:%02d\n", decile * 10, done, total_, fps,
                   int(eta) / 60, int(eta) % 60);
    }
  }
}

void Progress::finish() {
  if (drew_) std::fprintf(stderr, "\n");
  drew_ = false;
}

}  // namespace brownout::tools
