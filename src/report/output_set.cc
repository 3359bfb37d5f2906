#include "report/output_set.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <stdio.h>  // renameat2
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "dynav/atomic_file.h"
#include "dynav/input_error.h"

namespace dynav {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void Fail(const std::string& what, const std::string& path, int error) {
  throw std::runtime_error("cannot " + what + " '" + path + "': " + std::strerror(error));
}

// The test hook of output_set.h.
void MaybeInjectFailure(const char* phase) {
  const char* spec = std::getenv("DYNAV_TEST_FAIL_OUTPUT");
  if (spec == nullptr) return;
  const std::string s = spec;
  if (s == phase) throw std::runtime_error(std::string("injected failure at phase ") + phase);
  if (s == std::string(phase) + ":exit") _exit(137);
}

void SyncPath(const std::string& path, bool folder) {
  const int fd = open(path.c_str(), (folder ? O_RDONLY | O_DIRECTORY : O_RDONLY) | O_CLOEXEC);
  if (fd < 0) Fail("open", path, errno);
  const int status = fsync(fd);
  const int error = errno;
  close(fd);
  // Some file systems refuse fsync on folders; files must sync.
  if (status != 0 && !(folder && (error == EINVAL || error == EBADF))) Fail("sync", path, error);
}

// Hard links (or, where links are refused, copies) of every entry of `from`
// that `to` lacks, recursing into folders both hold; names starting with
// `skip` (a set's hidden companions, its own staging among them) are left.
void LinkMissing(const fs::path& from, const fs::path& to, const std::string& skip = "") {
  for (const fs::directory_entry& entry : fs::directory_iterator(from)) {
    const std::string name = entry.path().filename().string();
    if (!skip.empty() && name.compare(0, skip.size(), skip) == 0) continue;
    const fs::path target = to / entry.path().filename();
    std::error_code ec;
    const fs::file_status status = fs::symlink_status(target, ec);
    if (entry.is_directory() && !entry.is_symlink()) {
      if (!fs::exists(status)) fs::create_directory(target);
      if (fs::is_directory(status) || !fs::exists(status)) LinkMissing(entry.path(), target);
      continue;
    }
    if (fs::exists(status) || fs::is_symlink(status)) continue;  // the set replaces it
    if (entry.is_symlink()) {
      fs::copy_symlink(entry.path(), target);
    } else if (link(entry.path().c_str(), target.c_str()) != 0) {
      fs::copy_file(entry.path(), target);
    }
  }
}

bool NoExchange() {
  const char* v = std::getenv("DYNAV_TEST_NO_EXCHANGE");
  return v != nullptr && std::string(v) == "1";
}

std::string ParentOf(const fs::path& path) {
  const fs::path parent = path.parent_path();
  return parent.empty() ? "." : parent.string();
}

// "out/" -> "out"; ".", ".." and links resolved, so the staging folder
// lands beside the real target.
fs::path TargetOf(const std::string& folder) {
  fs::path target(folder);
  std::error_code ec;
  if (fs::is_symlink(target, ec)) target = fs::canonical(target);
  const std::string last = target.filename().string();
  if (last.empty() || last == "." || last == "..") target = fs::absolute(target).lexically_normal();
  while (!target.empty() && target.filename().empty() && target != target.root_path())
    target = target.parent_path();
  return target;
}

// ".NAME.": the prefix of every hidden companion of a target (staging and
// old folders, journals), so that a set never mistakes one for its content.
std::string CompanionPrefix(const fs::path& target) { return "." + target.filename().string() + "."; }
bool IsCompanion(const fs::path& target, const std::string& name) {
  const std::string prefix = CompanionPrefix(target);
  return name.compare(0, prefix.size(), prefix) == 0;
}

// A mount point cannot be renamed (EBUSY) and its parent is another file
// system, so its set is staged inside it and moved in entry by entry.
// DYNAV_TEST_IN_PLACE=1 takes that path for any existing folder.
bool IsInPlace(const fs::path& target) {
  std::error_code ec;
  if (!fs::is_directory(target, ec)) return false;
  if (const char* v = std::getenv("DYNAV_TEST_IN_PLACE"); v != nullptr && std::string(v) == "1") return true;
  struct statx info;
  if (statx(AT_FDCWD, target.c_str(), 0, STATX_BASIC_STATS, &info) == 0 &&
      (info.stx_attributes_mask & STATX_ATTR_MOUNT_ROOT) != 0)
    return (info.stx_attributes & STATX_ATTR_MOUNT_ROOT) != 0;  // bind mounts of one file system too
  struct stat self, parent;
  return stat(target.c_str(), &self) == 0 && stat(ParentOf(target).c_str(), &parent) == 0 &&
         self.st_dev != parent.st_dev;
}

fs::path CompanionFolderOf(const fs::path& target) { return IsInPlace(target) ? target : fs::path(ParentOf(target)); }

// The PID in "PREFIXkind-PID-XXXXXX", or 0.
long PidOf(const std::string& name, const std::string& kind_prefix) {
  if (name.compare(0, kind_prefix.size(), kind_prefix) != 0) return 0;
  return std::strtol(name.c_str() + kind_prefix.size(), nullptr, 10);
}

bool IsDead(long pid) { return pid > 0 && pid != getpid() && kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH; }

// The entries of folder that belong to the set (not target's companions),
// manifests last when manifests_last, else first: a folder that shows a
// manifest is a whole set.
std::vector<std::string> SetEntries(const fs::path& folder, const fs::path& target, bool manifests_last) {
  std::vector<std::string> names;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (!IsCompanion(target, name)) names.push_back(name);
  }
  auto is_manifest = [](const std::string& n) {
    const std::string suffix = "manifest.json";
    return n.size() >= suffix.size() && n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  std::stable_partition(names.begin(), names.end(),
                        [&](const std::string& n) { return is_manifest(n) != manifests_last; });
  return names;
}

// Written into the old folder of an in-place commit once every old entry is
// in it: from then on the target's entries are the new set's.
constexpr const char* kMovedOutMarker = ".moved-out";

// Puts an in-place commit's old entries back into target; new entries the
// commit had moved in (when the marker says it got that far) are removed.
void RestoreInPlace(const fs::path& target, const fs::path& old) {
  std::error_code ec;
  if (fs::exists(old / kMovedOutMarker, ec))
    for (const std::string& name : SetEntries(target, target, false)) fs::remove_all(target / name, ec);
  for (const fs::directory_entry& entry : fs::directory_iterator(old, ec)) {
    const std::string name = entry.path().filename().string();
    if (name != kMovedOutMarker) rename(entry.path().c_str(), (target / name).c_str());
  }
  fs::remove_all(old, ec);
}

// What dead processes (a kill -9) left among target's companions: staging
// folders are removed; an old folder is put back, so the target again holds
// the last set that was committed whole.
void RecoverDeadSets(const fs::path& target) {
  const std::string staging_prefix = CompanionPrefix(target) + "staging-";
  const std::string old_prefix = CompanionPrefix(target) + "old-";
  std::error_code ec;
  std::vector<fs::path> dead_staging, dead_old;
  for (const fs::directory_entry& entry : fs::directory_iterator(CompanionFolderOf(target), ec)) {
    const std::string name = entry.path().filename().string();
    if (IsDead(PidOf(name, staging_prefix))) dead_staging.push_back(entry.path());
    if (IsDead(PidOf(name, old_prefix))) dead_old.push_back(entry.path());
  }
  std::error_code ignored;
  for (const fs::path& path : dead_old) {
    if (path.parent_path() == target) {
      RestoreInPlace(target, path);
    } else if (!fs::exists(fs::symlink_status(target, ignored))) {
      rename(path.c_str(), target.c_str());  // killed between the two renames
    } else {
      fs::remove_all(path, ignored);
    }
  }
  for (const fs::path& path : dead_staging) fs::remove_all(path, ignored);
}

// A unique hidden folder "PREFIXkind-PID-XXXXXX" in `in`.
std::string MakeCompanionFolder(const fs::path& in, const fs::path& target, const std::string& kind) {
  std::string pattern = (in / (CompanionPrefix(target) + kind + "-" + std::to_string(getpid()) + "-XXXXXX")).string();
  if (mkdtemp(pattern.data()) == nullptr) Fail("create a hidden folder for", target.string(), errno);
  return pattern;
}

// The nearest folder at or above path that exists: where the set's parent
// folders will be created. A file on the way is the user's mistake.
fs::path ExistingAncestor(const fs::path& path, const std::string& folder) {
  fs::path at = fs::absolute(path).lexically_normal();
  std::error_code ec;
  while (!fs::exists(fs::symlink_status(at, ec)) && at != at.root_path()) at = at.parent_path();
  if (!fs::is_directory(at, ec))
    throw InputError(folder, "cannot be created: '" + at.string() + "' is a file, not a folder; choose another --out");
  return at;
}

// Free bytes where the set goes; DYNAV_TEST_FREE_BYTES stands in for a full disk in tests.
std::uintmax_t FreeBytes(const fs::path& at) {
  if (const char* v = std::getenv("DYNAV_TEST_FREE_BYTES")) return std::strtoull(v, nullptr, 10);
  struct statvfs fs_info;
  if (statvfs(at.c_str(), &fs_info) != 0) return UINTMAX_MAX;  // unknown: the write will tell
  return static_cast<std::uintmax_t>(fs_info.f_bavail) * fs_info.f_frsize;
}

}  // namespace

fs::path CompanionFolder(const std::string& folder) { return CompanionFolderOf(TargetOf(folder)); }

void CheckOutputFolder(const std::string& folder) {
  const fs::path target = TargetOf(folder);
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(target, ec))) return;
  if (!fs::is_directory(target, ec)) throw InputError(target.string(), "exists and is not a folder; choose another --out");
  bool has_set_entries = false;
  for (const fs::directory_entry& entry : fs::directory_iterator(target, ec)) {
    const std::string name = entry.path().filename().string();
    const std::string suffix = "manifest.json";
    if (name.size() >= suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      return;
    // An in-place commit cut short by a kill: the next set puts it right.
    if (name.compare(0, CompanionPrefix(target).size() + 4, CompanionPrefix(target) + "old-") == 0) return;
    if (!IsCompanion(target, name)) has_set_entries = true;
  }
  if (has_set_entries)
    throw InputError(target.string(), "holds files but no dynav manifest.json: dynav replaces only folders it "
                                      "wrote (or empty ones); choose another --out or move the folder away");
}

void CheckOutputTarget(const std::string& folder, std::uintmax_t bytes_needed) {
  CheckOutputFolder(folder);
  const fs::path target = TargetOf(folder);
  std::error_code ec;
  // Where the staging folder will be made: beside the target, or in it (a mount point).
  const fs::path at = ExistingAncestor(CompanionFolderOf(target), target.string());
  // A probe file: permissions, read-only mounts and quotas all show here, not after the runs.
  std::string probe = (at / ".dynav-probe-XXXXXX").string();
  const int fd = mkstemp(probe.data());
  if (fd < 0 || write(fd, "x", 1) != 1) {
    const int error = errno;
    if (fd >= 0) close(fd), unlink(probe.c_str());
    throw InputError(target.string(), "cannot be written: creating a file in '" + at.string() + "' failed: " +
                                          std::strerror(error) + "; choose another --out");
  }
  close(fd);
  unlink(probe.c_str());
  const std::uintmax_t free_bytes = FreeBytes(at);
  if (free_bytes < bytes_needed)
    throw InputError(target.string(), "needs about " + std::to_string(bytes_needed) + " bytes but '" + at.string() +
                                          "' has " + std::to_string(free_bytes) + " free; free some space or choose "
                                          "another --out");
}

OutputSet::OutputSet(const std::string& folder, OldFiles old_files) : old_files_(old_files) {
  CheckOutputFolder(folder);
  const fs::path target = TargetOf(folder);
  std::error_code ec;
  if (target == target.root_path()) throw InputError(folder, "is a root folder; choose another --out");
  folder_ = target.string();
  in_place_ = IsInPlace(target);
  const std::string parent = ParentOf(target);
  fs::create_directories(parent, ec);
  if (ec) throw std::runtime_error("cannot create folder '" + parent + "': " + ec.message());
  RecoverDeadSets(target);
  MaybeInjectFailure("stage");
  staging_ = MakeCompanionFolder(CompanionFolderOf(target), target, "staging");
  chmod(staging_.c_str(), 0755);  // mkdtemp makes 0700; outputs are shared like any folder
}

OutputSet::~OutputSet() {
  if (committed_ || staging_.empty()) return;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

std::string OutputSet::StagedPath(const std::string& name) const { return (fs::path(staging_) / name).string(); }

void OutputSet::Add(const std::string& name, const std::string& content) {
  const fs::path path = StagedPath(name);
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  if (ec) throw std::runtime_error("cannot create folder '" + path.parent_path().string() + "': " + ec.message());
  WriteFileAtomic(path.string(), content);
  MaybeInjectFailure("write");
}

std::vector<std::string> OutputSet::StagedFiles() const {
  std::vector<std::string> files;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(staging_))
    if (entry.is_regular_file()) files.push_back(fs::relative(entry.path(), staging_).generic_string());
  std::sort(files.begin(), files.end());
  return files;
}

void OutputSet::Commit() {
  // Files written straight into staging (figures) are synced here; those
  // from Add() already were, and a second fsync is cheap.
  for (const std::string& file : StagedFiles()) SyncPath(StagedPath(file), false);
  SyncPath(staging_, true);
  MaybeInjectFailure("sync");

  const std::string parent = ParentOf(folder_);
  std::error_code ec;
  const bool existed = fs::exists(fs::symlink_status(folder_, ec));
  if (existed) {
    if (!fs::is_directory(folder_, ec)) throw std::runtime_error("cannot write into '" + folder_ + "': not a folder");
    if (old_files_ == OldFiles::kKeep) {
      try {
        LinkMissing(folder_, staging_, CompanionPrefix(folder_));
      } catch (const fs::filesystem_error& e) {
        throw std::runtime_error("cannot keep the other files of '" + folder_ + "': " + e.what());
      }
    }
    MaybeInjectFailure("link");
  }

  MaybeInjectFailure("rename");
  if (in_place_) {
    CommitInPlace();
  } else if (!existed) {
    if (rename(staging_.c_str(), folder_.c_str()) != 0) Fail("move the staged files into", folder_, errno);
  } else if (!NoExchange() && renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, folder_.c_str(), RENAME_EXCHANGE) == 0) {
    // staging_ now holds the old folder.
  } else {
    if (!NoExchange() && errno != EINVAL && errno != ENOSYS && errno != EOPNOTSUPP)
      Fail("move the staged files into", folder_, errno);
    // No atomic exchange here: move the old folder aside, the new one in,
    // and put the old one back if the second rename fails.
    const std::string aside = MakeCompanionFolder(parent, folder_, "old");
    rmdir(aside.c_str());
    if (rename(folder_.c_str(), aside.c_str()) != 0) Fail("move aside", folder_, errno);
    int error = 0;
    try {
      MaybeInjectFailure("rename-second");
      if (rename(staging_.c_str(), folder_.c_str()) != 0) error = errno;
    } catch (...) {
      rename(aside.c_str(), folder_.c_str());
      throw;
    }
    if (error != 0) {
      rename(aside.c_str(), folder_.c_str());
      Fail("move the staged files into", folder_, error);
    }
    staging_ = aside;  // the old folder, removed below
  }
  committed_ = true;
  SyncPath(in_place_ ? folder_ : parent, true);
  // The old files (or nothing): best effort, the new set is in place.
  fs::remove_all(staging_, ec);
}

// The old entries go into a hidden folder (manifests first), a marker says
// they all did, the new entries come in (manifests last), and the old folder
// is removed. A failure puts the old entries back; so does the next set
// after a kill (RecoverDeadSets), so the target never keeps a mix.
void OutputSet::CommitInPlace() {
  const fs::path target(folder_);
  const fs::path old = MakeCompanionFolder(target, target, "old");
  auto move = [](const fs::path& from, const fs::path& to) {
    if (rename(from.c_str(), to.c_str()) != 0) Fail("move '" + from.string() + "' to", to.string(), errno);
  };
  try {
    for (const std::string& name : SetEntries(target, target, /*manifests_last=*/false)) move(target / name, old / name);
    WriteFileAtomic((old / kMovedOutMarker).string(), "");
    bool first = true;
    for (const std::string& name : SetEntries(staging_, target, /*manifests_last=*/true)) {
      move(fs::path(staging_) / name, target / name);
      if (first) MaybeInjectFailure("rename-second");  // old entries out, one new one in
      first = false;
    }
  } catch (...) {
    RestoreInPlace(target, old);
    throw;
  }
  std::error_code ignored;
  fs::remove_all(old, ignored);
}

void WriteFilesAtomic(const std::string& folder, const std::vector<NamedFile>& files) {
  OutputSet set(folder);
  for (const NamedFile& file : files) set.Add(file.name, file.content);
  set.Commit();
}

}  // namespace dynav
