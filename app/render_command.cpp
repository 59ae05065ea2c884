// `anticipate render DIR`: the frames of a saved run, without learning.
#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "app/commands.h"
#include "app/frames.h"
#include "scenes/scene_loader.h"
#include "scenes/scene_ref.h"

namespace po = boost::program_options;

namespace anticipate::app {

int RunRender(const std::vector<std::string>& args) {
  po::options_description options("options");
  options.add_options()("help,h", "show this help")("dir", po::value<std::string>(), "output folder of `solve --out`")(
      "scene", po::value<std::string>(), "scene file (default: the one summary.json names)")(
      "fps", po::value<double>()->default_value(30), "frames per second of simulated time")(
      "size", po::value<std::string>()->default_value("640x480"), "frame size WIDTHxHEIGHT")(
      "video", "also DIR/video.mp4 (needs ffmpeg)");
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
  const std::filesystem::path dir = vm["dir"].as<std::string>();
  std::string scene_path;
  if (vm.count("scene")) {
    scene_path = vm["scene"].as<std::string>();
  } else {
    std::ifstream in(dir / "summary.json");
    if (!in) throw std::runtime_error((dir / "summary.json").string() + ": cannot open");
    nlohmann::json summary;
    try {
      in >> summary;
      scene_path = summary.at("scene").get<std::string>();
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error((dir / "summary.json").string() + ": " + e.what());
    }
  }
  const auto loaded = scenes::LoadSceneRef(scene_path);
  const scenes::Scene& scene = *loaded;
  const auto trajectory = ReadTrajectory((dir / "trajectory.csv").string(), scene.automaton);
  WriteFrames(scene, trajectory, dir, ParseFrameOptions(vm));
  return 0;
}

}  // namespace anticipate::app
