#pragma once
// The record of a sweep in progress, beside its CSV (results.csv.journal):
// one line per finished case, appended and synced to disk as each case
// ends, so an interrupted sweep loses at most the cases that were running.
// `--resume` reads it back and runs only the rest; the finished CSV is then
// made from the journal's rows and the new ones, in case order, exactly as
// an uninterrupted run makes it. The journal goes once the CSV is written.

#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <string>

namespace brownout::tools {

class SweepJournal {
 public:
  // Starts a journal for the sweep with this fingerprint and case count.
  // With `resume`, an existing journal is kept and its finished cases read
  // (InputError when it belongs to another sweep or is not a journal);
  // without, any old one is replaced.
  SweepJournal(std::filesystem::path path, std::uint64_t fingerprint, size_t case_count, bool resume);
  ~SweepJournal();
  SweepJournal(const SweepJournal&) = delete;
  SweepJournal& operator=(const SweepJournal&) = delete;

  // The rows of the cases finished before (resume), by case number.
  const std::map<size_t, std::string>& finished() const { return finished_; }
  // Appends case `index`'s row and syncs it (SystemError when the write
  // fails). Safe to call from several threads.
  void append(size_t index, const std::string& row);
  // Removes the journal (the CSV is complete).
  void remove();

  static std::filesystem::path beside(const std::filesystem::path& csv);

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::mutex mutex_;
  std::map<size_t, std::string> finished_;
};

}  // namespace brownout::tools
