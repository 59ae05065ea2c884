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

// P of the discounted LQR: maximise -int e^{-t/tau} (x'Qx + u'Ru) dt subject to
// xdot = A x + B u, so V(x) = -x'Px. Solved by integrating the Riccati equation of
// (A - I/(2 tau), B) to its steady state; uncontrollable modes get their discounted
// cost (tau for a constant error when A = 0).
Matrix DiscountedLqr(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R, double tau);

}  // namespace anticipate::learning
