// An output folder whose files appear together or not at all
// (docs/ROBUSTNESS.md, "Output sets").
#pragma once

#include <string>
#include <vector>

namespace dynav {

// Files are staged in a hidden folder beside the target
// (PARENT/.NAME.staging-XXXXXX) and moved in by Commit(): a new folder by one
// rename; an existing one by one atomic exchange (renameat2
// RENAME_EXCHANGE) after the staging folder has received hard links to every
// old file that the set does not replace, so files of other commands stay.
// Until Commit() returns, the target holds its old files untouched; a set
// destroyed uncommitted removes its staging folder. Errors throw
// std::runtime_error naming the path and the system's reason.
//
// Test hook: DYNAV_TEST_FAIL_OUTPUT=PHASE (stage, write, sync, link, rename)
// throws at that phase, PHASE:exit ends the process there as a kill would;
// DYNAV_TEST_NO_EXCHANGE=1 takes the two-rename path used where the file
// system has no RENAME_EXCHANGE.
//
// Only folders that dynav wrote (a *manifest.json at the top) or empty ones
// are replaced: CheckOutputFolder throws InputError for any other, so that
// `--out .` can never swap out a folder of the user's own.
class OutputSet {
 public:
  explicit OutputSet(const std::string& folder);
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  const std::string& folder() const { return folder_; }
  // Where callers may also write files directly (figures, frames).
  const std::string& staging() const { return staging_; }
  // The path under staging() that will become folder()/name.
  std::string StagedPath(const std::string& name) const;

  // Writes name (relative; may contain '/') into the staging folder.
  void Add(const std::string& name, const std::string& content);
  // Every regular file staged so far, relative to the folder, sorted.
  std::vector<std::string> StagedFiles() const;

  // Syncs the staged files and moves them into place.
  void Commit();

 private:
  std::string folder_;
  std::string staging_;
  bool committed_ = false;
};

// Throws InputError unless folder is missing, empty, or holds a dynav
// manifest (manifest.json, P-runK.manifest.json). Commands call it before
// long work; OutputSet calls it again.
void CheckOutputFolder(const std::string& folder);

}  // namespace dynav
