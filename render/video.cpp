#include "render/video.h"

#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace anticipate::render {

bool ProgramOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':'))
    if (!dir.empty() && std::filesystem::exists(std::filesystem::path(dir) / program)) return true;
  return false;
}

namespace {
std::string Quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
}  // namespace

bool EncodeVideo(const std::string& frames_dir, double fps, const std::string& output, std::string& message) {
  if (!FfmpegAvailable()) {
    message = "ffmpeg is not installed (apt-get install ffmpeg); the frames are written, the video is not";
    return false;
  }
  const std::string tmp = output + ".tmp.mp4";
  std::ostringstream cmd;
  cmd << "ffmpeg -nostdin -y -loglevel error -framerate " << fps << " -i " << Quote(frames_dir + "/%06d.png")
      << " -c:v libx264 -pix_fmt yuv420p -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' " << Quote(tmp);
  if (std::system(cmd.str().c_str()) != 0) {
    std::filesystem::remove(tmp);
    message = "ffmpeg failed: " + cmd.str();
    return false;
  }
  std::filesystem::rename(tmp, output);
  message = "wrote " + output;
  return true;
}

}  // namespace anticipate::render
