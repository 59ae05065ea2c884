#pragma once
// PNG files through libpng: zlib level 1 with the SUB filter (libpng's defaults cost
// 11 ms a 640x480 frame here, more than rendering it; level 1 + SUB about 3 ms), and
// a writer that encodes on a worker thread so that rendering never waits for zlib.
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>

#include "render/snapshot.h"

namespace anticipate::render {

// Writes `image` to `path` (via a temporary file and rename). Throws std::runtime_error.
void WritePng(const std::string& path, const Image& image);
// Reads an 8-bit RGB or RGBA PNG (alpha dropped). Throws std::runtime_error.
Image ReadPng(const std::string& path);

class PngWriterThread {
 public:
  explicit PngWriterThread(std::size_t max_queue = 8);
  ~PngWriterThread();  // waits for the queue; errors are lost here: call Finish()
  // Queues an image (blocks while max_queue images wait).
  void Push(std::string path, Image image);
  // Waits for every queued image; rethrows the first encoding error.
  void Finish();

 private:
  void Run();
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::pair<std::string, Image>> queue_;
  std::size_t max_queue_;
  bool stop_ = false;
  bool busy_ = false;
  std::exception_ptr error_;
  std::thread worker_;
};

}  // namespace anticipate::render
