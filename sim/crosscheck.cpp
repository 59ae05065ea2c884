#include "sim/crosscheck.h"

#include <algorithm>
#include <cmath>

namespace anticipate::sim {

std::vector<LocationDivergence> Crosscheck(const HybridAutomaton& ha, Plant& a, Plant& b, std::uint64_t seed,
                                           const CrosscheckOptions& options) {
  Rng rng(seed);
  std::vector<LocationDivergence> out;
  const Vector limits = ha.InputLimits();
  for (int z = 0; z < static_cast<int>(ha.locations.size()); ++z) {
    const Polytope invariant = ha.locations[z].InvariantSet();
    // Stop 2% of the box short of its faces: there the joint limits of the physics act
    // a step before the model leaves its invariant.
    Polytope margin = invariant;
    margin.box.lo += 0.02 * (invariant.box.hi - invariant.box.lo);
    margin.box.hi -= 0.02 * (invariant.box.hi - invariant.box.lo);
    // Start well inside: sample the invariant shrunk towards its centre.
    Polytope inner = invariant;
    const Vector centre = invariant.box.Center();
    inner.box.lo = centre + 0.6 * (invariant.box.lo - centre);
    inner.box.hi = centre + 0.6 * (invariant.box.hi - centre);
    // And every invariant constraint to 60% of its slab over that box: a start at the
    // face of a thin slab (the grasp tolerance) would leave it within a step.
    for (auto& c : inner.constraints) {
      double lo = 0, hi = 0;  // the range of a x over the inner box
      for (int d = 0; d < c.a.size(); ++d) {
        lo += std::min(c.a[d] * inner.box.lo[d], c.a[d] * inner.box.hi[d]);
        hi += std::max(c.a[d] * inner.box.lo[d], c.a[d] * inner.box.hi[d]);
      }
      lo = std::max(lo, c.lo);
      hi = std::min(hi, c.hi);
      if (lo >= hi) continue;
      const double mid = 0.5 * (lo + hi);
      c.lo = mid + 0.6 * (lo - mid);
      c.hi = mid + 0.6 * (hi - mid);
    }
    const auto samples = SampleUniform(inner, 1, rng);
    if (samples.empty()) continue;
    const Vector x0 = samples[0];
    a.SetState(z, x0);
    b.SetState(z, x0);
    LocationDivergence d;
    d.location = z;
    Vector u = Vector::Zero(ha.InputDimension());
    const long steps = std::lround(options.seconds / options.time_step);
    const long hold = std::max(1L, std::lround(options.hold / options.time_step));
    for (long k = 0; k < steps; ++k) {
      if (k % hold == 0)
        for (int i = 0; i < u.size(); ++i)
          u[i] = std::uniform_real_distribution<double>(-options.input_fraction, options.input_fraction)(rng) * limits[i];
      a.Step(u, options.time_step);
      b.Step(u, options.time_step);
      const Vector xa = a.State(), xb = b.State();
      if (!margin.Contains(xa, 1e-9) || !margin.Contains(xb, 1e-9)) break;
      d.seconds += options.time_step;
      for (int i = 0; i < xa.size(); ++i) {
        const double gap = std::abs(xa[i] - xb[i]);
        if (gap > d.max_divergence) {
          d.max_divergence = gap;
          d.worst_variable = i;
        }
      }
    }
    out.push_back(d);
  }
  return out;
}

}  // namespace anticipate::sim
