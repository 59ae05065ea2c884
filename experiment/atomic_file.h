#pragma once
// Every output file of a run or a sweep is written through here, so that a reader
// (or a later run) never sees half a file: whole files go to a temporary beside the
// target and are renamed over it; JSON-lines files are appended a whole line at a
// time and flushed, so a killed writer leaves at most one torn last line.
#include <filesystem>
#include <string>

namespace anticipate::experiment {

// Writes `text` to `path` through `path.tmp` + rename (atomic on POSIX within one
// file system). Throws std::runtime_error naming the path when any step fails; the
// temporary is removed then.
void WriteFileAtomically(const std::filesystem::path& path, const std::string& text);

// Appends lines to a file, each written whole and flushed before Append returns.
// Not thread-safe: one writer per file (the executor serialises calls).
class LineWriter {
 public:
  // Truncates the file unless `append`. Throws std::runtime_error naming the path.
  LineWriter(const std::filesystem::path& path, bool append);
  ~LineWriter();
  LineWriter(const LineWriter&) = delete;
  LineWriter& operator=(const LineWriter&) = delete;
  // `line` without its newline.
  void Append(const std::string& line);
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

}  // namespace anticipate::experiment
