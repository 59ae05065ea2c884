#include "app/frames.h"

#include <unistd.h>

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "app/run_files.h"
#include "app/stop.h"
#include "render/png.h"
#include "render/renderer.h"
#include "render/video.h"
#include "sim/kinematic_tree.h"
#include "scenes/snapshot.h"

namespace anticipate::app {

int RenderTrajectory(const scenes::Scene& scene, const std::vector<sim::TrajectoryPoint>& trajectory,
                     const std::string& frames_dir, const FrameOptions& options) {
  if (!scene.world.present) throw std::runtime_error("scene '" + scene.name + "' has no world: nothing to render");
  if (trajectory.empty()) throw std::runtime_error("the trajectory is empty: nothing to render");
  std::filesystem::create_directories(frames_dir);
  // Frames show the trajectory's states as posed kinematically: no physics world.
  const sim::KinematicTree tree(scene.automaton, scene.world);
  render::Renderer renderer(options.width, options.height);
  render::PngWriterThread writer;
  const bool tty = options.progress && isatty(STDERR_FILENO);
  const double end = trajectory.back().t;
  // In double first: a huge time or rate must not overflow the int.
  const double count = std::floor(end * options.fps + 1e-9) + 1;
  if (!(end >= 0 && count <= kMaxFrames)) {
    std::ostringstream message;
    message << "the trajectory ends at t = " << end << " s: at " << options.fps << " fps that is " << count
            << " frames, more than the limit of " << kMaxFrames << " (lower --fps)";
    throw std::runtime_error(message.str());
  }
  const int frames = static_cast<int>(count);
  std::size_t i = 0;
  for (int k = 0; k < frames; ++k) {
    ThrowIfStopped();
    const double t = k / options.fps;
    while (i + 1 < trajectory.size() && trajectory[i + 1].t <= t + 1e-9) ++i;
    std::ostringstream name;
    name << frames_dir << "/" << std::setw(6) << std::setfill('0') << k << ".png";
    writer.Push(name.str(), renderer.Render(scenes::SceneSnapshot(scene, tree.Pose(trajectory[i].location, trajectory[i].x), trajectory[i].location)));
    if (tty && (k % 10 == 0 || k + 1 == frames)) std::cerr << "\rframe " << k + 1 << "/" << frames << std::flush;
  }
  writer.Finish();
  if (tty) std::cerr << "\r" << std::string(30, ' ') << "\r";
  return frames;
}

namespace {

// A pixel count: decimal digits only (no sign, no spaces), no wrap-around.
bool ReadPixels(std::string_view text, int& out) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string_view::npos) return false;
  unsigned long long v = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (error != std::errc() || end != text.data() + text.size() || v < 16 || v > 8192) return false;
  out = static_cast<int>(v);
  return true;
}

}  // namespace

FrameOptions ParseFrameOptions(const boost::program_options::variables_map& vm) {
  FrameOptions o;
  o.fps = vm["fps"].as<double>();
  if (!(o.fps >= 0.1 && o.fps <= 1000)) {
    std::ostringstream message;
    message << "--fps must be in [0.1, 1000] frames per second of simulated time, got " << o.fps;
    throw boost::program_options::error(message.str());
  }
  const std::string size = vm["size"].as<std::string>();
  const std::size_t x = size.find('x');
  if (x == std::string::npos || !ReadPixels(std::string_view(size).substr(0, x), o.width) ||
      !ReadPixels(std::string_view(size).substr(x + 1), o.height))
    throw boost::program_options::error("--size must be WIDTHxHEIGHT with 16..8192 pixels each way (digits only), got '" +
                                        size + "'");
  o.video = vm.count("video") > 0;
  return o;
}

void WriteFrames(const scenes::Scene& scene, const std::vector<sim::TrajectoryPoint>& trajectory,
                 const std::filesystem::path& stage_dir, const std::filesystem::path& shown_dir,
                 const FrameOptions& options) {
  // The stage is fresh: no frames of an earlier, longer run to remove.
  const int count = RenderTrajectory(scene, trajectory, (stage_dir / "frames").string(), options);
  std::cout << "frames: " << count << " in " << (shown_dir / "frames").string() << " (" << options.width << "x"
            << options.height << " at " << options.fps << " fps)\n";
  if (options.video) {
    std::string message;
    const render::VideoResult video = render::EncodeVideo((stage_dir / "frames").string(), options.fps,
                                                          (stage_dir / "video.mp4").string(), message,
                                                          [] { return StopSignal() != 0; });
    if (video == render::VideoResult::kStopped) ThrowIfStopped();
    std::cout << "video: " << (video == render::VideoResult::kWritten ? "wrote " + (shown_dir / "video.mp4").string() : message)
              << "\n";
  }
}

std::vector<sim::TrajectoryPoint> ReadTrajectory(const std::string& path, const sim::HybridAutomaton& ha) {
  // 1 GB: far above any run's (about 100 bytes a row), far below what would exhaust memory.
  return ParseTrajectory(ReadRunFile(path, std::size_t{1} << 30), path, ha);
}

}  // namespace anticipate::app
