#pragma once
// Frames of a run: the trajectory posed by the kinematic tree and drawn offscreen.
#include <boost/program_options.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "sim/trajectory.h"
#include "render/snapshot.h"
#include "scenes/scene_loader.h"

namespace anticipate::app {

struct FrameOptions {
  double fps = 30;        // frames per second of simulated time
  int width = 640;
  int height = 480;
  bool video = false;     // also DIR/video.mp4 where ffmpeg is installed
};

// Renders `trajectory` into frames_dir/000000.png ...; returns the number of frames.
// Prints progress to stderr on a terminal. Throws on a scene without a world.
int RenderTrajectory(const scenes::Scene& scene, const std::vector<sim::TrajectoryPoint>& trajectory,
                     const std::string& frames_dir, const FrameOptions& options);

// --fps, --size and --video as `solve` and `render` take them; throws
// boost::program_options::error on a bad value.
FrameOptions ParseFrameOptions(const boost::program_options::variables_map& vm);

// Renders DIR/frames/ afresh (and DIR/video.mp4 with options.video) and reports it.
void WriteFrames(const scenes::Scene& scene, const std::vector<sim::TrajectoryPoint>& trajectory,
                 const std::filesystem::path& out_dir, const FrameOptions& options);

// Reads a trajectory.csv written by `solve`. Throws std::runtime_error naming the line.
std::vector<sim::TrajectoryPoint> ReadTrajectory(const std::string& path, const sim::HybridAutomaton& automaton);

}  // namespace anticipate::app
