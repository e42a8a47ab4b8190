#include "tools/sweep/sweep_case.h"

#include <chrono>
#include <exception>

#include "common/error.h"
#include "tools/job/flight_metrics.h"
#include "tools/sweep/sweep_table.h"
#include "tools/scene/yaml_reader.h"

namespace brownout::tools {

std::string run_sweep_case(const SweepSpec& sweep, size_t index) {
  const auto start = std::chrono::steady_clock::now();
  CaseOutcome outcome;
  try {
    Scene scene = case_scene(sweep, index);
    // One thread a case (results do not depend on the thread count).
    scene.flow->wake.threads = 1;
    std::optional<std::chrono::steady_clock::time_point> deadline;
    if (sweep.case_time_limit_s)
      deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                             std::chrono::duration<double>(*sweep.case_time_limit_s));
    outcome.summary = summarize_flight(fly_and_measure(scene, deadline), scene.fps);
    outcome.ok = true;
  } catch (const FlightTimeLimit& e) {
    outcome.error = "time limit: ran past case_time_limit_s = " + format_number(*sweep.case_time_limit_s) +
                    " s of wall time; " + e.what();
  } catch (const InputError& e) {
    outcome.error = std::string("error: ") + e.what();
  } catch (const SystemError& e) {
    outcome.error = std::string("system error: ") + e.what();
  } catch (const std::exception& e) {
    outcome.error = std::string("internal error: ") + e.what();
  }
  outcome.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // The row is one line of the CSV and of the journal.
  outcome.error = InputError::printable(outcome.error);
  return sweep_csv_row(sweep, index, outcome);
}

}  // namespace brownout::tools
