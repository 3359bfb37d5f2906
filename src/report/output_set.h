// An output folder whose files appear together or not at all
// (docs/ROBUSTNESS.md, "Output sets").
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace dynav {

// Files are staged in a hidden folder beside the target
// (PARENT/.NAME.staging-PID-XXXXXX) and moved in by Commit(): a new folder by
// one rename; an existing one by one atomic exchange (renameat2
// RENAME_EXCHANGE). A mount point can be neither renamed nor reached by a
// rename from its parent's file system, so there the staging folder goes
// inside it and Commit() moves entries in one by one, in an order that a
// failure, or the next set after a kill, undoes (CommitInPlace). The set replaces the whole folder, so no file of an
// earlier experiment stays beside it unlisted; OldFiles::kKeep (render, which
// adds figures to a run's folder) first hard-links every old file the set
// does not replace into the staging folder. A new set removes the staging
// folders of dead processes (a kill -9) beside the target.
// Until Commit() returns, the target holds its old files untouched; a set
// destroyed uncommitted removes its staging folder. Errors throw
// std::runtime_error naming the path and the system's reason.
//
// Test hook: DYNAV_TEST_FAIL_OUTPUT=PHASE (stage, write, sync, link, rename)
// throws at that phase, PHASE:exit ends the process there as a kill would;
// DYNAV_TEST_NO_EXCHANGE=1 takes the two-rename path used where the file
// system has no RENAME_EXCHANGE; DYNAV_TEST_IN_PLACE=1 treats every existing
// target as a mount point.
//
// Only folders that dynav wrote (a *manifest.json at the top) or empty ones
// are replaced: CheckOutputFolder throws InputError for any other, so that
// `--out .` can never swap out a folder of the user's own.
class OutputSet {
 public:
  enum class OldFiles { kRemove, kKeep };
  explicit OutputSet(const std::string& folder, OldFiles old_files = OldFiles::kRemove);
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
  void CommitInPlace();

  std::string folder_;
  std::string staging_;
  OldFiles old_files_;
  bool in_place_ = false;  // a mount point: staged inside, moved in entry by entry
  bool committed_ = false;
};

// Where folder's hidden companions go (staging folders, journals): its
// parent, or folder itself when it is a mount point.
std::filesystem::path CompanionFolder(const std::string& folder);

// Throws InputError unless folder is missing, empty, or holds a dynav
// manifest (manifest.json, P-runK.manifest.json). Commands call it before
// long work; OutputSet calls it again.
void CheckOutputFolder(const std::string& folder);

// CheckOutputFolder, and then what would otherwise fail only after the runs
// (InputError): a file where a parent folder must go, a folder that refuses a
// probe file (permissions, read-only), and less free space than
// bytes_needed.
void CheckOutputTarget(const std::string& folder, std::uintmax_t bytes_needed);

}  // namespace dynav
