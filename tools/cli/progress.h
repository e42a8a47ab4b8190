#pragma once
// Progress of a long render on stderr: a bar with frame, frames per second
// and ETA when stderr is a terminal, one plain line per 10% otherwise (logs
// stay short); nothing when quiet.

#include <chrono>
#include <string>

namespace brownout::tools {

class Progress {
 public:
  Progress(int total, bool quiet);
  // `done` frames of `total` are finished (kept or rendered).
  void update(int done);
  void finish();

 private:
  int total_;
  bool quiet_, terminal_;
  int last_decile_ = 0;
  std::chrono::steady_clock::time_point start_;
  bool drew_ = false;
};

}  // namespace brownout::tools
