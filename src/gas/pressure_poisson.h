// cohbench gas — the variable-coefficient pressure Poisson problem of the projection step.
//
// Model card
//   Name: discrete operator L_eps phi = D(eps_f G phi) on the periodic MAC grid (grid.h), with
//     G the face gradient (phi_c - phi_{c-e_a})/h_a and D the cell divergence
//     sum_a (F_{c+e_a} - F_c)/h_a, eps_f the gas volume fraction on the faces: the 7-point
//     variable-coefficient Laplacian that the projection of the gas continuity, Eq. (30) with
//     constant rho_g, requires [Kellogg2023, Eq. (30)]; [Chorin1968]; [Harlow1965].
//   Null space: on a fully periodic grid L_eps is symmetric negative semi-definite with the
//     constants as its null space, and L_eps phi = b is solvable only if sum_c b_c = 0 (the
//     discrete Gauss theorem). The solver removes the mean of b (its size is reported: it is
//     round-off for a consistent right-hand side), pins phi = 0 in cell 0 (deleting its row and
//     column makes -L_eps symmetric positive definite; the deleted equation then holds because
//     the others do and sum b = 0), and returns the zero-mean representative phi - mean(phi).
//   Solver: Eigen's ConjugateGradient on -L_eps with a Jacobi (diagonal) or an incomplete
//     Cholesky (IncompleteCholesky, AMD ordering) preconditioner; stop at relative residual
//     ||b' - A x|| / ||b'|| <= tolerance. The sparsity pattern is built once; update() refills the
//     values from eps_f and refactors the preconditioner.
//   Units: phi in the unit of b times m^2 divided by the unit of eps (-); the caller scales.
#pragma once
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <array>
#include <memory>
#include <vector>

#include "gas/grid.h"

namespace cohbench::gas {

enum class Preconditioner { Jacobi, IncompleteCholesky };
const char* to_string(Preconditioner p);
/// "jacobi" or "incomplete_cholesky"; throws InvalidParameter naming the value otherwise.
Preconditioner preconditioner_from_string(const std::string& s);

/// Result of one solve.
struct PoissonStats {
  int iterations = 0;            ///< CG iterations
  double relative_residual = 0;  ///< Eigen's estimate of ||b' - A x|| / ||b'||
  double removed_mean = 0;       ///< mean of b removed before the solve (unit of b)
  double rhs_scale = 0;          ///< max |b| (unit of b), to judge removed_mean against
};

class PressurePoisson {
 public:
  PressurePoisson(const PeriodicGrid& grid, Preconditioner pc, double tolerance, int max_iterations);
  ~PressurePoisson();
  PressurePoisson(const PressurePoisson&) = delete;
  PressurePoisson& operator=(const PressurePoisson&) = delete;

  /// Sets the face coefficients eps_f (one array per axis, grid.size() values, each in (0, 1])
  /// and refactors the preconditioner.
  void update(const std::array<std::vector<double>, 3>& eps_face);
  /// Solves L_eps phi = b. phi holds the initial guess on entry (any representative) and the
  /// zero-mean solution on exit. Throws NumericalFailure if CG does not reach the tolerance.
  /// [Kellogg2023, Eq. (30)]
  PoissonStats solve(const std::vector<double>& b, std::vector<double>& phi);
  /// y = L_eps x with the current coefficients (for tests and residual checks).
  void apply(const std::vector<double>& x, std::vector<double>& y) const;

  Preconditioner preconditioner() const { return pc_; }

 private:
  using SpMat = Eigen::SparseMatrix<double>;
  const PeriodicGrid& grid_;
  Preconditioner pc_;
  double tolerance_;
  int max_iterations_;
  SpMat a_;                             ///< -L_eps without cell 0's row and column
  std::vector<int> nz_axis_;            ///< per stored value: axis of its face, or -1 on the diagonal
  std::vector<std::size_t> nz_face_;    ///< per stored value: cell index of its face (or the row's cell)
  std::array<std::vector<double>, 3> eps_face_;
  std::unique_ptr<Eigen::ConjugateGradient<SpMat, Eigen::Lower | Eigen::Upper, Eigen::DiagonalPreconditioner<double>>> cg_jacobi_;
  std::unique_ptr<Eigen::ConjugateGradient<SpMat, Eigen::Lower | Eigen::Upper, Eigen::IncompleteCholesky<double>>> cg_ic_;
};

}  // namespace cohbench::gas
