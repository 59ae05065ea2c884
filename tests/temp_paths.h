#pragma once
// Temporary paths of a test process, removed when it ends with every test passed.
#include <gtest/gtest.h>

#include <filesystem>
#include <mutex>
#include <string>
#include <system_error>
#include <vector>

namespace anticipate::testing {

// Paths a test process made under TempDir() (with what runs leave beside them: names
// that start with the path's name and a '.' or '-': locks, staging, logs), removed when
// the process exits with every test passed; a failure keeps them to look at.
class TempPaths {
 public:
  static TempPaths& Get() {
    static TempPaths paths;
    return paths;
  }
  const std::string& Add(const std::string& path) {
    std::lock_guard<std::mutex> hold(mutex_);
    paths_.push_back(path);
    return path;
  }
  TempPaths(const TempPaths&) = delete;
  TempPaths& operator=(const TempPaths&) = delete;
  ~TempPaths() {
    if (!::testing::UnitTest::GetInstance()->Passed()) return;
    namespace fs = std::filesystem;
    std::error_code ignored;
    for (const std::string& p : paths_) {
      const fs::path path = fs::path(p).lexically_normal();
      const std::string base = path.filename().string();
      std::vector<fs::path> beside;
      for (fs::directory_iterator it(path.parent_path(), ignored), end; !ignored && it != end; it.increment(ignored)) {
        const std::string name = it->path().filename().string();
        if (name.size() > base.size() && name.compare(0, base.size(), base) == 0 &&
            (name[base.size()] == '.' || name[base.size()] == '-'))
          beside.push_back(it->path());
      }
      ignored.clear();
      for (const fs::path& b : beside) fs::remove_all(b, ignored);
      fs::remove_all(path, ignored);
    }
  }

 private:
  TempPaths() = default;
  std::mutex mutex_;
  std::vector<std::string> paths_;
};

// `path` (under TempDir()), removed with what is beside it when the test process ends
// with every test passed.
inline std::string RemovedAtExit(const std::string& path) { return TempPaths::Get().Add(path); }

}  // namespace anticipate::testing
