#pragma once
// CHOLMOD views of Eigen matrices, without a copy, for the CHOLMOD and SPQR calls of
// core/solve/sparse_cholesky.cpp and core/offset/poisson_offset.cpp (spec §3.4 solves).
// The views borrow the Eigen storage: keep the matrix alive and unchanged while in use.
#include <cstdint>

#include <cholmod.h>
#include <Eigen/Core>

#include "core/solve/sparse_cholesky.h"

namespace shellmaps {

// A compressed column-major matrix; stype 0: all entries stored, 1: upper, -1: lower triangle.
inline cholmod_sparse cholmod_sparse_view(const SparseMatrixL& A, int stype) {
  cholmod_sparse s{};
  s.nrow = static_cast<size_t>(A.rows());
  s.ncol = static_cast<size_t>(A.cols());
  s.nzmax = static_cast<size_t>(A.nonZeros());
  s.p = const_cast<std::int64_t*>(A.outerIndexPtr());
  s.i = const_cast<std::int64_t*>(A.innerIndexPtr());
  s.x = const_cast<double*>(A.valuePtr());
  s.stype = stype;
  s.itype = CHOLMOD_LONG;
  s.xtype = CHOLMOD_REAL;
  s.dtype = CHOLMOD_DOUBLE;
  s.sorted = 1;
  s.packed = 1;
  return s;
}

inline cholmod_dense cholmod_dense_view(const Eigen::MatrixXd& B) {
  cholmod_dense d{};
  d.nrow = static_cast<size_t>(B.rows());
  d.ncol = static_cast<size_t>(B.cols());
  d.nzmax = d.nrow * d.ncol;
  d.d = d.nrow;
  d.x = const_cast<double*>(B.data());
  d.xtype = CHOLMOD_REAL;
  d.dtype = CHOLMOD_DOUBLE;
  return d;
}

}  // namespace shellmaps
