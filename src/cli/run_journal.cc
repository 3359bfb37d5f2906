#include "cli/run_journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "base/text_input.h"
#include "dynav/atomic_file.h"
#include "report/build_info.h"
#include "report/output_set.h"
#include "dynav/input_error.h"
#include "report/report_files.h"
#include "report/sha256.h"
#include "dynav/world_writer.h"

namespace dynav::cli {

namespace fs = std::filesystem;

namespace {

// The text after the header line of a one-record CSV.
std::string BodyLine(const std::string& csv) {
  const size_t start = csv.find('\n') + 1;
  return csv.substr(start, csv.find('\n', start) - start);
}

// A runs.csv row (with the journal's counter columns) and its two
// timings.csv figures per record.
std::string JournalLines(const std::vector<RunRecord>& records, const std::vector<std::string>& counter_columns) {
  std::string lines;
  for (const RunRecord& r : records) {
    const std::string timings = BodyLine(FormatTimingsCsv({r}));  // planner,run,mean,max
    const size_t figures = timings.find(',', timings.find(',') + 1);
    lines += BodyLine(FormatRunsCsv({r}, counter_columns)) + timings.substr(figures) + "\n";
  }
  return lines;
}

}  // namespace

std::string JournalFingerprint(const WorldDef& as_run, int shard_index, int shard_count) {
  return std::string("# dynav journal ") + DynavCommit() + " shard " + std::to_string(shard_index) + "/" +
         std::to_string(shard_count) + " world " + Sha256Hex(FormatWorldYaml(as_run));
}

fs::path JournalPath(const fs::path& folder) {
  fs::path target = folder.lexically_normal();
  if (target.filename().empty()) target = target.parent_path();
  // Beside the folder, or inside it when it is a mount point (output_set.h).
  return CompanionFolder(target.string()) / ("." + target.filename().string() + ".journal");
}

fs::path JournalFolder(const fs::path& folder) { return JournalPath(folder).string() + "s"; }

bool HasJournals(const fs::path& folder) {
  std::error_code missing;
  return !fs::is_empty(JournalFolder(folder), missing) && !missing;
}

void RemoveJournalFolder(const fs::path& folder) {
  std::error_code ignored;
  fs::remove_all(JournalFolder(folder), ignored);
}

std::unique_ptr<RunJournal> StartJournal(const fs::path& path, const std::string& fingerprint,
                                         const std::vector<std::string>& counter_columns,
                                         const std::vector<RunRecord>& done, BatchOptions* options) {
  auto journal = std::make_unique<RunJournal>(path, fingerprint, counter_columns, done);
  RunJournal* to = journal.get();
  options->finished = [to](const std::vector<RunRecord>& run) { to->Append(run); };
  return journal;
}

RunJournal::RunJournal(const fs::path& path, const std::string& fingerprint,
                       const std::vector<std::string>& counter_columns, const std::vector<RunRecord>& done)
    : path_(path.string()), counter_columns_(counter_columns), last_sync_(std::chrono::steady_clock::now()) {
  // The fingerprint, runs.csv's header, then the rows.
  start_ = fingerprint + "\n" + FormatRunsCsv({}, counter_columns_) + JournalLines(done, counter_columns_);
  if (!done.empty()) Open();
}

void RunJournal::Open() {
  // The new journal replaces the old one in one rename, so the rows it
  // carries over are on disk throughout.
  std::error_code ignored;
  fs::create_directories(fs::path(path_).parent_path(), ignored);
  // A run killed while it wrote its first journal left the temporary.
  RemoveLeftoverTemporaries(path_);
  WriteFileAtomic(path_, start_);
  fd_ = open(path_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd_ < 0) throw std::runtime_error("cannot open the journal '" + path_ + "': " + std::strerror(errno));
}

void RunJournal::Write(const std::string& text) {
  for (size_t at = 0; at < text.size();) {
    const ssize_t n = write(fd_, text.data() + at, text.size() - at);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw std::runtime_error("cannot append to the journal '" + path_ + "': " + std::strerror(errno));
    at += static_cast<size_t>(n);
  }
}

RunJournal::~RunJournal() {
  if (fd_ < 0) return;
  fdatasync(fd_);
  close(fd_);
}

void RunJournal::Append(const std::vector<RunRecord>& records) {
  if (fd_ < 0) Open();
  const std::string lines = JournalLines(records, counter_columns_);
  Write(lines);  // one write per run index: a kill cuts at most its last line
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_sync_).count() >= kSyncSeconds) {
    fdatasync(fd_);
    last_sync_ = now;
  }
}

std::vector<RunRecord> ReadJournal(const fs::path& path, const std::string& fingerprint) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return {};
  std::string text = ReadTextFile(path.string(), "journal");
  if (text.compare(0, fingerprint.size() + 1, fingerprint + "\n") != 0)
    throw InputError(path.string(), "is the journal of another experiment or dynav; run without --resume to start afresh");
  text.erase(0, fingerprint.size() + 1);
  text.erase(text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1);  // a torn last line
  const size_t header_end = text.find('\n');
  if (header_end == std::string::npos)
    throw std::runtime_error("the journal '" + path.string() + "' is damaged; delete it to start afresh");
  std::string runs_csv = text.substr(0, header_end + 1);
  text.erase(0, header_end + 1);
  std::vector<std::pair<double, double>> timings;
  for (const std::string& line : SplitLines(text)) {
    const size_t max_at = line.rfind(',');
    const size_t mean_at = line.rfind(',', max_at - 1);
    double mean = 0, max = 0;
    if (max_at == std::string::npos || mean_at == std::string::npos ||
        !ParseDouble(line.substr(mean_at + 1, max_at - mean_at - 1), &mean) ||
        !ParseDouble(line.substr(max_at + 1), &max))
      throw std::runtime_error("the journal '" + path.string() + "' is damaged; delete it to start afresh");
    runs_csv += line.substr(0, mean_at) + "\n";
    timings.push_back({mean, max});
  }
  std::vector<RunRecord> records = ParseRunsCsv(runs_csv, path.string());
  for (size_t i = 0; i < records.size(); ++i) {
    records[i].plan_us_mean = timings[i].first;
    records[i].plan_us_max = timings[i].second;
  }
  return records;
}

}  // namespace dynav::cli
