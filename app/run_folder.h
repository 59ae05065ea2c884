#pragma once
// A run's output folder (`solve --out DIR`, `render DIR`) changes as a whole: one
// process at a time holds DIR.lock; the new run is written into a staging folder
// beside DIR (DIR.staging-<pid>-<token>, same file system) and swapped with DIR in one
// rename(2) call (renameat2 RENAME_EXCHANGE), so that DIR holds the old complete run
// or the new complete run, never a mixture. Files of DIR that the command does not
// write are carried into the new run as hard links first. docs/outputs.md ("Run
// folders and locks") states the guarantee and its limits.
#include <sys/types.h>

#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>

namespace anticipate::app {

// Another live process holds the folder's lock. main() exits 5 on it.
class FolderBusy : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `--out DIR` (`option` names it in messages) as the absolute, normalised path of the folder (a symbolic link to a
// folder is followed, so that the lock and the swap act on the folder itself).
// Throws boost::program_options::error (exit 2) for an empty path, "/", the current
// folder or one containing it, a path that exists and is not a folder, and, with
// `replaces_run`, a non-empty folder that holds no run (no summary.json, trace.jsonl
// or trajectory.csv): a run replaces the folder's run files, so it must not be
// pointed at an unrelated folder.
std::filesystem::path CheckOutFolder(const std::string& text, bool replaces_run,
                                     const std::string& option = "--out");

// An exclusive flock(2) on DIR.lock beside `dir` (created with its parent folders),
// holding the owner's pid (first line, for the message a refused run prints) and one
// line per folder it makes beside DIR (Note), so that the next holder can tell a dead
// run's leftovers from a user's folders of similar names. The kernel releases
// the lock when the process dies, however it dies: a lock file left by a dead process
// is not held, and the next run takes it. The file is removed on release.
class OutputLock {
 public:
  // Throws FolderBusy naming the folder and the holder's pid when another process
  // holds it; std::runtime_error when the lock file cannot be created.
  explicit OutputLock(const std::filesystem::path& dir);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  const std::filesystem::path& dir() const { return dir_; }
  const std::filesystem::path& file() const { return file_; }
  // What the lock file held when this process took it: a dead holder's records.
  const std::string& previous() const { return previous_; }
  // Appends one record line. Throws std::runtime_error with errno's text.
  void Note(const std::string& line) const;

 private:
  std::filesystem::path dir_, file_;
  std::string previous_;
  mutable off_t end_ = 0;
  int fd_ = -1;
};

// The staging folder of one run into `lock.dir()`.
class StagedRun {
 public:
  // Removes what the lock's previous (dead) holder recorded beside the folder and is
  // still its own (a staging folder with its token; DIR moved aside, restored when DIR
  // is missing), never an entry by its name alone; then records and creates an empty
  // staging folder (holding only a marker file with the token until Commit).
  // `replaced`: the top-level names this command writes (or drops as belonging to the
  // old run); every other entry of DIR is carried over at Commit(). Throws
  // std::runtime_error naming the path.
  StagedRun(const OutputLock& lock, std::set<std::string> replaced);
  // Removes the staging folder and what is in it unless committed.
  ~StagedRun();
  StagedRun(const StagedRun&) = delete;
  StagedRun& operator=(const StagedRun&) = delete;

  // Where the command writes its outputs.
  const std::filesystem::path& path() const { return staging_; }
  // Carries DIR's other entries over (hard links; copies where links fail), swaps
  // the staging folder into place and removes the old run. Throws
  // std::runtime_error (DIR untouched) when a step before the swap fails.
  void Commit();

 private:
  const OutputLock& lock_;
  std::filesystem::path dir_, staging_;
  std::string token_;
  std::set<std::string> replaced_;
  bool committed_ = false;
};

// `message` with every staging folder of this process replaced by the folder it
// stands for (the staging one is gone by the time the message is printed), and a note
// that the folder was left as it was.
std::string InFinalFolder(const std::string& message);

// True for names of temporaries (`*.tmp`, `*.tmp.mp4` of older versions): they are
// never carried into a new run.
bool IsTemporaryName(const std::string& name);

}  // namespace anticipate::app
