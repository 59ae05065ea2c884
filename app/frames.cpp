#include "app/frames.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <cstdio>
#include <sstream>

#include "render/png.h"
#include "render/renderer.h"
#include "render/video.h"
#include "sim/kinematic_tree.h"

namespace anticipate::app {
namespace {

render::Snapshot SnapshotOf(const scenes::Scene& scene, const std::vector<sim::BodyPose>& poses, int location) {
  const sim::WorldSpec& w = scene.world;
  render::Snapshot snap;
  snap.camera = {w.camera_eye, w.camera_target, w.camera_fov};
  snap.location = location;
  snap.location_count = static_cast<int>(scene.automaton.locations.size());
  snap.ground_height = w.table_top - w.table_size.z() - 0.001;
  render::Shape table;
  table.kind = render::Shape::Kind::kBox;
  table.size = w.table_size;
  table.position = sim::Vector3(0, 0, w.table_top - 0.5 * w.table_size.z());
  table.colour = w.table_colour;
  snap.shapes.push_back(table);
  for (std::size_t b = 0; b < poses.size(); ++b) {
    const sim::BodySpec& body = w.bodies[b];
    render::Shape s;
    s.kind = body.shape == sim::BodySpec::Shape::kBox        ? render::Shape::Kind::kBox
             : body.shape == sim::BodySpec::Shape::kCylinder ? render::Shape::Kind::kCylinder
                                                             : render::Shape::Kind::kSphere;
    s.size = body.size;
    s.position = poses[b].position;
    s.orientation = poses[b].orientation;
    s.colour = body.colour;
    snap.shapes.push_back(s);
  }
  return snap;
}

}  // namespace

int RenderTrajectory(const scenes::Scene& scene, const std::vector<sim::TrajectoryPoint>& trajectory,
                     const std::string& frames_dir, const FrameOptions& options) {
  if (!scene.world.present) throw std::runtime_error("scene '" + scene.name + "' has no world: nothing to render");
  if (trajectory.empty()) throw std::runtime_error("the trajectory is empty: nothing to render");
  std::filesystem::create_directories(frames_dir);
  // Frames show the trajectory's states as posed kinematically: no physics world.
  const sim::KinematicTree tree(scene.automaton, scene.world);
  render::Renderer renderer(options.width, options.height);
  render::PngWriterThread writer;
  const bool tty = isatty(STDERR_FILENO);
  const double end = trajectory.back().t;
  const int frames = static_cast<int>(std::floor(end * options.fps + 1e-9)) + 1;
  std::size_t i = 0;
  for (int k = 0; k < frames; ++k) {
    const double t = k / options.fps;
    while (i + 1 < trajectory.size() && trajectory[i + 1].t <= t + 1e-9) ++i;
    std::ostringstream name;
    name << frames_dir << "/" << std::setw(6) << std::setfill('0') << k << ".png";
    writer.Push(name.str(), renderer.Render(SnapshotOf(scene, tree.Pose(trajectory[i].location, trajectory[i].x), trajectory[i].location)));
    if (tty && (k % 10 == 0 || k + 1 == frames)) std::cerr << "\rframe " << k + 1 << "/" << frames << std::flush;
  }
  writer.Finish();
  if (tty) std::cerr << "\r" << std::string(30, ' ') << "\r";
  return frames;
}

FrameOptions ParseFrameOptions(const boost::program_options::variables_map& vm) {
  FrameOptions o;
  o.fps = vm["fps"].as<double>();
  if (!(o.fps > 0 && o.fps <= 1000)) throw boost::program_options::error("--fps must be in (0, 1000], got " + std::to_string(o.fps));
  const std::string size = vm["size"].as<std::string>();
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(size.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || x != 'x' || w < 16 || h < 16 || w > 8192 ||
      h > 8192)
    throw boost::program_options::error("--size must be WIDTHxHEIGHT with 16..8192 pixels each way, got '" + size + "'");
  o.width = w;
  o.height = h;
  o.video = vm.count("video") > 0;
  return o;
}

void WriteFrames(const scenes::Scene& scene, const std::vector<sim::TrajectoryPoint>& trajectory,
                 const std::filesystem::path& out_dir, const FrameOptions& options) {
  const std::filesystem::path frames = out_dir / "frames";
  std::filesystem::remove_all(frames);  // no stale frames of an earlier, longer run
  const int count = RenderTrajectory(scene, trajectory, frames.string(), options);
  std::cout << "frames: " << count << " in " << frames.string() << " (" << options.width << "x" << options.height
            << " at " << options.fps << " fps)\n";
  if (options.video) {
    std::string message;
    render::EncodeVideo(frames.string(), options.fps, (out_dir / "video.mp4").string(), message);
    std::cout << "video: " << message << "\n";
  }
}

std::vector<sim::TrajectoryPoint> ReadTrajectory(const std::string& path, const sim::HybridAutomaton& ha) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::string line;
  std::getline(in, line);
  const int n = ha.StateDimension(), m = ha.InputDimension();
  std::vector<sim::TrajectoryPoint> points;
  for (int number = 2; std::getline(in, line); ++number) {
    std::stringstream cells(line);
    std::string cell;
    std::vector<std::string> fields;
    while (std::getline(cells, cell, ',')) fields.push_back(cell);
    if (static_cast<int>(fields.size()) != 2 + n + m)
      throw std::runtime_error(path + ":" + std::to_string(number) + ": expected " + std::to_string(2 + n + m) +
                               " fields, got " + std::to_string(fields.size()));
    sim::TrajectoryPoint p{0, ha.FindLocation(fields[1]), sim::Vector(n), sim::Vector(m)};
    if (p.location < 0) throw std::runtime_error(path + ":" + std::to_string(number) + ": unknown location '" + fields[1] + "'");
    try {
      p.t = std::stod(fields[0]);
      for (int d = 0; d < n; ++d) p.x[d] = std::stod(fields[2 + d]);
      for (int d = 0; d < m; ++d) p.u[d] = std::stod(fields[2 + n + d]);
    } catch (const std::exception&) {
      throw std::runtime_error(path + ":" + std::to_string(number) + ": not a number in '" + line + "'");
    }
    points.push_back(std::move(p));
  }
  return points;
}

}  // namespace anticipate::app
