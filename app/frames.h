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
  bool progress = true;   // a "frame k/N" line on stderr when it is a terminal (off with -q)
};

// At most this many frames a run (a bad time or --fps must not fill the disk).
inline constexpr int kMaxFrames = 100000;

// Renders `trajectory` into frames_dir/000000.png ...; returns the number of frames.
// Prints progress to stderr on a terminal (options.progress). Throws on a scene without a world or
// more than kMaxFrames frames; throws Interrupted (app/stop.h) between frames on a
// stop signal.
int RenderTrajectory(const scenes::Scene& scene, const std::vector<sim::TrajectoryPoint>& trajectory,
                     const std::string& frames_dir, const FrameOptions& options);

// --fps (0.1..1000), --size (WIDTHxHEIGHT, 16..8192 each, digits only) and --video
// as `solve` and `render` take them; throws boost::program_options::error naming the
// value and the range.
FrameOptions ParseFrameOptions(const boost::program_options::variables_map& vm);

// Renders stage_dir/frames/ (and stage_dir/video.mp4 with options.video) and reports
// them under the names they get in `shown_dir` once the run is in place. A failed
// video throws std::runtime_error; a stop signal throws Interrupted.
void WriteFrames(const scenes::Scene& scene, const std::vector<sim::TrajectoryPoint>& trajectory,
                 const std::filesystem::path& stage_dir, const std::filesystem::path& shown_dir,
                 const FrameOptions& options);

// Reads a trajectory.csv written by `solve` (app/run_files.h ParseTrajectory: every
// number checked; errors name file, line and column).
std::vector<sim::TrajectoryPoint> ReadTrajectory(const std::string& path, const sim::HybridAutomaton& automaton);

}  // namespace anticipate::app
