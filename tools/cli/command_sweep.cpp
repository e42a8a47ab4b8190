// brownout sweep SWEEP.yaml --out results.csv [--plot results.png] [--resume]
#include <chrono>
#include <cstdio>
#include <exception>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

#include "common/error.h"
#include "render/png_writer.h"
#include "tools/cli/cli_args.h"
#include "tools/cli/commands.h"
#include "tools/job/mpi_session.h"
#include "tools/job/output_folder.h"
#include "tools/sweep/sweep_case.h"
#include "tools/sweep/sweep_file.h"
#include "tools/sweep/sweep_journal.h"
#include "tools/sweep/sweep_plot.h"
#include "tools/sweep/sweep_table.h"
#include "tools/job/work_queue.h"

namespace brownout::tools {
namespace {

const char* kHelp = R"(usage: brownout sweep SWEEP.yaml --out results.csv [options]

Flies every case of a sweep (docs/sweep.md: a base scene and axes of values
to vary, or a list of cases) and writes one CSV row a case: its values, when
and at what radar altitude the ground-visible fraction first fell below 0.5
and 0.1 (blank if never), its minimum, the time below 0.5, the peak airborne
mass, cloud height and radius, the wall time and, for a case that failed,
its error (the sweep goes on). Every case is checked before the first runs.

exit codes: 0 every case flew, 1 the CSV is written but a case failed (its
row says why), 2 bad input (nothing run, nothing written), 3 internal error.

options:
  --out F.csv      the results (written when every case is done; until then
                   F.csv.journal holds the finished cases)
  --resume         run only the cases F.csv.journal does not hold yet; the
                   CSV is the one an uninterrupted run writes
  --jobs N         cases at once (default: the machine's cores; under MPI
                   the cases rank 0 runs beside handing them out, default 1)
  --plot P.png     a chart of one figure against one or two axes:
  --figure NAME    the column plotted (default time_below_half_s)
  --x KEY          the axis across (default the first key)
  --series KEY     one line per value of this key (default the second key)
  --mpi            expect MPI: say so when the run is not under an MPI
                   launcher or the build has no MPI (it then runs locally)
  --quiet          print nothing but errors

Under an MPI launcher (mpirun -np N brownout sweep ...) the cases go to the
ranks through a dynamic work queue and rank 0 writes the CSV.
)";

// The cells of the CSV text (header first).
std::vector<std::vector<std::string>> csv_cells(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) rows.push_back(split_csv_line(line));
  return rows;
}

}  // namespace

int command_sweep(int argc, char** argv) {
  const CliArgs args = parse_cli(argc, argv, 2, {"--out", "--plot", "--figure", "--x", "--series", "--jobs"},
                                 {"--help", "--resume", "--mpi", "--quiet"}, "sweep");
  if (args.flag("--help")) {
    std::cout << kHelp;
    return 0;
  }
  const bool quiet = args.flag("--quiet");
  // A build without MPI under a launcher: one process does the sweep, the
  // others stand aside (each would otherwise run it all and race on the CSV).
  if (!MpiSession::built_with_mpi() && MpiSession::launcher_size() > 1) {
    if (MpiSession::launcher_rank() != 0) return 0;
    std::cerr << "brownout sweep: this build has no MPI: rank 0 runs every case locally, the other "
              << MpiSession::launcher_size() - 1 << " process(es) do nothing\n";
  }
  const MpiSession mpi;
  const bool root = mpi.rank() == 0;
  if (args.flag("--mpi") && !mpi.active() && root)
    std::cerr << "brownout sweep: --mpi: "
              << (MpiSession::built_with_mpi() ? "not started by an MPI launcher (mpirun -np N ...)"
                                               : "this build has no MPI")
              << ": running the cases locally\n";

  // Every rank reads the sweep; rank 0 also checks every case and the
  // outputs. All go on only if all succeeded (a rank that failed reports why).
  SweepSpec sweep;
  std::optional<SweepJournal> journal;
  std::string header;
  int status = 0;
  std::exception_ptr failure;
  try {
    if (args.positional.size() != 1)
      throw InputError("command line: sweep takes one SWEEP.yaml file (see brownout sweep --help)");
    if (!args.option("--out")) throw InputError("command line: --out: required (see brownout sweep --help)");
    for (const char* option : {"--figure", "--x", "--series"})
      if (args.option(option) && !args.option("--plot"))
        throw InputError(std::string("command line: ") + option + ": only with --plot");
    args.integer_option("--jobs", 1, 1024);
    sweep = load_sweep(args.positional[0]);
    if (root) {
      validate_sweep(sweep);
      header = sweep_csv_header(sweep);
      // The plot's columns are checked on the header before any case runs.
      if (args.option("--plot")) {
        SweepPlotRequest request{args.option("--figure").value_or("time_below_half_s"),
                                 args.option("--x").value_or(sweep.keys.front()), args.option("--series")};
        if (!request.series && sweep.keys.size() > 1 && !args.option("--x")) request.series = sweep.keys[1];
        plot_sweep(split_csv_line(header), {}, request, 64, 64);
      }
      // The outputs are written when every case is done: a path that cannot
      // take a file is found now, not after hours of flying.
      for (const char* option : {"--out", "--plot"})
        if (const auto o = args.option(option)) {
          const std::filesystem::path p = *o;
          std::error_code ec;
          if (std::filesystem::is_directory(p, ec))
            throw InputError(std::string("command line: ") + option + ": " + *o + " is a folder; give a file's path");
          prepare_output_folder(p.parent_path().empty() ? "." : p.parent_path(), option);
        }
      journal.emplace(SweepJournal::beside(*args.option("--out")), sweep.fingerprint, sweep.cases.size(),
                      args.flag("--resume"));
    }
  } catch (const InputError&) {
    status = 2;
    failure = std::current_exception();
  } catch (...) {
    status = 3;
    failure = std::current_exception();
  }
  // Rank 0 reports its own failure (the others read the same files and
  // would repeat it); the others stop with the agreed code.
  const int agreed = mpi.agree_status(status);
  if (failure && root) std::rethrow_exception(failure);
  if (agreed != 0) {
    if (root)
      std::cerr << "brownout: error: sweep: another rank could not read " << args.positional[0]
                << " or its scene (do all ranks see the same files?)\n";
    return agreed;
  }

  // The cases the journal does not hold, handed out in case order.
  std::map<size_t, std::string> rows;
  std::vector<size_t> todo;
  if (root) {
    rows = journal->finished();
    for (size_t i = 0; i < sweep.cases.size(); ++i)
      if (!rows.count(i)) todo.push_back(i);
  }
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const unsigned threads =
      unsigned(args.integer_option("--jobs", 1, 1024).value_or(mpi.size() > 1 ? 1 : long(cores)));
  const auto start = std::chrono::steady_clock::now();
  size_t finished = 0, failed = 0;
  run_work_queue(
      mpi, todo, threads, [&](size_t i) { return run_sweep_case(sweep, i); },
      [&](size_t i, const std::string& row) {
        journal->append(i, row);
        rows[i] = row;
        ++finished;
        const bool ok = split_csv_line(row).back().empty();
        failed += !ok;
        if (!quiet)
          std::cerr << "sweep: " << finished << "/" << todo.size() << ": " << describe_case(sweep, i)
                    << (ok ? "" : " failed") << "\n";
      });
  if (!root) return 0;

  // The CSV in case order, then the chart, then the journal goes.
  std::string csv = header + "\n";
  for (const auto& [i, row] : rows) csv += row + "\n";
  write_text_atomic(*args.option("--out"), csv);
  if (const auto plot = args.option("--plot")) {
    std::vector<std::vector<std::string>> cells = csv_cells(csv);
    const std::vector<std::string> columns = cells.front();
    cells.erase(cells.begin());
    SweepPlotRequest request{args.option("--figure").value_or("time_below_half_s"),
                             args.option("--x").value_or(sweep.keys.front()), args.option("--series")};
    if (!request.series && sweep.keys.size() > 1 && !args.option("--x")) request.series = sweep.keys[1];
    render::write_png_atomic(*plot, plot_sweep(columns, cells, request));
  }
  journal->remove();
  // Failures kept from the journal count too: the CSV holds them.
  size_t failed_rows = 0;
  for (const auto& [i, row] : rows) failed_rows += !split_csv_line(row).back().empty();
  if (!quiet) {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::string workers = mpi.active() ? std::to_string(mpi.size()) + " MPI rank(s)"
                                              : std::to_string(threads) + " thread(s)";
    char line[200];
    std::snprintf(line, sizeof line, "(%zu run now, %zu from the journal; %zu failed) in %.1f s: %.2f cases/min on ",
                  finished, rows.size() - finished, failed, seconds,
                  seconds > 0 ? 60.0 * double(finished) / seconds : 0.0);
    std::cout << "swept " << rows.size() << " case(s) " << line << workers << "; wrote " << *args.option("--out") << "\n";
  }
  if (failed_rows) {
    std::cerr << "brownout: sweep: " << failed_rows << " of " << rows.size()
              << " case(s) failed; their rows in " << *args.option("--out") << " say why\n";
    return 1;
  }
  return 0;
}

}  // namespace brownout::tools
