#include "learning/linear_model.h"

#include <algorithm>
#include <cmath>

#include <unsupported/Eigen/MatrixFunctions>

namespace anticipate::learning {

Matrix ReachableBasis(const sim::Location& z) {
  const int n = static_cast<int>(z.A.rows());
  Matrix generators(n, 0);
  Matrix block(n, z.B.cols() + 1);
  block << z.B, z.c;
  for (int k = 0; k < n; ++k) {
    generators.conservativeResize(n, generators.cols() + block.cols());
    generators.rightCols(block.cols()) = block;
    block = z.A * block;
  }
  Eigen::JacobiSVD<Matrix> svd(generators, Eigen::ComputeThinU);
  const double tol = 1e-10 * std::max(1.0, svd.singularValues().size() ? svd.singularValues()[0] : 0.0);
  int rank = 0;
  for (int i = 0; i < svd.singularValues().size(); ++i) rank += svd.singularValues()[i] > tol;
  Matrix basis = svd.matrixU().leftCols(rank);
  // Tidy the signs/rounding of axis-aligned bases (exact zeros read better in output).
  for (int i = 0; i < basis.size(); ++i)
    if (std::abs(basis.data()[i]) < 1e-14) basis.data()[i] = 0.0;
  return basis;
}

bool HeldConstant(const Matrix& reachable_basis, const Vector& a) {
  return (reachable_basis.transpose() * a).norm() <= 1e-9 * (1.0 + a.norm());
}

std::vector<int> MovableCoordinates(const sim::Location& z) {
  const Matrix basis = ReachableBasis(z);
  std::vector<int> dims;
  for (int d = 0; d < basis.rows(); ++d)
    if (basis.cols() > 0 && basis.row(d).norm() > 1e-9) dims.push_back(d);
  return dims;
}

Vector HoldingInput(const sim::Location& z, const Vector& x, const Vector& limits) {
  const int m = static_cast<int>(z.B.cols());
  if (m == 0) return Vector::Zero(0);
  Vector u = z.B.completeOrthogonalDecomposition().solve(-(z.A * x + z.c));
  for (int i = 0; i < m; ++i) u[i] = std::clamp(u[i], -0.99 * limits[i], 0.99 * limits[i]);
  return u;
}

double RateTime(const sim::Location& z, const Vector& limits) {
  double least = INFINITY;
  for (int k = 0; k < z.A.cols(); ++k) {
    double drive = 0;  // |d x_k / dt| the inputs give at their bounds
    for (int i = 0; i < z.B.cols(); ++i) drive += std::abs(z.B(k, i)) * limits[i];
    bool rate = false;
    for (int j = 0; j < z.A.rows(); ++j) rate = rate || (j != k && z.A(j, k) != 0);
    const double t = (z.invariant.hi[k] - z.invariant.lo[k]) / drive;
    // A coordinate without a finite, positive sweep time (unbounded, of no width, or
    // not driven) sets no time scale.
    if (rate && std::isfinite(t) && t > 0) least = std::min(least, t);
  }
  return std::isfinite(least) ? least : 0.0;
}

Matrix HeldInputMap(const sim::Location& z, const Vector& limits, double hold) {
  const double h = hold * RateTime(z, limits);
  if (!(h > 0)) return z.B;
  const int n = static_cast<int>(z.A.rows());
  // A nilpotent A (a chain of integrators, every double integrator here): the series
  // sum_j (A h)^j B / (j + 1)! ends after n terms, exactly, and is B itself where
  // A B = 0 (its products are exact zeros).
  Matrix power = z.A;
  for (int k = 1; k < n; ++k) power = power * z.A;
  if (n == 0 || power.cwiseAbs().maxCoeff() == 0.0) {
    Matrix sum = z.B, term = z.B;
    for (int j = 1; j < n; ++j) {
      term = (h / (j + 1)) * (z.A * term);
      sum += term;
    }
    return sum;
  }
  // Otherwise the zero-order hold's input matrix, int_0^h e^{As} ds B, from the
  // exponential (stable where the series cancels: a stiff lag, a damped velocity).
  Matrix phi, gamma;
  Vector drift;
  Discretise(z, h, phi, gamma, drift);
  return gamma / h;
}

void Discretise(const sim::Location& z, double dt, Matrix& phi, Matrix& gamma, Vector& drift) {
  const int n = static_cast<int>(z.A.rows()), m = static_cast<int>(z.B.cols());
  Matrix aug = Matrix::Zero(n + m + 1, n + m + 1);
  aug.topLeftCorner(n, n) = z.A;
  aug.block(0, n, n, m) = z.B;
  aug.block(0, n + m, n, 1) = z.c;
  const Matrix e = (aug * dt).exp();
  phi = e.topLeftCorner(n, n);
  gamma = e.block(0, n, n, m);
  drift = e.block(0, n + m, n, 1);
}

namespace {

// Solves Ac' P + P Ac + M = 0 by the Kronecker form (n is small here).
Matrix Lyapunov(const Matrix& Ac, const Matrix& M) {
  const int n = static_cast<int>(Ac.rows());
  const Matrix I = Matrix::Identity(n, n);
  Matrix K(n * n, n * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      K.block(i * n, j * n, n, n) = Ac(j, i) * I;
      if (i == j) K.block(i * n, j * n, n, n) += Ac.transpose();
    }
  const Vector p = K.fullPivLu().solve(-Eigen::Map<const Vector>(M.data(), n * n));
  Matrix P = Eigen::Map<const Matrix>(p.data(), n, n);
  return 0.5 * (P + P.transpose());
}

}  // namespace

Matrix DiscountedLqr(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R, double tau) {
  const int n = static_cast<int>(A.rows());
  const Matrix Ad = A - Matrix::Identity(n, n) / (2.0 * tau);
  const Matrix Rinv = R.inverse();
  // Newton-Kleinman from K = 0, which stabilises when Ad is stable (A = 0, or
  // nilpotent as in the double integrator); a few Lyapunov solves.
  if ((Ad.eigenvalues().real().array() < 0).all()) {
    Matrix K = Matrix::Zero(B.cols(), n);
    Matrix P;
    for (int it = 0; it < 60; ++it) {
      const Matrix Ac = Ad - B * K;
      const Matrix next = Lyapunov(Ac, Q + K.transpose() * R * K);
      const bool done = it > 0 && (next - P).norm() <= 1e-13 * (1.0 + next.norm());
      P = next;
      K = Rinv * B.transpose() * P;
      if (done) break;
    }
    return P;
  }
  // Otherwise integrate the Riccati equation to its steady state.
  const Matrix S = B * Rinv * B.transpose();
  auto rate = [&](const Matrix& P) { return Matrix(Ad.transpose() * P + P * Ad - P * S * P + Q); };
  Matrix P = Matrix::Zero(n, n);
  for (int step = 0; step < 400000; ++step) {
    const double h = 0.1 / (1.0 + Ad.norm() + S.norm() * (1.0 + P.norm()));
    const Matrix k1 = rate(P);
    const Matrix k2 = rate(P + 0.5 * h * k1);
    const Matrix k3 = rate(P + 0.5 * h * k2);
    const Matrix k4 = rate(P + h * k3);
    const Matrix change = (h / 6.0) * (k1 + 2 * k2 + 2 * k3 + k4);
    P += change;
    P = 0.5 * (P + P.transpose());
    if (change.norm() < 1e-12 * (1.0 + P.norm()) * h) break;
  }
  return P;
}

}  // namespace anticipate::learning
