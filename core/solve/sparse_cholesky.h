#pragma once
// A reusable sparse Cholesky factorization over CHOLMOD (supernodal, 64-bit indices):
// analyze a pattern once, factorize numerically as often as its values change, solve for
// several right-hand sides. Used by the Poisson offset (spec §3.4) and by the validity
// engine's re-solves. Errors are Status values; nothing aborts or prints.
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "core/base/status.h"

namespace shellmaps {

using SparseMatrixL = Eigen::SparseMatrix<double, Eigen::ColMajor, std::int64_t>;

class SparseCholesky {
 public:
  // Which triangle of the symmetric matrix CHOLMOD reads: Upper suits matrices stored
  // with both triangles or with the upper one only; Lower, the lower one only.
  enum class Triangle { Upper, Lower };

  // Fill-reducing ordering of analyze(): Auto is CHOLMOD's default (AMD, and METIS too
  // when AMD's fill is high; keeps the better); the others run just one method.
  enum class Ordering { Auto, AMD, METIS, NestedDissection };

  SparseCholesky();
  ~SparseCholesky();
  SparseCholesky(const SparseCholesky&) = delete;
  SparseCholesky& operator=(const SparseCholesky&) = delete;
  SparseCholesky(SparseCholesky&&) noexcept;
  SparseCholesky& operator=(SparseCholesky&&) noexcept;

  // Symbolic analysis (fill-reducing ordering, supernodal structure) of the square,
  // compressed matrix A. Discards any previous factor. Fails (InvalidArgument) when A is
  // not square or not compressed, (NumericalFailure) when CHOLMOD fails (out of memory).
  Status analyze(const SparseMatrixL& A, Triangle tri = Triangle::Upper);
  // The same with a given fill-reducing permutation (perm[p] = the column eliminated p-th,
  // a permutation of 0..rows-1); fails (InvalidArgument) when perm is not one.
  Status analyze(const SparseMatrixL& A, Triangle tri, const std::vector<std::int64_t>& perm);
  // Numeric factorization A = L L^T of a matrix with the pattern given to analyze().
  // Fails (NumericalFailure, naming the column in `vertex`) when A is not positive definite.
  Status factorize(const SparseMatrixL& A, Triangle tri = Triangle::Upper);
  // analyze() then factorize().
  Status compute(const SparseMatrixL& A, Triangle tri = Triangle::Upper);
  // Int-indexed overloads (indices are widened into a copy).
  Status analyze(const Eigen::SparseMatrix<double>& A, Triangle tri = Triangle::Upper);
  Status factorize(const Eigen::SparseMatrix<double>& A, Triangle tri = Triangle::Upper);
  Status compute(const Eigen::SparseMatrix<double>& A, Triangle tri = Triangle::Upper);

  // X = A^-1 B for B of rows() rows and any number of columns. Fails (InvalidArgument)
  // before factorize() or on a size mismatch, (NumericalFailure) if CHOLMOD fails.
  Status solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) const;

  // Applies to the next analyze(). Default: Ordering::METIS (on the k-layer Poisson systems
  // its factor is ~1.5x sparser than AMD's and analyze + factorize the fastest overall).
  void set_ordering(Ordering o);
  Ordering ordering() const { return ordering_; }

  // Supernodal amalgamation of the next analyze(): when CHOLMOD merges two adjacent supernodes,
  // storing the zeros between them. Default is CHOLMOD's rule: merged when the result has at most
  // 4 columns, or at most 16 with under 80% zeros, or at most 48 with under 10%, or any size under
  // 5%. Wide doubles the column counts (8, 32, 96) at the same shares of zeros: larger dense
  // blocks for BLAS. On the barrier's Newton systems (3 x 3 blocks, which use it) it factors
  // 8-16% faster for 8-13% more stored entries (bench/bench_cholesky).
  enum class Amalgamation { Default, Wide };
  void set_amalgamation(Amalgamation a) { amalgamation_ = a; }
  Amalgamation amalgamation() const { return amalgamation_; }

  // A METIS nested-dissection ordering of the symmetric matrix A (perm as above), without
  // a factorization: callers expand it over a block structure (the k layers of a shell).
  static Status metis_ordering(const SparseMatrixL& A, Triangle tri, std::vector<std::int64_t>& perm);

  Eigen::Index rows() const { return rows_; }
  bool analyzed() const;
  bool factorized() const { return factorized_; }
  // Nonzeros of the factor L (after factorize), for reports.
  double factor_nonzeros() const;
  // Entries the supernodal factor stores (its nonzeros and the zeros of its supernodes), after
  // analyze(); 0 before.
  double factor_stored_entries() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Eigen::Index rows_ = 0;
  bool factorized_ = false;
  Ordering ordering_ = Ordering::METIS;
  Amalgamation amalgamation_ = Amalgamation::Default;
};

}  // namespace shellmaps
