// Tests of core/solve/sparse_cholesky.h: solves against a dense reference, refactorization with
// new values of the same pattern, several right-hand sides, errors as Status.
#include "core/solve/sparse_cholesky.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include <Eigen/Dense>

namespace shellmaps {
namespace {

// A 2D grid Laplacian plus `shift` on the diagonal (SPD for shift > 0), both triangles.
SparseMatrixL grid_matrix(int m, double shift, bool upper_only = false) {
  std::vector<Eigen::Triplet<double, std::int64_t>> t;
  auto id = [m](int i, int j) { return static_cast<std::int64_t>(i) * m + j; };
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      double d = shift;
      for (auto [di, dj] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
        const int a = i + di, b = j + dj;
        if (a < 0 || b < 0 || a >= m || b >= m) continue;
        d += 1.0;
        if (!upper_only || id(a, b) > id(i, j)) t.emplace_back(id(i, j), id(a, b), -1.0);
      }
      t.emplace_back(id(i, j), id(i, j), d);
    }
  SparseMatrixL A(m * m, m * m);
  A.setFromTriplets(t.begin(), t.end());
  // setFromTriplets with upper_only put entries at (row < col) -> (i,j),(a,b) with col > row: upper.
  return A;
}

TEST(SparseCholesky, SolvesSeveralRightHandSidesLikeADenseSolver) {
  const SparseMatrixL A = grid_matrix(9, 0.1);
  SparseCholesky chol;
  ASSERT_TRUE(chol.compute(A).ok());
  EXPECT_TRUE(chol.factorized());
  EXPECT_GT(chol.factor_nonzeros(), 0);
  const Eigen::MatrixXd B = Eigen::MatrixXd::Random(A.rows(), 3);
  Eigen::MatrixXd X;
  ASSERT_TRUE(chol.solve(B, X).ok());
  const Eigen::MatrixXd Xd = Eigen::MatrixXd(A).ldlt().solve(B);
  EXPECT_LT((X - Xd).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(SparseCholesky, UpperOnlyAndLowerOnlyStorageGiveTheSameSolution) {
  const SparseMatrixL full = grid_matrix(7, 0.5);
  const SparseMatrixL up = grid_matrix(7, 0.5, true);
  const SparseMatrixL lo = SparseMatrixL(up.transpose());
  const Eigen::MatrixXd B = Eigen::MatrixXd::Random(full.rows(), 2);
  Eigen::MatrixXd X1, X2, X3;
  SparseCholesky a, b, c;
  ASSERT_TRUE(a.compute(full).ok());
  ASSERT_TRUE(b.compute(up, SparseCholesky::Triangle::Upper).ok());
  ASSERT_TRUE(c.compute(lo, SparseCholesky::Triangle::Lower).ok());
  ASSERT_TRUE(a.solve(B, X1).ok());
  ASSERT_TRUE(b.solve(B, X2).ok());
  ASSERT_TRUE(c.solve(B, X3).ok());
  EXPECT_LT((X1 - X2).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((X1 - X3).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(SparseCholesky, RefactorizesNewValuesOfTheSamePattern) {
  const SparseMatrixL A = grid_matrix(8, 0.2);
  SparseCholesky chol;
  ASSERT_TRUE(chol.analyze(A).ok());
  EXPECT_FALSE(chol.factorized());
  ASSERT_TRUE(chol.factorize(A).ok());
  const Eigen::MatrixXd B = Eigen::MatrixXd::Random(A.rows(), 1);
  Eigen::MatrixXd X1, X2;
  ASSERT_TRUE(chol.solve(B, X1).ok());
  // Same pattern, values doubled: the solution halves.
  const SparseMatrixL A2 = 2.0 * A;
  ASSERT_TRUE(chol.factorize(A2).ok());
  ASSERT_TRUE(chol.solve(B, X2).ok());
  EXPECT_LT((X2 - 0.5 * X1).cwiseAbs().maxCoeff(), 1e-12);
  // Same pattern, another diagonal: check against dense.
  SparseMatrixL A3 = grid_matrix(8, 3.0);
  ASSERT_TRUE(chol.factorize(A3).ok());
  ASSERT_TRUE(chol.solve(B, X2).ok());
  EXPECT_LT((Eigen::MatrixXd(A3) * X2 - B).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(SparseCholesky, IntIndexedMatricesWork) {
  const Eigen::SparseMatrix<double> A = grid_matrix(5, 1.0).cast<double>();
  Eigen::SparseMatrix<double> Ai(A.rows(), A.cols());
  Ai = A;
  SparseCholesky chol;
  ASSERT_TRUE(chol.compute(Ai).ok());
  const Eigen::MatrixXd B = Eigen::MatrixXd::Ones(A.rows(), 1);
  Eigen::MatrixXd X;
  ASSERT_TRUE(chol.solve(B, X).ok());
  EXPECT_LT((Eigen::MatrixXd(A) * X - B).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(SparseCholesky, ErrorsAreStatusValues) {
  SparseCholesky chol;
  Eigen::MatrixXd X;
  EXPECT_EQ(chol.solve(Eigen::MatrixXd::Ones(3, 1), X).code, StatusCode::InvalidArgument);
  const SparseMatrixL A = grid_matrix(4, 1.0);
  EXPECT_EQ(chol.factorize(A).code, StatusCode::InvalidArgument);  // before analyze
  SparseMatrixL rect(3, 4);
  rect.insert(0, 0) = 1.0;
  rect.makeCompressed();
  EXPECT_EQ(chol.analyze(rect).code, StatusCode::InvalidArgument);
  // Indefinite: the grid Laplacian minus 1 on the diagonal.
  const SparseMatrixL bad = grid_matrix(4, -1.0);
  const Status s = chol.compute(bad);
  EXPECT_EQ(s.code, StatusCode::NumericalFailure);
  EXPECT_GE(s.vertex, 0);
  EXPECT_FALSE(chol.factorized());
  EXPECT_EQ(chol.solve(Eigen::MatrixXd::Ones(16, 1), X).code, StatusCode::InvalidArgument);
  // A good matrix after the failure works again; a wrong-size right-hand side is refused.
  ASSERT_TRUE(chol.compute(A).ok());
  EXPECT_EQ(chol.solve(Eigen::MatrixXd::Ones(5, 1), X).code, StatusCode::InvalidArgument);
  // A matrix of a different size than the analyzed one is refused by factorize.
  EXPECT_EQ(chol.factorize(grid_matrix(5, 1.0)).code, StatusCode::InvalidArgument);
}

TEST(SparseCholesky, GivenAndMetisOrderingsSolveTheSameSystem) {
  const SparseMatrixL A = grid_matrix(9, 0.3);
  const Eigen::MatrixXd B = Eigen::MatrixXd::Random(A.rows(), 3);
  std::vector<std::int64_t> perm;
  ASSERT_TRUE(SparseCholesky::metis_ordering(A, SparseCholesky::Triangle::Upper, perm).ok());
  std::vector<std::int64_t> sorted = perm;
  std::sort(sorted.begin(), sorted.end());
  for (size_t i = 0; i < sorted.size(); ++i) ASSERT_EQ(sorted[i], static_cast<std::int64_t>(i));
  std::vector<std::int64_t> reversed(A.rows());
  for (Eigen::Index i = 0; i < A.rows(); ++i) reversed[i] = A.rows() - 1 - i;
  Eigen::MatrixXd X0, X1, X2;
  SparseCholesky a, b, c;
  ASSERT_TRUE(a.compute(A).ok());
  ASSERT_TRUE(b.analyze(A, SparseCholesky::Triangle::Upper, perm).ok());
  ASSERT_TRUE(b.factorize(A).ok());
  ASSERT_TRUE(c.analyze(A, SparseCholesky::Triangle::Upper, reversed).ok());
  ASSERT_TRUE(c.factorize(A).ok());
  ASSERT_TRUE(a.solve(B, X0).ok() && b.solve(B, X1).ok() && c.solve(B, X2).ok());
  EXPECT_LT((X0 - X1).cwiseAbs().maxCoeff(), 1e-11);
  EXPECT_LT((X0 - X2).cwiseAbs().maxCoeff(), 1e-11);
  for (auto o : {SparseCholesky::Ordering::Auto, SparseCholesky::Ordering::AMD, SparseCholesky::Ordering::NestedDissection}) {
    SparseCholesky d;
    d.set_ordering(o);
    ASSERT_TRUE(d.compute(A).ok());
    ASSERT_TRUE(d.solve(B, X1).ok());
    EXPECT_LT((X0 - X1).cwiseAbs().maxCoeff(), 1e-11);
  }
  std::vector<std::int64_t> bad = reversed;
  bad[0] = bad[1];
  EXPECT_EQ(c.analyze(A, SparseCholesky::Triangle::Upper, bad).code, StatusCode::InvalidArgument);
  bad.pop_back();
  EXPECT_EQ(c.analyze(A, SparseCholesky::Triangle::Upper, bad).code, StatusCode::InvalidArgument);
}

TEST(SparseCholesky, WideAmalgamationStoresMoreEntriesAndSolvesTheSameSystem) {
  // A grid Laplacian with 3 x 3 blocks (every scalar coupling a dense block), as the barrier's
  // Newton systems are: Wide merges more columns into supernodes (more stored zeros, at least
  // the nonzeros of L) and gives the same solution; the setting survives a move.
  const SparseMatrixL S = grid_matrix(24, 0.2);
  std::vector<Eigen::Triplet<double, std::int64_t>> t;
  for (int k = 0; k < S.outerSize(); ++k)
    for (SparseMatrixL::InnerIterator it(S, k); it; ++it)
      for (int c = 0; c < 3; ++c)
        for (int d = 0; d < 3; ++d)
          t.emplace_back(3 * it.row() + c, 3 * it.col() + d, it.value() * (c == d ? 2.0 : 0.5));
  SparseMatrixL A(3 * S.rows(), 3 * S.cols());
  A.setFromTriplets(t.begin(), t.end());
  const Eigen::MatrixXd B = Eigen::MatrixXd::Random(A.rows(), 2);
  double stored[2] = {0, 0};
  Eigen::MatrixXd X[2];
  for (int w = 0; w < 2; ++w) {
    SparseCholesky chol;
    EXPECT_EQ(chol.factor_stored_entries(), 0.0);
    chol.set_amalgamation(w ? SparseCholesky::Amalgamation::Wide : SparseCholesky::Amalgamation::Default);
    SparseCholesky moved = std::move(chol);
    EXPECT_EQ(moved.amalgamation(), w ? SparseCholesky::Amalgamation::Wide : SparseCholesky::Amalgamation::Default);
    ASSERT_TRUE(moved.compute(A).ok());
    stored[w] = moved.factor_stored_entries();
    EXPECT_GE(stored[w], moved.factor_nonzeros());
    ASSERT_TRUE(moved.solve(B, X[w]).ok());
    EXPECT_LT((Eigen::MatrixXd(A * X[w]) - B).cwiseAbs().maxCoeff(), 1e-10);
  }
  EXPECT_GT(stored[1], stored[0]);
  EXPECT_LT((X[0] - X[1]).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(SparseCholesky, MovesKeepTheFactor) {
  const SparseMatrixL A = grid_matrix(4, 1.0);
  SparseCholesky a;
  ASSERT_TRUE(a.compute(A).ok());
  SparseCholesky b = std::move(a);
  Eigen::MatrixXd X;
  ASSERT_TRUE(b.solve(Eigen::MatrixXd::Ones(16, 1), X).ok());
  EXPECT_LT((Eigen::MatrixXd(A) * X - Eigen::MatrixXd::Ones(16, 1)).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace shellmaps
