// anticipate: the command-line program. Commands: check, plan, solve, crosscheck, render, bench,
// aggregate, family, chain, settings.
#include <boost/program_options.hpp>

#include <csignal>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/run_folder.h"
#include "app/stop.h"
#include "sim/names.h"
#include "sim/simulator.h"

namespace po = boost::program_options;

namespace {

void PrintUsage() {
  std::cout << "usage: anticipate COMMAND [options]\n\n"
               "commands:\n"
               "  check SCENE   validate a scene file; print its automaton and subgoal automaton\n"
               "  plan SCENE    first value iteration with every SGA reward at its initial value\n"
               "  solve SCENE   run the hierarchical learner (Alg. 3) and report the result\n"
               "  crosscheck SCENE  drive the analytic and the Bullet plant alike; report divergence\n"
               "  render DIR    render the frames of a solved run again from DIR/trajectory.csv\n"
               "  bench         success rates and timings over seeds, planners, backends, families\n"
               "  aggregate R   the bench tables again from run records (runs.jsonl)\n"
               "  family ...    task families: list, show NAME, generate NAME --instance K [--split S]\n"
               "  chain N       print a generated scene: a chain of N locations\n"
               "  settings      print the learner settings (paper and default values) as a table\n\n"
               "Run 'anticipate COMMAND --help' for a command's options, 'anticipate --version' for the build.\n";
}

}  // namespace

static int Main(int argc, char** argv) {
  if (argc < 2) {
    PrintUsage();
    return 2;
  }
  const std::string command = argv[1];
  if (command == "--help" || command == "-h" || command == "help") {
    PrintUsage();
    return 0;
  }
  if (command == "--version" || command == "-V" || command == "version") {
    std::cout << anticipate::app::VersionText();
    return 0;
  }
  std::vector<std::string> args(argv + 2, argv + argc);
  try {
    if (command == "check") return anticipate::app::RunCheck(args);
    if (command == "plan") return anticipate::app::RunPlan(args);
    if (command == "solve") return anticipate::app::RunSolve(args);
    if (command == "crosscheck") return anticipate::app::RunCrosscheck(args);
    if (command == "render") return anticipate::app::RunRender(args);
    if (command == "bench") return anticipate::app::RunBench(args);
    if (command == "chain") return anticipate::app::RunChain(args);
    if (command == "settings") return anticipate::app::RunSettings(args);
    if (command == "family") return anticipate::app::RunFamily(args);
    if (command == "aggregate") return anticipate::app::RunAggregate(args);
    static const std::vector<std::string> kCommands = {"check", "plan", "solve", "crosscheck", "render", "bench",
                                                       "aggregate", "family", "chain", "settings", "help", "--version"};
    std::cerr << "anticipate: unknown command '" << command << "'" << anticipate::sim::DidYouMean(command, kCommands)
              << "\n";
    PrintUsage();
    return 2;
  } catch (const anticipate::app::Interrupted& e) {
    std::cerr << "anticipate " << command << ": " << e.what() << "; outputs are left as they were\n";
    return 128 + e.signal();
  } catch (const anticipate::sim::Stopped&) {
    // The learner saw StopFlag() mid-trial; by now every destructor has run.
    const int signal = anticipate::app::StopSignal();
    std::cerr << "anticipate " << command << ": " << anticipate::app::Interrupted(signal).what()
              << "; outputs are left as they were\n";
    return 128 + (signal ? signal : SIGINT);
  } catch (const anticipate::app::FolderBusy& e) {
    std::cerr << "anticipate " << command << ": " << e.what() << "\n";
    return 5;
  } catch (const po::error& e) {
    std::cerr << "anticipate " << command << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    // A failure after a stop request (a write cut short, a killed child) is the stop.
    if (const int signal = anticipate::app::StopSignal()) {
      std::cerr << "anticipate " << command << ": stopped by signal " << signal << " (" << anticipate::app::InFinalFolder(e.what())
                << "); outputs are left as they were\n";
      return 128 + signal;
    }
    std::cerr << "anticipate " << command << ": error: " << anticipate::app::InFinalFolder(e.what()) << "\n";
    return 1;
  }
}

int main(int argc, char** argv) {
  const int code = Main(argc, argv);
  anticipate::app::HoldStopSignals();  // done and cleaned up: a late signal waits (stop.h)
  return code;
}
