#include "render/png.h"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <filesystem>
#include <memory>
#include <stdexcept>

namespace anticipate::render {

namespace {
// Where a PNG is written: the file, and errno of the first failed write. libpng's
// default handlers print "libpng error: Write Error" and lose the reason.
struct PngSink {
  FILE* file = nullptr;
  int error = 0;
  std::string message;
};

void WriteData(png_structp png, png_bytep data, png_size_t length) {
  auto* sink = static_cast<PngSink*>(png_get_io_ptr(png));
  if (std::fwrite(data, 1, length, sink->file) != length) {
    sink->error = errno ? errno : EIO;
    png_error(png, "write failed");
  }
}

void FlushData(png_structp png) {
  auto* sink = static_cast<PngSink*>(png_get_io_ptr(png));
  if (std::fflush(sink->file) != 0 && !sink->error) sink->error = errno ? errno : EIO;
}

[[noreturn]] void OnError(png_structp png, png_const_charp message) {
  static_cast<PngSink*>(png_get_error_ptr(png))->message = message ? message : "";
  png_longjmp(png, 1);
}

void OnWarning(png_structp, png_const_charp) {}
}  // namespace

void WritePng(const std::string& path, const Image& image) {
  const std::string tmp = path + ".tmp";
  PngSink sink;
  sink.file = std::fopen(tmp.c_str(), "wb");
  if (!sink.file) throw std::runtime_error("cannot write " + tmp + ": " + std::strerror(errno));
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, OnError, OnWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(sink.file);
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write " + tmp + ": " +
                             (sink.error ? std::strerror(sink.error) : "libpng: " + sink.message));
  }
  png_set_write_fn(png, &sink, WriteData, FlushData);
  png_set_compression_level(png, 1);
  png_set_filter(png, 0, PNG_FILTER_SUB);
  png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y)
    png_write_row(png, const_cast<png_bytep>(&image.rgb[static_cast<std::size_t>(y) * image.width * 3]));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  // A full disk may show only here (buffered writes); no temporary survives a failure.
  errno = 0;
  const bool flushed = std::fflush(sink.file) == 0;
  const int flush_error = errno;
  if (std::fclose(sink.file) != 0 || !flushed || sink.error) {
    const int error = sink.error ? sink.error : flush_error ? flush_error : errno ? errno : EIO;
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write " + tmp + ": " + std::strerror(error));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot rename " + tmp + " to " + path + ": " + std::strerror(error));
  }
}

Image ReadPng(const std::string& path) {
  FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) throw std::runtime_error("cannot read " + path);
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  Image image;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    std::fclose(file);
    throw std::runtime_error("libpng failed reading " + path);
  }
  png_init_io(png, file);
  png_read_info(png, info);
  if (png_get_bit_depth(png, info) != 8) png_error(png, "not 8-bit");
  const int type = png_get_color_type(png, info);
  if (type != PNG_COLOR_TYPE_RGB && type != PNG_COLOR_TYPE_RGBA) png_error(png, "not RGB");
  if (type == PNG_COLOR_TYPE_RGBA) png_set_strip_alpha(png);
  png_read_update_info(png, info);
  image.width = static_cast<int>(png_get_image_width(png, info));
  image.height = static_cast<int>(png_get_image_height(png, info));
  image.rgb.resize(static_cast<std::size_t>(image.width) * image.height * 3);
  for (int y = 0; y < image.height; ++y) png_read_row(png, &image.rgb[static_cast<std::size_t>(y) * image.width * 3], nullptr);
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(file);
  return image;
}

PngWriterThread::PngWriterThread(std::size_t max_queue) : max_queue_(max_queue), worker_([this] { Run(); }) {}

PngWriterThread::~PngWriterThread() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  worker_.join();
}

void PngWriterThread::Push(std::string path, Image image) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < max_queue_ || error_; });
  if (error_) return;  // reported by Finish()
  queue_.emplace_back(std::move(path), std::move(image));
  changed_.notify_all();
}

void PngWriterThread::Finish() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return (queue_.empty() && !busy_) || error_; });
  if (error_) std::rethrow_exception(error_);
}

void PngWriterThread::Run() {
  for (;;) {
    std::pair<std::string, Image> job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [&] { return !queue_.empty() || stop_; });
      if (queue_.empty()) return;
      job = std::move(queue_.front());
      queue_.pop_front();
      busy_ = true;
    }
    try {
      WritePng(job.first, job.second);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!error_) error_ = std::current_exception();
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      busy_ = false;
    }
    changed_.notify_all();
  }
}

}  // namespace anticipate::render
