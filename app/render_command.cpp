// `anticipate render DIR`: the frames of a saved run, without learning.
#include <boost/program_options.hpp>

#include <filesystem>
#include <iostream>

#include "app/commands.h"
#include "app/frames.h"
#include "app/run_files.h"
#include "app/run_folder.h"
#include "app/stop.h"
#include "scenes/scene_loader.h"
#include "scenes/scene_ref.h"

namespace po = boost::program_options;

namespace anticipate::app {

int RunRender(const std::vector<std::string>& args) {
  InstallStopHandlers();
  po::options_description options("options");
  options.add_options()("help,h", "show this help")("dir", po::value<std::string>(), "output folder of `solve --out`")(
      "scene", po::value<std::string>(), "scene file (default: the one summary.json names)")(
      "fps", po::value<double>()->default_value(30), "frames per second of simulated time")(
      "size", po::value<std::string>()->default_value("640x480"), "frame size WIDTHxHEIGHT")(
      "video", "also DIR/video.mp4 (needs ffmpeg); without it an earlier DIR/video.mp4 is removed with the old frames");
  po::positional_options_description positional;
  positional.add("dir", 1);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(options).positional(positional).run(), vm);
  po::notify(vm);
  if (vm.count("help")) {
    std::cout << "usage: anticipate render DIR [options]\nRenders DIR/frames/ again from DIR/trajectory.csv and "
                 "DIR/summary.json, without learning.\n\n"
              << options;
    return 0;
  }
  if (!vm.count("dir")) throw po::error("missing the DIR argument (see --help)");
  const FrameOptions frame_options = ParseFrameOptions(vm);
  const std::filesystem::path shown_dir = vm["dir"].as<std::string>();
  const std::filesystem::path dir = CheckOutFolder(shown_dir.string(), /*replaces_run=*/false, "DIR");
  if (!std::filesystem::is_directory(dir))
    throw std::runtime_error((shown_dir / "summary.json").string() + ": cannot open: " + shown_dir.string() +
                             " is not a folder");
  // Locked before reading, so that no run swaps the folder in between; everything
  // is read and checked before anything is written: a bad input changes nothing.
  const OutputLock lock(dir);
  std::string scene_path;
  if (vm.count("scene")) {
    scene_path = vm["scene"].as<std::string>();
  } else {
    const std::string summary_path = (shown_dir / "summary.json").string();
    const SummaryScene summary = ParseSummaryScene(ReadRunFile(summary_path, std::size_t{64} << 20), summary_path);
    // The absolute path first: the reference as given may be relative to another folder.
    std::error_code error;
    scene_path = !summary.scene_file.empty() && std::filesystem::is_regular_file(summary.scene_file, error)
                     ? summary.scene_file
                     : summary.scene;
  }
  const auto loaded = scenes::LoadSceneRef(scene_path);
  const scenes::Scene& scene = *loaded;
  const auto trajectory = ReadTrajectory((shown_dir / "trajectory.csv").string(), scene.automaton);
  StagedRun staged(lock, {"frames", "video.mp4"});
  WriteFrames(scene, trajectory, staged.path(), shown_dir, frame_options);
  ThrowIfStopped();  // the last moment a stop signal keeps the old frames
  staged.Commit();
  return 0;
}

}  // namespace anticipate::app
