#include "learning/sequence_lp.h"

#include <coin/ClpSimplex.hpp>
#include <coin/CoinPackedMatrix.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <stdexcept>

#include "learning/linear_model.h"
#include "sim/simulator.h"

namespace anticipate::learning {

namespace {

using sim::Matrix;

const double kInf = COIN_DBL_MAX;
// The largest |cost| handed to CLP (its own checks assert at 1e25).
const double kLargestCost = 1e20;

// A sparse LP under construction: min cost'x, row_lo <= Mx <= row_hi, col bounds.
class Lp {
 public:
  int AddColumn(double lo, double hi, double cost) {
    col_lo_.push_back(lo);
    col_hi_.push_back(hi);
    cost_.push_back(cost);
    return static_cast<int>(cost_.size()) - 1;
  }
  void SetBounds(int column, double lo, double hi) {
    col_lo_[column] = lo;
    col_hi_[column] = hi;
  }
  // sum terms = constant part moved to the bounds by the caller.
  void AddRow(const std::vector<std::pair<int, double>>& terms, double lo, double hi) {
    const int row = static_cast<int>(row_lo_.size());
    for (const auto& [column, value] : terms)
      if (value != 0.0) {
        rows_.push_back(row);
        cols_.push_back(column);
        values_.push_back(value);
      }
    row_lo_.push_back(lo);
    row_hi_.push_back(hi);
  }
  // Optimal: `solution` is set. Otherwise `failure` says why: empty when CLP proved
  // the LP infeasible, a sentence when the LP could not be solved at all.
  bool Solve(std::vector<double>& solution, std::string* failure = nullptr) const {
    if (failure) failure->clear();
    auto fail = [&](const std::string& why) {
      if (failure) *failure = why;
      return false;
    };
    // CLP asserts (aborts the process) on costs of 1e25 and more, and NaN anywhere
    // poisons it: refuse such an LP here rather than hand it over.
    double largest = 0;
    for (double c : cost_) {
      if (!std::isfinite(c)) return fail("the model's LP has a non-finite cost");
      largest = std::max(largest, std::abs(c));
    }
    for (double v : values_)
      if (!std::isfinite(v)) return fail("the model's LP has a non-finite coefficient");
    for (const auto* bounds : {&col_lo_, &col_hi_, &row_lo_, &row_hi_})
      for (double v : *bounds)
        if (std::isnan(v)) return fail("the model's LP has a bound that is not a number");
    // Scaling the objective does not move its optimum; it is applied only past the
    // point where CLP's checks would fire, so in-range LPs are solved exactly as before.
    std::vector<double> scaled;
    const double* cost = cost_.data();
    if (largest > kLargestCost) {
      scaled = cost_;
      for (double& c : scaled) c *= kLargestCost / largest;
      cost = scaled.data();
    }
    CoinPackedMatrix matrix(true, rows_.data(), cols_.data(), values_.data(),
                            static_cast<CoinBigIndex>(values_.size()));
    matrix.setDimensions(static_cast<int>(row_lo_.size()), static_cast<int>(cost_.size()));
    // A copy of one unsolved model: CLP builds its message tables from text in each
    // constructor, which costs as much as solving one of these small LPs.
    static const ClpSimplex fresh = [] {
      ClpSimplex m;
      m.setLogLevel(0);
      return m;
    }();
    ClpSimplex model(fresh);
    model.loadProblem(matrix, col_lo_.data(), col_hi_.data(), cost, row_lo_.data(), row_hi_.data());
    model.dual();
    if (!model.isProvenOptimal()) {
      // 1, 2: proven primal or dual infeasible (no plan); 3-5: the solver gave up.
      if (model.status() == 1 || model.status() == 2) return fail("");
      return fail("the model's LP could not be solved (CLP status " + std::to_string(model.status()) + ")");
    }
    const double* x = model.getColSolution();
    for (std::size_t i = 0; i < cost_.size(); ++i)
      if (!std::isfinite(x[i])) return fail("the model's LP solution is not finite");
    solution.assign(x, x + cost_.size());
    return true;
  }

 private:
  std::vector<double> col_lo_, col_hi_, cost_, row_lo_, row_hi_;
  std::vector<int> rows_, cols_;
  std::vector<double> values_;
};

// An affine expression in LP columns: sum coef * column + constant.
struct Affine {
  std::vector<std::pair<int, double>> terms;
  double constant = 0;
};

// The state at the entry of a step, coordinate-wise, as affine expressions.
using AffineState = std::vector<Affine>;

AffineState ConstantState(const Vector& x) {
  AffineState s(x.size());
  for (int d = 0; d < x.size(); ++d) s[d].constant = x[d];
  return s;
}

AffineState ColumnsState(const std::vector<int>& columns) {
  AffineState s(columns.size());
  for (std::size_t d = 0; d < columns.size(); ++d) s[d].terms = {{columns[d], 1.0}};
  return s;
}

// reset(y) = map * y + offset over the columns of y.
AffineState ResetOf(const sim::Reset& reset, const std::vector<int>& y) {
  const int n = static_cast<int>(y.size());
  AffineState s(n);
  for (int d = 0; d < n; ++d) {
    for (int k = 0; k < n; ++k)
      if (reset.map(d, k) != 0.0) s[d].terms.emplace_back(y[k], reset.map(d, k));
    s[d].constant = reset.offset[d];
  }
  return s;
}

struct MarginSpec {
  bool on = false;
  double lo = 0, hi = 1, weight = 0;
};

// a . expr in [lo, hi]; with margin.on shrunk by s * half-width, s a new column of
// its own (each slab keeps its own margin: one tight slab does not loosen the others).
// Returns s's column, or -1.
// `keep_out` (a.x's units): the margin is at least this much where the slab allows.
int AddSlab(Lp& lp, const Vector& a, const AffineState& x, double lo, double hi, const MarginSpec& margin,
            double keep_out = 0.0) {
  std::vector<std::pair<int, double>> terms;
  double constant = 0;
  for (int d = 0; d < a.size(); ++d) {
    if (a[d] == 0.0) continue;
    for (const auto& [c, v] : x[d].terms) terms.emplace_back(c, a[d] * v);
    constant += a[d] * x[d].constant;
  }
  const double half = 0.5 * (hi - lo);
  const bool shrink = margin.on && std::isfinite(half) && half < 1e6;
  if (!shrink) {
    lp.AddRow(terms, std::isfinite(lo) ? lo - constant : -kInf, std::isfinite(hi) ? hi - constant : kInf);
    return -1;
  }
  const double least = std::max(margin.lo, std::min(margin.hi, half > 0 ? keep_out / half : 0.0));
  const int s = lp.AddColumn(least, margin.hi, -margin.weight);
  auto lower = terms, upper = terms;
  lower.emplace_back(s, -half);  // a.x - s h >= lo
  upper.emplace_back(s, half);   // a.x + s h <= hi
  lp.AddRow(lower, lo - constant, kInf);
  lp.AddRow(upper, -kInf, hi - constant);
  return s;
}

bool IsZero(const Matrix& m) { return m.size() == 0 || m.cwiseAbs().maxCoeff() == 0.0; }

struct Built {
  Lp lp;
  std::vector<std::vector<int>> ends;  // y columns per step
  std::vector<std::vector<int>> margins;  // s columns per step
};

Built Build(const sim::HybridAutomaton& ha, const std::vector<SequenceStep>& steps, const Vector& entry,
            const SequenceLpOptions& o, const std::optional<Vector>& first_end, const std::optional<Vector>& last_end) {
  Built b;
  Lp& lp = b.lp;
  const int n = ha.StateDimension();
  const Vector umax = ha.InputLimits();
  AffineState e = ConstantState(entry);
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const SequenceStep& step = steps[i];
    const sim::Location& z = ha.locations[step.location];
    const MarginSpec margin{true, o.min_margin, std::max(o.min_margin, o.margin_cap), o.margin_weight};
    const MarginSpec none{};
    b.margins.emplace_back();
    std::vector<int> y(n);
    if (IsZero(z.A)) {
      // y = e + c t + B w, |w_j| <= umax_j t, 0 <= t <= horizon.
      const int t = lp.AddColumn(0, o.horizon, 0);
      std::vector<int> w(z.B.cols(), -1);
      for (int j = 0; j < z.B.cols(); ++j) {
        if (z.B.col(j).cwiseAbs().maxCoeff() == 0.0) continue;
        w[j] = lp.AddColumn(-kInf, kInf, 0);
        const int a = lp.AddColumn(0, kInf, 1.0 / (umax[j] * o.horizon));  // |w_j|: the motion, minimised
        lp.AddRow({{w[j], 1}, {t, -umax[j]}}, -kInf, 0);
        lp.AddRow({{w[j], -1}, {t, -umax[j]}}, -kInf, 0);
        lp.AddRow({{a, 1}, {w[j], -1}}, 0, kInf);
        lp.AddRow({{a, 1}, {w[j], 1}}, 0, kInf);
      }
      for (int d = 0; d < n; ++d) {
        y[d] = lp.AddColumn(z.invariant.lo[d], z.invariant.hi[d], 0);
        std::vector<std::pair<int, double>> terms = {{y[d], 1.0}, {t, -z.c[d]}};
        for (int j = 0; j < z.B.cols(); ++j)
          if (w[j] >= 0) terms.emplace_back(w[j], -z.B(d, j));
        for (const auto& [c, v] : e[d].terms) terms.emplace_back(c, -v);
        lp.AddRow(terms, e[d].constant, e[d].constant);
      }
    } else {
      // Transcription: x_0 = e, x_{k+1} = Phi x_k + Gamma u_k + gamma, invariant at knots.
      const int knots = std::max(1, o.knots);
      Matrix phi, gamma;
      Vector drift;
      Discretise(z, o.horizon / knots, phi, gamma, drift);
      std::vector<int> x(n);
      for (int d = 0; d < n; ++d) {
        x[d] = lp.AddColumn(z.invariant.lo[d], z.invariant.hi[d], 0);
        std::vector<std::pair<int, double>> terms = {{x[d], 1.0}};
        for (const auto& [c, v] : e[d].terms) terms.emplace_back(c, -v);
        lp.AddRow(terms, e[d].constant, e[d].constant);
      }
      for (int k = 0; k < knots; ++k) {
        std::vector<int> u(z.B.cols());
        for (int j = 0; j < z.B.cols(); ++j) {
          u[j] = lp.AddColumn(-umax[j], umax[j], 0);
          // |u_j|: the effort, minimised, so that a plan moves no faster than it must.
          const int a = lp.AddColumn(0, kInf, 1.0 / (umax[j] * knots));
          lp.AddRow({{a, 1}, {u[j], -1}}, 0, kInf);
          lp.AddRow({{a, 1}, {u[j], 1}}, 0, kInf);
        }
        std::vector<int> next(n);
        for (int d = 0; d < n; ++d) {
          next[d] = lp.AddColumn(z.invariant.lo[d], z.invariant.hi[d], 0);
          std::vector<std::pair<int, double>> terms = {{next[d], 1.0}};
          for (int q = 0; q < n; ++q) terms.emplace_back(x[q], -phi(d, q));
          for (int j = 0; j < z.B.cols(); ++j) terms.emplace_back(u[j], -gamma(d, j));
          lp.AddRow(terms, drift[d], drift[d]);
        }
        for (const auto& c : z.invariant_constraints) AddSlab(lp, c.a, ColumnsState(next), c.lo, c.hi, none);
        x = next;
      }
      y = x;
    }
    b.ends.push_back(y);
    const AffineState ys = ColumnsState(y);
    if (!IsZero(z.A)) {
      // Prefer ends where the location's drift A y + c is small (near a rest point):
      // a subgoal a closed loop can settle on, not one it must sweep through.
      for (int d = 0; d < n; ++d) {
        if (z.A.row(d).cwiseAbs().maxCoeff() == 0.0) continue;
        const int a = lp.AddColumn(0, kInf, o.drift_weight);
        std::vector<std::pair<int, double>> up = {{a, 1}}, down = {{a, 1}};
        for (int k = 0; k < n; ++k) {
          up.emplace_back(y[k], -z.A(d, k));
          down.emplace_back(y[k], z.A(d, k));
        }
        lp.AddRow(up, z.c[d], kInf);     // a >= (A y + c)_d
        lp.AddRow(down, -z.c[d], kInf);  // a >= -(A y + c)_d
      }
    }
    const Vector* pin = i == 0 && first_end ? &*first_end : i + 1 == steps.size() && last_end ? &*last_end : nullptr;
    const bool fixed = pin != nullptr;
    if (fixed)
      for (int d = 0; d < n; ++d) lp.SetBounds(y[d], (*pin)[d], (*pin)[d]);
    const MarginSpec& m = fixed ? none : margin;
    auto keep = [&](int column) {
      if (column >= 0) b.margins.back().push_back(column);
    };
    for (const auto& c : z.invariant_constraints) AddSlab(lp, c.a, ys, c.lo, c.hi, none);
    if (step.transition < 0) {
      const sim::Box& f = ha.task.final_set;
      for (int d = 0; d < n; ++d) keep(AddSlab(lp, Vector::Unit(n, d), ys, f.lo[d], f.hi[d], m));
      break;
    }
    const sim::Transition& t = ha.transitions[step.transition];
    for (const auto& c : t.guard_constraints) keep(AddSlab(lp, c.a, ys, c.lo, c.hi, m));
    // The next location must hold after the reset: its box, and its constraints with a margin.
    const AffineState next = ResetOf(t.reset, y);
    const sim::Location& to = ha.locations[t.to];
    for (int d = 0; d < n; ++d) AddSlab(lp, Vector::Unit(n, d), next, to.invariant.lo[d], to.invariant.hi[d], none);
    for (std::size_t k = 0; k < to.invariant_constraints.size(); ++k) {
      const auto& c = to.invariant_constraints[k];
      double keep_out = 0;
      if (static_cast<std::size_t>(t.to) < o.invariant_deviation.size() && k < o.invariant_deviation[t.to].size())
        keep_out = o.deviation_factor * o.invariant_deviation[t.to][k];
      if (fixed && keep_out > 0) {
        // A fixed end (an Eq. 9 candidate, a window's last) still keeps the measured
        // margin, as a hard bound: no margin is maximised for it, and it is not reported.
        AddSlab(lp, c.a, next, c.lo, c.hi, MarginSpec{true, 0.0, std::max(1e-12, o.margin_cap), 0.0}, keep_out);
      } else {
        keep(AddSlab(lp, c.a, next, c.lo, c.hi, m, keep_out));
      }
    }
    e = next;
  }
  return b;
}

std::string Describe(const sim::HybridAutomaton& ha, const SequenceStep& step) {
  if (step.transition < 0) return "the final set (from " + ha.locations[step.location].name + ")";
  return "the guard of " + ha.TransitionLabel(step.transition) + " (" + ha.locations[step.location].name + " -> " +
         ha.locations[ha.transitions[step.transition].to].name + ")";
}

}  // namespace

SequenceLpResult PlanSequenceLp(const sim::HybridAutomaton& ha, const std::vector<SequenceStep>& steps,
                                const Vector& entry, const SequenceLpOptions& options,
                                const std::optional<Vector>& first_end, const std::optional<Vector>& last_end,
                                PrefixVerdicts* prefixes) {
  const int n = ha.StateDimension();
  if (entry.size() != n) throw std::invalid_argument("sequence LP: entry has the wrong dimension");
  if (first_end && first_end->size() != n) throw std::invalid_argument("sequence LP: first_end has the wrong dimension");
  if (last_end && last_end->size() != n) throw std::invalid_argument("sequence LP: last_end has the wrong dimension");
  if (first_end && last_end && steps.size() == 1)
    throw std::invalid_argument("sequence LP: first_end and last_end of a single step");
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const auto& s = steps[i];
    if (s.location < 0 || s.location >= static_cast<int>(ha.locations.size()))
      throw std::invalid_argument("sequence LP: step " + std::to_string(i) + " has no valid location");
    if (s.transition >= static_cast<int>(ha.transitions.size()) ||
        (s.transition >= 0 && ha.transitions[s.transition].from != s.location))
      throw std::invalid_argument("sequence LP: step " + std::to_string(i) + "'s transition does not leave its location");
    if (s.transition < 0 && i + 1 != steps.size())
      throw std::invalid_argument("sequence LP: only the last step may end in the final set");
  }
  if (options.stop && options.stop->load()) throw sim::Stopped();
  SequenceLpResult result;
  if (steps.empty()) return result;
  std::string failure;
  PrefixVerdicts* const known = first_end || last_end ? nullptr : prefixes;
  // A prefix known to have no plan: neither has the whole (its LP holds every
  // constraint of the prefix's), so only the search below, answered from `known`.
  int known_blocked = 0;  // the length of the shortest prefix known to have no plan (0: none)
  if (known && !known->feasible.empty()) {
    std::vector<std::pair<int, int>> key;
    for (std::size_t k = 0; k < steps.size() && !known_blocked; ++k) {
      key.emplace_back(steps[k].location, steps[k].transition);
      const auto it = known->feasible.find(key);
      if (it != known->feasible.end() && !it->second) known_blocked = static_cast<int>(k) + 1;
    }
  }
  const bool blocked = known_blocked > 0;
  if (!blocked) {
    const Built built = Build(ha, steps, entry, options, first_end, last_end);
    std::vector<double> x;
    if (built.lp.Solve(x, &failure)) {
      result.feasible = true;
      result.margin = INFINITY;
      for (std::size_t i = 0; i < built.ends.size(); ++i) {
        Vector y(n);
        for (int d = 0; d < n; ++d) y[d] = x[built.ends[i][d]];
        result.subgoals.push_back(y);
        double step_margin = INFINITY;
        for (int column : built.margins[i]) step_margin = std::min(step_margin, x[column]);
        result.step_margins.push_back(step_margin);
        result.margin = std::min(result.margin, step_margin);
      }
      if (!std::isfinite(result.margin)) result.margin = 0;
      // A plan of the whole is one of every prefix (whose LPs hold a subset of its
      // constraints, with no margin demanded).
      if (known) {
        std::vector<std::pair<int, int>> key;
        for (const auto& step : steps) {
          key.emplace_back(step.location, step.transition);
          known->feasible.emplace(key, true);
        }
      }
      return result;
    }
  }
  if (!failure.empty()) {
    result.solver_failed = true;
    result.blocking_step = 0;
    result.reason = failure;
    return result;
  }
  // Which step blocks: the shortest prefix without a plan (margins not demanded).
  // Having a plan is monotone in the prefix (a longer prefix's LP holds every
  // constraint of a shorter one's), so it is found by bisection, after testing the
  // prefix short of the last step (the usual block is the last step). Where no margin
  // is demanded, the whole route's relaxed LP is the LP just solved: its verdict
  // stands without a second solve; where a known prefix blocked, so does the whole.
  SequenceLpOptions relaxed = options;
  relaxed.min_margin = 0;
  const int length = static_cast<int>(steps.size());
  std::vector<std::pair<int, int>> whole_key;
  for (const auto& step : steps) whole_key.emplace_back(step.location, step.transition);
  const auto key_of = [&](int k) { return std::vector<std::pair<int, int>>(whole_key.begin(), whole_key.begin() + k); };
  // Whether the first k steps have a plan; nullopt where the solver failed (that proves nothing).
  const auto prefix_has_plan = [&](int k) -> std::optional<bool> {
    const auto key = key_of(k);
    if (known) {
      const auto it = known->feasible.find(key);
      if (it != known->feasible.end()) return it->second;
    }
    bool feasible = false;  // k == length without a margin demanded: the LP above, proven infeasible
    if (k < length || options.min_margin != 0) {
      std::vector<SequenceStep> prefix(steps.begin(), steps.begin() + k);
      // A prefix ends in a guard, not the final set: its last step's transition stays.
      // A prefix short of the last step leaves last_end out: the step it pins is not in it.
      const Built b = Build(ha, prefix, entry, relaxed, first_end, k == length ? last_end : std::nullopt);
      std::vector<double> ignored;
      feasible = b.lp.Solve(ignored, &failure);
      if (!failure.empty()) return std::nullopt;
    }
    if (known) known->feasible.emplace(key, feasible);
    return feasible;
  };
  // The first lo steps have a plan (0: trivially), the first hi have none.
  int lo = 0, hi = blocked ? known_blocked : length;
  std::optional<bool> plan;
  auto test = [&](int k) {
    plan = prefix_has_plan(k);
    if (plan) (*plan ? lo : hi) = k;
    return plan.has_value();
  };
  const auto solver_failed_at = [&](int k) {
    result.blocking_step = k - 1;
    result.solver_failed = true;
    result.reason = failure;
    return result;
  };
  if (!blocked) {
    if (!test(length)) return solver_failed_at(length);
    if (*plan) {
      result.blocking_step = length - 1;
      result.reason = "no plan keeps the margin of " + std::to_string(options.min_margin);
      return result;
    }
    if (length > 1 && !test(length - 1)) return solver_failed_at(length - 1);
  }
  while (hi - lo > 1) {
    const int mid = lo + (hi - lo) / 2;
    if (!test(mid)) return solver_failed_at(mid);
  }
  result.blocking_step = hi - 1;
  result.reason = "no plan of the model reaches " + Describe(ha, steps[hi - 1]);
  return result;
}

std::optional<Vector> PointIn(const sim::Polytope& set) {
  const int n = set.box.Dimension();
  Lp lp;
  for (int d = 0; d < n; ++d) lp.AddColumn(set.box.lo[d], set.box.hi[d], 0.0);
  for (const auto& c : set.constraints) {
    std::vector<std::pair<int, double>> terms;
    for (int d = 0; d < n; ++d) terms.push_back({d, c.a[d]});
    lp.AddRow(terms, c.lo, c.hi);
  }
  std::vector<double> x;
  if (!lp.Solve(x)) return std::nullopt;
  Vector point = Eigen::Map<const Vector>(x.data(), n);
  if (!set.Contains(point, 1e-6)) return std::nullopt;  // within the solver's tolerances
  return point;
}

}  // namespace anticipate::learning
