#include "app/plots.h"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "app/stop.h"
#include "experiment/atomic_file.h"
#include "learning/linear_model.h"
#include "render/video.h"

namespace anticipate::app {
namespace {

// The two dimensions a slice of location z shows: what it moves first, then the rest.
std::pair<int, int> SliceDims(const sim::Location& z, int n) {
  std::vector<int> order = learning::MovableCoordinates(z);
  for (int d = 0; d < n; ++d)
    if (std::find(order.begin(), order.end(), d) == order.end()) order.push_back(d);
  return {order[0], order.size() > 1 ? order[1] : order[0]};
}

// Scene names are free text: in a file name only [A-Za-z0-9._+-] is kept (no '/',
// so nothing is written outside the folder) ...
std::string FileStem(const std::string& name) {
  std::string out;
  for (char c : name)
    out += std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '+' || c == '.' ? c : '_';
  return out;
}

// ... and in the gnuplot script text goes in single quotes, where gnuplot performs no
// substitution (backquotes would run a command); a quote is doubled, and control
// characters (a newline would end the command), '`' and '@' are replaced.
std::string Quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') out += "''";
    else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f || c == '`' || c == '@') out += '?';
    else out += c;
  }
  return out + "'";
}

std::string AxisLabel(const sim::StateVariable& v) { return Quoted(v.name + " [" + v.unit + "]"); }

}  // namespace

std::string WritePlots(const scenes::Scene& scene, const learning::SubgoalAutomaton& sga,
                       const learning::Run& learner, const learning::SolveResult& result,
                       const std::string& plots_dir, const std::string& shown_dir) {
  namespace fs = std::filesystem;
  const auto& ha = scene.automaton;
  const int n = ha.StateDimension();
  fs::create_directories(plots_dir);
  std::ostringstream script;
  script << "set terminal pngcairo size 800,600 noenhanced\n";
  // Fall back to the plain png terminal where cairo is missing (gnuplot-nox has both).
  script << "if (strstrt(GPVAL_TERMINALS, 'pngcairo') == 0) set terminal png size 800,600\n";
  script << "set datafile separator whitespace\n";
  if (result.trace.empty()) return "plots: nothing to plot";
  const auto& last = result.trace.back();
  int panel = 0;
  for (const auto& sub : last.subtasks) {
    const auto& e = sga.edges[sub.edge];
    const learning::ValueFunction* v = learner.ValueOf(sub.edge);
    if (!v || !v->HasTarget()) continue;
    const sim::Location& z = ha.locations[e.location];
    const auto [dx, dy] = SliceDims(z, n);
    const std::string name = FileStem(sga.states[e.from].name + "_" + sga.states[e.to].name);
    std::ostringstream grid;
    grid << std::setprecision(8);
    constexpr int kCells = 60;
    for (int i = 0; i <= kCells; ++i) {
      for (int j = 0; j <= kCells; ++j) {
        sim::Vector x = sub.entry;
        x[dx] = z.invariant.lo[dx] + (z.invariant.hi[dx] - z.invariant.lo[dx]) * i / kCells;
        x[dy] = z.invariant.lo[dy] + (z.invariant.hi[dy] - z.invariant.lo[dy]) * j / kCells;
        grid << x[dx] << " " << x[dy] << " " << v->Value(x) << "\n";
      }
      grid << "\n";
    }
    experiment::WriteFileAtomically(fs::path(plots_dir) / ("v_" + name + ".dat"), grid.str());
    std::ostringstream path;
    for (const auto& p : result.trajectory)
      if (p.location == e.location && p.t >= 0) path << p.x[dx] << " " << p.x[dy] << "\n";
    experiment::WriteFileAtomically(fs::path(plots_dir) / ("trajectory_" + name + ".dat"), path.str());
    const char letter = static_cast<char>('a' + panel++);
    script << "set output 'v_" << name << ".png'\n"
           << "set title "
           << Quoted(std::string("Fig. 6(") + letter + "): V of subtask " + sga.states[e.from].name + " -> " +
                     sga.states[e.to].name + " in " + z.name + " (others at the entry state)")
           << "\nset xlabel " << AxisLabel(ha.variables[dx]) << "\nset ylabel " << AxisLabel(ha.variables[dy]) << "\n"
           << "set cblabel 'V'\nset view map\nset pm3d map\nset palette rgb 33,13,10\nunset key\n"
           << "splot 'v_" << name << ".dat' using 1:2:3 with pm3d, 'trajectory_" << name
           << ".dat' using 1:2:(0) with lines lw 3 lc rgb 'black'\n"
           << "unset view\nunset pm3d\n";
  }
  // Fig. 6(f): the state over time, location switches as vertical lines.
  std::ostringstream states;
  states << std::setprecision(8);
  std::vector<double> switches;
  for (std::size_t k = 0; k < result.trajectory.size(); ++k) {
    const auto& p = result.trajectory[k];
    if (k > 0 && p.location != result.trajectory[k - 1].location) switches.push_back(p.t);
    states << p.t;
    for (int d = 0; d < n; ++d) states << " " << p.x[d];
    states << "\n";
  }
  experiment::WriteFileAtomically(fs::path(plots_dir) / "states.dat", states.str());
  script << "reset\nset output 'states.png'\nset title 'Fig. 6(f): state over time (dashed: location switches)'\n"
         << "set xlabel 't [s]'\nset ylabel 'state'\nset key outside right\n";
  for (double t : switches) script << "set arrow from " << t << ", graph 0 to " << t << ", graph 1 nohead dt 2 lc rgb 'gray40'\n";
  script << "plot ";
  for (int d = 0; d < n; ++d)
    script << (d ? ", " : "") << "'states.dat' using 1:" << d + 2 << " with lines lw 2 title "
           << AxisLabel(ha.variables[d]);
  script << "\n";
  experiment::WriteFileAtomically(fs::path(plots_dir) / "plots.gp", script.str());
  if (!render::ProgramOnPath("gnuplot"))
    return "plots: data and plots.gp in " + shown_dir + "; gnuplot is not installed, so no PNGs";
  const render::ProgramRun gnuplot = render::RunProgram({"gnuplot", "plots.gp"}, plots_dir,
                                                        (fs::path(plots_dir) / "gnuplot.log").string(),
                                                        [] { return StopSignal() != 0; });
  if (gnuplot.stopped) ThrowIfStopped();
  if (!gnuplot.Succeeded()) return "plots: gnuplot failed, see " + shown_dir + "/gnuplot.log";
  return "plots: " + std::to_string(panel) + " value-function slices and states.png in " + shown_dir;
}

}  // namespace anticipate::app
