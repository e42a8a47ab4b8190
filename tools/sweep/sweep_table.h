#pragma once
// The rows of a sweep's CSV (docs/sweep.md): the case's number and values,
// its flight's summary, its wall time and its error, if any.

#include <string>
#include <vector>

#include "tools/job/flight_metrics.h"
#include "tools/sweep/sweep_file.h"

namespace brownout::tools {

// What running a case gave: a summary, or the error that stopped it.
struct CaseOutcome {
  bool ok = false;
  FlightSummary summary;
  std::string error;    // one line; empty when ok
  double wall_s = 0;    // wall time of the case (parse, flight, reduction), s
};

// The figures' column names, in order after the case's keys.
const std::vector<std::string>& sweep_figure_columns();

std::string sweep_csv_header(const SweepSpec& sweep);
// One line, no newline: figures blank when never reached or when the case failed.
std::string sweep_csv_row(const SweepSpec& sweep, size_t index, const CaseOutcome& outcome);

// A CSV cell: quoted (quotes doubled) when it holds a comma, quote or line break.
std::string csv_cell(const std::string& text);
// The cells of one line written by the functions above.
std::vector<std::string> split_csv_line(const std::string& line);

}  // namespace brownout::tools
