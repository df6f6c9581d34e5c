// Dense LU with partial pivoting on a row-major n x n matrix, in place: the
// planar kernel's solve of its implicit system (n <= kMaxDofs, a handful of
// microseconds' worth of flops at most). The same operations in the same
// order on every machine.
#pragma once

#include <cmath>
#include <utility>

namespace squama::kernel {

// A = P L U: L below the diagonal (unit diagonal implied), U above it and
// the reciprocals of its diagonal on it; pivot[k] is the row swapped with k
// at column k.
inline void lu_factor(double* A, int n, int* pivot) {
  for (int k = 0; k < n; ++k) {
    int p = k;
    double best = std::abs(A[k * n + k]);
    for (int i = k + 1; i < n; ++i) {
      const double v = std::abs(A[i * n + k]);
      if (v > best) {
        best = v;
        p = i;
      }
    }
    pivot[k] = p;
    if (p != k)
      for (int j = 0; j < n; ++j) std::swap(A[k * n + j], A[p * n + j]);
    // Singular (d = 0): inv = inf, and the solve's non-finite values are
    // caught as divergence.
    const double inv = 1.0 / A[k * n + k];
    A[k * n + k] = inv;
    for (int i = k + 1; i < n; ++i) {
      double* row = A + i * n;
      const double l = row[k] * inv;
      row[k] = l;
      if (l == 0.0) continue;
      const double* top = A + k * n;
      for (int j = k + 1; j < n; ++j) row[j] -= l * top[j];
    }
  }
}

// Solves A x = b with the factors of lu_factor; b is overwritten by x.
inline void lu_solve(const double* LU, int n, const int* pivot, double* b) {
  for (int k = 0; k < n; ++k)
    if (pivot[k] != k) std::swap(b[k], b[pivot[k]]);
  for (int i = 1; i < n; ++i) {
    double sum = b[i];
    for (int j = 0; j < i; ++j) sum -= LU[i * n + j] * b[j];
    b[i] = sum;
  }
  for (int i = n - 1; i >= 0; --i) {
    double sum = b[i];
    for (int j = i + 1; j < n; ++j) sum -= LU[i * n + j] * b[j];
    b[i] = sum * LU[i * n + i];
  }
}

}  // namespace squama::kernel
