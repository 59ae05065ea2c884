#include "app/run_folder.h"

#include <boost/program_options/errors.hpp>
#include <fcntl.h>
#include <stdio.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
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

// The file inside a staging folder that says which run made it (its token).
const char kMarker[] = ".anticipate-staging";

// 16 hex digits, new for every run: a user's folder cannot be mistaken for ours.
std::string NewToken() {
  std::random_device device;
  const std::uint64_t value = (static_cast<std::uint64_t>(device()) << 32) ^ device();
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
  return text;
}

// A name a record may give: an entry beside DIR of our own pattern, never a path
// elsewhere (a damaged lock file cannot point the removal outside).
bool IsOwnName(const std::string& name, const std::string& prefix) {
  return name.size() > prefix.size() && name.compare(0, prefix.size(), prefix) == 0 &&
         name.find('/') == std::string::npos && name != "." && name != "..";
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

// Staging folders of this process and the folders they stand for, for messages.
std::vector<std::pair<std::string, std::string>>& StagedFolders() {
  static std::vector<std::pair<std::string, std::string>> folders;
  return folders;
}

void RemoveQuietly(const fs::path& path) {
  std::error_code ignored;
  fs::remove_all(path, ignored);
}

}  // namespace

std::string InFinalFolder(const std::string& message) {
  std::string out = message;
  std::string folder;
  for (const auto& [staging, dir] : StagedFolders())
    for (std::size_t at = out.find(staging); at != std::string::npos; at = out.find(staging, at + dir.size())) {
      out.replace(at, staging.size(), dir);
      folder = dir;
    }
  if (!folder.empty()) out += " (" + folder + " is left as it was)";
  return out;
}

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
  // A folder below a file cannot be made: say so, rather than the library's
  // "filesystem error: cannot create directories: Not a directory".
  for (fs::path up = fs::absolute(text).lexically_normal().parent_path(); !up.empty(); up = up.parent_path()) {
    struct stat st;
    if (::stat(up.c_str(), &st) == 0) {
      if (!S_ISDIR(st.st_mode))
        throw po::error(option + " '" + text + "': " + up.string() + " is a file, not a folder, so no folder can be made below it");
      break;
    }
    if (up == up.root_path()) break;
  }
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
      pid = pid.substr(0, pid.find('\n'));  // the first line; records of its folders follow
      while (!pid.empty() && pid.back() == ' ') pid.pop_back();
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
  // What the previous holder wrote, if it died holding the lock: which folders beside
  // DIR are its own (StagedRun clears them).
  char buffer[4096];
  const ssize_t got = ::pread(fd_, buffer, sizeof buffer, 0);
  if (got > 0) previous_.assign(buffer, static_cast<std::size_t>(got));
  const std::string pid = std::to_string(::getpid()) + "\n";
  end_ = static_cast<off_t>(pid.size());
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    const int error = errno;
    ::unlink(file_.c_str());
    ::close(fd_);
    Fail("write", file_, error);
  }
}

void OutputLock::Note(const std::string& line) const {
  const std::string text = line + "\n";
  if (::pwrite(fd_, text.data(), text.size(), end_) != static_cast<ssize_t>(text.size())) Fail("write", file_);
  end_ += static_cast<off_t>(text.size());
}

OutputLock::~OutputLock() {
  // Unlink while still holding it: a waiting opener then sees another inode and retries.
  ::unlink(file_.c_str());
  ::close(fd_);
}

StagedRun::StagedRun(const OutputLock& lock, std::set<std::string> replaced)
    : lock_(lock), dir_(lock.dir()), token_(NewToken()), replaced_(std::move(replaced)) {
  const std::string name = dir_.filename().string();
  const std::string staging_prefix = name + ".staging-", old_prefix = name + ".old-";
  const fs::path parent = dir_.parent_path();
  // Only what the lock's previous holder recorded is its own: a staging folder of the
  // recorded name (with its token inside, or none yet or any more), and DIR moved aside
  // by the fallback swap (the very inode it recorded). Names alone prove nothing: a
  // user's `DIR.old-1` or `DIR.staging-2024` stays.
  std::vector<fs::path> stale;
  std::istringstream records(lock.previous());
  std::string line;
  std::getline(records, line);  // its pid
  while (std::getline(records, line)) {
    std::istringstream fields(line);
    std::string kind, entry;
    fields >> kind >> entry;
    if (kind == "staging" && IsOwnName(entry, staging_prefix)) {
      std::string token, inside;
      fields >> token;
      const fs::path path = parent / entry;
      struct stat st;
      if (::lstat(path.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) continue;
      std::ifstream marker(path / kMarker);
      if (!marker || (std::getline(marker, inside) && inside == token)) stale.push_back(path);
    } else if (kind == "aside" && IsOwnName(entry, old_prefix)) {
      unsigned long long device = 0, inode = 0;
      fields >> device >> inode;
      const fs::path path = parent / entry;
      struct stat st;
      if (::lstat(path.c_str(), &st) != 0 || !S_ISDIR(st.st_mode) || st.st_dev != device || st.st_ino != inode) continue;
      // Stopped between the two renames: the aside is the last complete run, it goes back.
      if (!fs::exists(dir_)) {
        if (std::rename(path.c_str(), dir_.c_str()) != 0) Fail("restore the earlier run from", path);
      } else {
        stale.push_back(path);  // the new run was in place: the aside was being removed
      }
    }
  }
  for (const fs::path& path : stale) RemoveQuietly(path);
  staging_ = Beside(dir_, ".staging-" + std::to_string(::getpid()) + "-" + token_);
  // Recorded before it exists, so that no moment leaves a folder nobody can claim.
  lock_.Note("staging " + staging_.filename().string() + " " + token_);
  StagedFolders().emplace_back(staging_.string(), dir_.string());
  if (::mkdir(staging_.c_str(), 0755) != 0) Fail("create the staging folder", staging_);
  std::ofstream marker(staging_ / kMarker);
  marker << token_ << "\n";
  if (!marker.flush()) Fail("write", staging_ / kMarker);
}

StagedRun::~StagedRun() {
  if (!committed_) RemoveQuietly(staging_);
}

void StagedRun::Commit() {
  // The marker is not part of the run; the lock's record alone names the folder now.
  if (::unlink((staging_ / kMarker).c_str()) != 0 && errno != ENOENT) Fail("remove", staging_ / kMarker);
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
  const fs::path aside = Beside(dir_, ".old-" + std::to_string(::getpid()) + "-" + token_);
  lock_.Note("aside " + aside.filename().string() + " " + std::to_string(old.st_dev) + " " + std::to_string(old.st_ino));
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
