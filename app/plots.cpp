#include "app/plots.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <set>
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

// ... and in a data file's comment line control characters are replaced (a newline
// would start a data row).
std::string OneLine(std::string text) {
  for (char& c : text)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return text;
}

std::string AxisLabel(const sim::StateVariable& v) { return Quoted(v.name + " [" + v.unit + "]"); }

// The learning curve of every subtask that ran learning trials, per iteration: its
// recorded greedy rollouts (SubtaskRecord::curve, the rows trace.jsonl holds) as
// learning_<iteration>_<from>_<to>.dat, and learning.gp drawing one 2x2 PNG each:
// distance to the subgoal (reached / missed marked) and mean |TD error|, against
// learning trials (left) and TD samples (right). Returns the number of subtasks
// written; 0 writes no script (a run the model prior solved has nothing to show).
int WriteLearningCurves(const scenes::Scene& scene, const learning::SubgoalAutomaton& sga,
                        const learning::SolveResult& result, const std::string& plots_dir) {
  namespace fs = std::filesystem;
  std::ostringstream script;
  int written = 0;
  std::set<std::string> stems;  // distinct names can share a stem once made safe
  for (const auto& it : result.trace) {
    for (const auto& sub : it.subtasks) {
      if (sub.trials == 0 || sub.curve.empty()) continue;
      const auto& e = sga.edges[sub.edge];
      const std::string& from = sga.states[e.from].name;
      const std::string& to = sga.states[e.to].name;
      std::ostringstream iteration;
      iteration << std::setw(3) << std::setfill('0') << it.iteration;
      const std::string base = "learning_" + iteration.str() + "_" + FileStem(from + "_" + to);
      std::string stem = base;
      for (int k = 2; !stems.insert(stem).second; ++k) stem = base + "_" + std::to_string(k);
      // max_digits10: the rows read back as the very doubles trace.jsonl holds. An
      // undefined distance (null there: a diverged end) is NaN, which gnuplot skips.
      std::ostringstream data;
      data << std::setprecision(17) << "# " << OneLine(scene.name + ", iteration " + std::to_string(it.iteration) +
                                                       ", subtask " + from + " -> " + to)
           << "\n# trials samples reached distance mean_abs_td\n";
      // A distance of exactly 0 has no place on a log axis: drawn at kFloor.
      constexpr double kFloor = 1e-3;
      double low = INFINITY, high = 0;
      bool undefined = false;
      for (const auto& p : sub.curve) {
        data << p.trials << " " << p.samples << " " << (p.reached ? 1 : 0) << " ";
        if (std::isfinite(p.distance)) data << p.distance;
        else data << "NaN";
        data << " " << p.mean_abs_td << "\n";
        // A finite distance beyond 1e300 is as diverged as an infinite one (and would
        // make the axis range infinite).
        if (std::isfinite(p.distance) && p.distance < 1e300) {
          low = std::min(low, std::max(p.distance, kFloor));
          high = std::max(high, p.distance);
        } else {
          undefined = true;
        }
      }
      experiment::WriteFileAtomically(fs::path(plots_dir) / (stem + ".dat"), data.str());
      // Undefined distances are drawn as crosses above every defined one.
      const double diverged = 3 * std::max(high, 10.0);
      if (undefined) high = diverged;
      // Whole decades with room around the points, and at least 0.1 .. 10 so that the
      // line at 1 is among them; set here because gnuplot 5.4's extended autoscale
      // ([*<0.1:10<*]) does not hold on a log axis.
      const double y_low = std::pow(10.0, std::floor(std::log10(std::min(0.1, low / 1.3))));
      const double y_high = std::pow(10.0, std::ceil(std::log10(std::max(10.0, high * 1.3))));
      // The same for mean |TD error|, over the rollouts a batch preceded.
      double td_low = INFINITY, td_high = 0;
      for (const auto& p : sub.curve)
        if (p.mean_abs_td > 0 && p.mean_abs_td < 1e300) {  // a diverged batch stays off the axis range
          td_low = std::min(td_low, p.mean_abs_td);
          td_high = std::max(td_high, p.mean_abs_td);
        }
      if (td_high == 0) td_low = td_high = 1;
      const double td_y_low = std::pow(10.0, std::floor(std::log10(td_low / 1.3)));
      const double td_y_high = std::pow(10.0, std::ceil(std::log10(td_high * 1.3)));
      const std::string dat = Quoted(stem + ".dat");
      std::ostringstream title;
      title << scene.name << ": iteration " << it.iteration << ", subtask " << from << " -> " << to << " in "
            << scene.automaton.locations[e.location].name << ": " << sub.trials << " learning trials, " << sub.samples
            << " TD samples, " << sub.steps - sub.samples - sub.execution_steps << " validation and "
            << sub.execution_steps << " executed steps, " << learning::ToString(sub.outcome)
            << (sub.restored ? " (keep_best restored an earlier rollout's weights)" : "");
      script << "reset\nset output " << Quoted(stem + ".png") << "\n"
             << "set multiplot layout 2,2 title " << Quoted(title.str()) << "\n"
             << "set grid\nunset key\n"
             << "set logscale y\nset format y '%g'\nfloored(d) = d > " << kFloor << " ? d : " << kFloor << "\n"
             << "set arrow 1 from graph 0, first 1 to graph 1, first 1 nohead dt 2 lc rgb 'gray40'\n";
      // From 0 (the entry, before any trial) to the last rollout, with a margin so no
      // point sits half on the frame; a one-point curve is not stretched around itself.
      const auto x_range = [](double last) {
        last = std::max(last, 1.0);
        std::ostringstream r;
        r << "set xrange [" << -0.03 * last << ":" << 1.03 * last << "]\n";
        return r.str();
      };
      const std::string xs[2][3] = {
          {"1", "learning trials", x_range(sub.curve.back().trials)},
          {"2", "TD samples (control steps of learning trials)", x_range(static_cast<double>(sub.curve.back().samples))}};
      for (const auto& [column, label, range] : xs) {
        script << "set title 'greedy rollouts: green dot reached, red ring missed"
               << (undefined ? ", red x diverged" : "") << "'\nset yrange [" << y_low << ":" << y_high << "]\n"
               << range << "set xlabel '" << label << "'\nset ylabel 'end distance to the subgoal [tolerances] (dashed: 1)'\n"
               << "plot " << dat << " using " << column << ":(valid(4) ? floored($4) : NaN) with lines lc rgb 'gray60', "
               << dat << " using " << column << ":($3 == 1 ? floored($4) : NaN) with points pt 7 ps 1.3 lc rgb '#1a9850', "
               << dat << " using " << column << ":($3 == 0 ? floored($4) : NaN) with points pt 6 ps 1.3 lw 2 lc rgb '#d73027'";
        if (undefined)
          script << ", " << dat << " using " << column << ":(valid(4) ? NaN : " << diverged
                 << ") with points pt 2 ps 1.5 lw 2 lc rgb '#d73027'";
        script << "\n";
      }
      script << "unset arrow 1\nset yrange [" << td_y_low << ":" << td_y_high << "]\n";
      for (const auto& [column, label, range] : xs)
        // mean_abs_td is 0 where no batch preceded the rollout (the one before training).
        script << "set title 'mean |TD error| per step of the learning trials before each rollout'\n"
               << range << "set xlabel '" << label << "'\nset ylabel 'mean |TD error|'\n"
               << "plot " << dat << " using " << column
               << ":($5 > 0 ? $5 : NaN) with linespoints pt 7 lw 2 lc rgb '#4575b4'\n";
      script << "unset multiplot\n";
      ++written;
    }
  }
  if (written == 0) return 0;
  experiment::WriteFileAtomically(fs::path(plots_dir) / "learning.gp",
                                  // Asked first, not tried: an unknown terminal ends the script.
                                  "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
                                  "  set terminal pngcairo size 1200,860 noenhanced font ',10'\n"
                                  "} else {\n  set terminal png size 1200,860\n}\n"
                                  "set datafile separator whitespace\n" +
                                      script.str());
  return written;
}

}  // namespace

std::string WritePlots(const scenes::Scene& scene, const learning::SubgoalAutomaton& sga,
                       const learning::Run& learner, const learning::SolveResult& result,
                       const std::string& plots_dir, const std::string& shown_dir) {
  namespace fs = std::filesystem;
  const auto& ha = scene.automaton;
  const int n = ha.StateDimension();
  fs::create_directories(plots_dir);
  std::ostringstream script;
  // The plain png terminal where cairo is missing, asked first: setting an unknown
  // terminal would end the script.
  script << "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n  set terminal pngcairo size 800,600 noenhanced\n"
            "} else {\n  set terminal png size 800,600\n}\n";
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
  std::ostringstream states_title;
  states_title << "Fig. 6(f): state over time in the last execution (" << result.last_execution_steps << " steps, "
               << result.last_execution_seconds << " s; dashed: location switches)";
  script << "reset\nset output 'states.png'\nset title " << Quoted(states_title.str()) << "\n"
         << "set xlabel 't [s]'\nset ylabel 'state'\nset key outside right\n";
  for (double t : switches) script << "set arrow from " << t << ", graph 0 to " << t << ", graph 1 nohead dt 2 lc rgb 'gray40'\n";
  script << "plot ";
  for (int d = 0; d < n; ++d)
    script << (d ? ", " : "") << "'states.dat' using 1:" << d + 2 << " with lines lw 2 title "
           << AxisLabel(ha.variables[d]);
  script << "\n";
  experiment::WriteFileAtomically(fs::path(plots_dir) / "plots.gp", script.str());
  const int curves = WriteLearningCurves(scene, sga, result, plots_dir);
  const std::string learning_note =
      curves ? std::to_string(curves) + " learning curves (learning_*)"
             : "no learning curves (no subtask ran a learning trial)";
  if (!render::ProgramOnPath("gnuplot"))
    return "plots: data and " + std::string(curves ? "plots.gp, learning.gp" : "plots.gp") + " in " + shown_dir +
           ", " + learning_note + "; gnuplot is not installed, so no PNGs";
  std::vector<std::string> argv = {"gnuplot", "plots.gp"};
  // One gnuplot session runs both; learning.gp sets its own terminal and resets per plot.
  if (curves) argv.push_back("learning.gp");
  const render::ProgramRun gnuplot = render::RunProgram(argv, plots_dir, (fs::path(plots_dir) / "gnuplot.log").string(),
                                                        [] { return StopSignal() != 0; });
  if (gnuplot.stopped) ThrowIfStopped();
  if (!gnuplot.Succeeded()) return "plots: gnuplot failed, see " + shown_dir + "/gnuplot.log";
  // A log is kept only when gnuplot had something to say.
  std::error_code ignored;
  const fs::path log = fs::path(plots_dir) / "gnuplot.log";
  if (fs::is_regular_file(log, ignored) && fs::file_size(log, ignored) == 0) fs::remove(log, ignored);
  return "plots: " + std::to_string(panel) + " value-function slices, states.png and " + learning_note + " in " +
         shown_dir;
}

}  // namespace anticipate::app
