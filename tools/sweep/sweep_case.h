#pragma once
// One case of a sweep, flown: the base scene with the case's values, the
// flight through the dust measured at the scene's frames (as brownout
// metrics measures it) and reduced to the sweep's figures.

#include <string>

#include "tools/sweep/sweep_file.h"

namespace brownout::tools {

// The case's CSV row. A case that fails (a scene the physics refuses, a
// wake that diverges, memory) gives a row with its error instead of
// figures: it never throws, so the sweep goes on. The case's physics runs
// on the calling thread alone; the cases are what run in parallel.
std::string run_sweep_case(const SweepSpec& sweep, size_t index);

}  // namespace brownout::tools
