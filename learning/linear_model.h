#pragma once
// What a location's linear model xdot = A x + B u + c says before any learning:
// which directions the inputs (and the drift) can move, and the value of the
// discounted LQR problem for the paper's quadratic reward.
#include <vector>

#include "sim/hybrid_automaton.h"

namespace anticipate::learning {

using sim::Matrix;
using sim::Vector;

// Orthonormal basis (n x k) of span[B, AB, ..., A^{n-1}B, c, Ac, ...]: the directions
// in which a trajectory of the location can leave its entry state.
Matrix ReachableBasis(const sim::Location& location);

// a.x is constant along every trajectory of the location: a orthogonal to
// `reachable_basis` (ReachableBasis of the location).
bool HeldConstant(const Matrix& reachable_basis, const Vector& a);

// Coordinates d with a non-zero row in that span (they can change in the location).
std::vector<int> MovableCoordinates(const sim::Location& location);

// u_ff: the input that best cancels the drift A x + c at x (least squares), kept
// strictly inside 0.99 of each bound in `limits` (input units). A x + B u_ff + c is
// then the motion of x the inputs cannot stop: zero for a state the location can hold.
Vector HoldingInput(const sim::Location& location, const Vector& x, const Vector& limits);

// The location's rate time, s: over the coordinates the inputs accelerate directly
// and that drive another coordinate (a velocity under a force: B's row non-zero, an
// off-diagonal entry in A's column), the least time the inputs at their bounds
// `limits` take to sweep that coordinate across its invariant range; 0 where there is
// none (every input moves the state directly, as in a first-order arm).
double RateTime(const sim::Location& location, const Vector& limits);

// td.input_hold: what an input held for h seconds does to the state, per second,
// (1/h) int_0^h e^{As} ds B (n x m), with h = hold x RateTime. Where A B = 0 (or h = 0)
// it is B exactly, so Eq. 7 read through it is Eq. 7 as written.
Matrix HeldInputMap(const sim::Location& location, const Vector& limits, double hold);

// The location's flow under a zero-order hold over dt (s): x+ = phi x + gamma u + drift,
// from the exponential of [A B c; 0 0 0] dt.
void Discretise(const sim::Location& location, double dt, Matrix& phi, Matrix& gamma, Vector& drift);

// P of the discounted LQR: maximise -int e^{-t/tau} (x'Qx + u'Ru) dt subject to
// xdot = A x + B u, so V(x) = -x'Px. Solved by integrating the Riccati equation of
// (A - I/(2 tau), B) to its steady state; uncontrollable modes get their discounted
// cost (tau for a constant error when A = 0).
Matrix DiscountedLqr(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R, double tau);

}  // namespace anticipate::learning
