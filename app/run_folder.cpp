#include "app/run_folder.h"

#include <boost/program_options/errors.hpp>
#include <fcntl.h>
#include <stdio.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>
#include <vector>

namespace fs = std::filesystem;

namespace anticipate::app {
namespace {

[[noreturn]] void Fail(const std::string& what, const fs::path& path, int error = errno) {
  throw std::runtime_error("cannot " + what + " " + path.string() + ": " + std::strerror(error));
}

fs::path Beside(const fs::path& dir, const std::string& suffix) {
  return dir.parent_path() / (dir.filename().string() + suffix);
}

// "DIR.staging-123" -> true for prefix "DIR.staging-": what a run (live or dead) left.
bool IsLeftover(const std::string& name, const std::string& prefix) {
  return name.size() > prefix.size() && name.compare(0, prefix.size(), prefix) == 0 &&
         name.find_first_not_of("0123456789", prefix.size()) == std::string::npos;
}

// Mirrors `from` into `to` (which exists) as hard links, skipping temporaries and,
// at the top level, the names in `skip`. Copies where the file system refuses links.
void CarryOver(const fs::path& from, const fs::path& to, dev_t device, const std::set<std::string>* skip) {
  for (const fs::directory_entry& entry : fs::directory_iterator(from)) {
    const std::string name = entry.path().filename().string();
    if ((skip && skip->count(name)) || IsTemporaryName(name)) continue;
    const fs::path source = entry.path(), target = to / name;
    struct stat st;
    if (::lstat(source.c_str(), &st) != 0) Fail("read", source);
    if (S_ISDIR(st.st_mode)) {
      // A mounted file system inside DIR would be copied whole: refuse instead.
      if (st.st_dev != device)
        throw std::runtime_error("cannot carry " + source.string() + " into the new run: it is on another file system");
      if (::mkdir(target.c_str(), st.st_mode & 07777) != 0) Fail("create", target);
      CarryOver(source, target, device, nullptr);
    } else if (S_ISREG(st.st_mode)) {
      if (::link(source.c_str(), target.c_str()) != 0) {
        if (errno != EXDEV && errno != EPERM && errno != EMLINK && errno != EOPNOTSUPP) Fail("link", target);
        fs::copy_file(source, target);
      }
    } else if (S_ISLNK(st.st_mode)) {
      fs::copy_symlink(source, target);
    } else {
      throw std::runtime_error("cannot carry " + source.string() +
                               " into the new run: not a file, folder or symbolic link");
    }
  }
}

void RemoveQuietly(const fs::path& path) {
  std::error_code ignored;
  fs::remove_all(path, ignored);
}

}  // namespace

bool IsTemporaryName(const std::string& name) {
  const auto ends = [&](const std::string& suffix) {
    return name.size() >= suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  return ends(".tmp") || ends(".tmp.mp4");
}

fs::path CheckOutFolder(const std::string& text, bool replaces_run, const std::string& option) {
  namespace po = boost::program_options;
  if (text.empty()) throw po::error(option + " must name a folder");
  std::error_code error;
  fs::path dir = fs::weakly_canonical(fs::absolute(text), error);
  if (error) throw po::error(option + " '" + text + "': " + error.message());
  if (!dir.has_filename()) dir = dir.parent_path();  // "a/b/" -> "a/b"
  if (dir == dir.root_path()) throw po::error(option + " '" + text + "' is the root folder");
  if (fs::exists(dir) && !fs::is_directory(dir)) throw po::error(option + " '" + text + "' exists and is not a folder");
  // The folder is replaced as a whole: not under the feet of this process or a shell.
  const fs::path relative = fs::current_path().lexically_relative(dir);
  if (!relative.empty() && *relative.begin() != "..")
    throw po::error(option + " '" + text + "' is the current folder or contains it; name a folder of its own");
  if (replaces_run && fs::is_directory(dir) && !fs::is_empty(dir) && !fs::exists(dir / "summary.json") &&
      !fs::exists(dir / "trace.jsonl") && !fs::exists(dir / "trajectory.csv"))
    throw po::error(option + " '" + text +
                    "' holds files but no run (no summary.json, trace.jsonl or trajectory.csv); a run replaces "
                    "its folder, so name a new or empty folder, or one an earlier run wrote");
  return dir;
}

OutputLock::OutputLock(const fs::path& dir) : dir_(fs::weakly_canonical(fs::absolute(dir))) {
  if (!dir_.has_filename()) dir_ = dir_.parent_path();
  file_ = Beside(dir_, ".lock");
  fs::create_directories(dir_.parent_path());
  for (;;) {
    fd_ = ::open(file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) Fail("create the lock file", file_);
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      char holder[32] = {0};
      const ssize_t n = ::pread(fd_, holder, sizeof holder - 1, 0);
      ::close(fd_);
      fd_ = -1;
      if (error != EWOULDBLOCK) Fail("lock", file_, error);
      std::string pid = n > 0 ? std::string(holder, static_cast<std::size_t>(n)) : "";
      while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
      throw FolderBusy(dir_.string() + " is in use by another run (" + (pid.empty() ? "pid unknown" : "pid " + pid) +
                       ", lock " + file_.string() + "); wait for it to end or choose another folder");
    }
    // The holder before us may have removed the file between our open and flock:
    // then we hold a lock on a file nobody else will see; open the path again.
    struct stat held, named;
    if (::fstat(fd_, &held) == 0 && ::stat(file_.c_str(), &named) == 0 && held.st_ino == named.st_ino &&
        held.st_dev == named.st_dev)
      break;
    ::close(fd_);
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    const int error = errno;
    ::unlink(file_.c_str());
    ::close(fd_);
    Fail("write", file_, error);
  }
}

OutputLock::~OutputLock() {
  // Unlink while still holding it: a waiting opener then sees another inode and retries.
  ::unlink(file_.c_str());
  ::close(fd_);
}

StagedRun::StagedRun(const OutputLock& lock, std::set<std::string> replaced)
    : dir_(lock.dir()), staging_(Beside(lock.dir(), ".staging-" + std::to_string(::getpid()))),
      replaced_(std::move(replaced)) {
  const std::string name = dir_.filename().string();
  const std::string staging_prefix = name + ".staging-", old_prefix = name + ".old-";
  // A run stopped inside the fallback swap (no RENAME_EXCHANGE) left DIR renamed to
  // DIR.old-<pid>: that is the last complete run, so it goes back first.
  std::vector<fs::path> leftovers;  // listed first: renaming while reading a folder may skip entries
  for (const fs::directory_entry& entry : fs::directory_iterator(dir_.parent_path())) {
    const std::string other = entry.path().filename().string();
    if (IsLeftover(other, staging_prefix) || IsLeftover(other, old_prefix)) leftovers.push_back(entry.path());
  }
  for (const fs::path& path : leftovers)
    if (IsLeftover(path.filename().string(), old_prefix) && !fs::exists(dir_) &&
        std::rename(path.c_str(), dir_.c_str()) != 0)
      Fail("restore the earlier run from", path);
  for (const fs::path& path : leftovers) RemoveQuietly(path);
  if (::mkdir(staging_.c_str(), 0755) != 0) Fail("create the staging folder", staging_);
}

StagedRun::~StagedRun() {
  if (!committed_) RemoveQuietly(staging_);
}

void StagedRun::Commit() {
  struct stat old;
  if (::lstat(dir_.c_str(), &old) != 0) {
    if (errno != ENOENT) Fail("read", dir_);
    if (std::rename(staging_.c_str(), dir_.c_str()) != 0) Fail("move the new run into", dir_);
    committed_ = true;
    return;
  }
  CarryOver(dir_, staging_, old.st_dev, &replaced_);
  ::chmod(staging_.c_str(), old.st_mode & 07777);
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, dir_.c_str(), RENAME_EXCHANGE) == 0) {
    committed_ = true;
    RemoveQuietly(staging_);  // now the old run
    return;
  }
  if (errno != EINVAL && errno != ENOSYS && errno != EOPNOTSUPP) Fail("move the new run into", dir_);
  // No atomic exchange on this file system: two renames; between them DIR is
  // missing, and a run stopped there is restored by the next StagedRun.
  const fs::path aside = Beside(dir_, ".old-" + std::to_string(::getpid()));
  if (std::rename(dir_.c_str(), aside.c_str()) != 0) Fail("move the old run aside to", aside);
  if (std::rename(staging_.c_str(), dir_.c_str()) != 0) {
    const int error = errno;
    std::rename(aside.c_str(), dir_.c_str());
    Fail("move the new run into", dir_, error);
  }
  committed_ = true;
  RemoveQuietly(aside);
}

}  // namespace anticipate::app
