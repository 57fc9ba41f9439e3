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
//     Cholesky (IncompleteCholesky, AMD ordering) preconditioner on the pinned system, or with the
//     FFT preconditioner on the full singular system: the exact inverse of the constant-coefficient
//     operator -eps_ref L_1 (eps_ref = the mean of eps_f; the 7-point periodic Laplacian L_1 is
//     diagonal in the discrete Fourier basis, eigenvalues sum_a 4 sin^2(pi m_a/n_a)/h_a^2), with the
//     zero mode set to 0 so that the iterates stay in the zero-mean subspace. It is exact for a
//     uniform eps_g (one iteration) and needs about (max eps/min eps)^(1/2)-scaled iterations
//     otherwise, independent of the grid. FFTs: FFTW 3 real-to-complex / complex-to-real 3-D
//     transforms (half the work of a complex transform of real data; planned once per grid with
//     FFTW_ESTIMATE, so that the plan, and hence every result, is the same in every run: a
//     measured plan could pick another algorithm and change the round-off). Before FFTW
//     the transforms were Eigen's unsupported kissfft (complex, 3.5x slower per unfiltered gas
//     step on the Table 3 grid: benchmarks/results/gas_solver.md); the preconditioner is the same
//     operator, the iterates differ only in round-off. Stop at relative residual
//     ||b' - A x|| / ||b'|| <= tolerance. Jacobi and incomplete Cholesky work on an assembled
//     sparse matrix (pattern built once; update() refills the values from eps_f and refactors).
//     The FFT solves are matrix-free (PoissonOperator: the stencil loop applies -L_eps from
//     eps_f/h^2, vectorised along x; update() only stores the coefficients): before that
//     they used the assembled matrix, whose per-step refill and compressed-column product cost more
//     than the stencil (benchmarks/results/gas_solver.md); the operator is the same, the iterates
//     differ in round-off.
//   Units: phi in the unit of b times m^2 divided by the unit of eps (-); the caller scales.
#pragma once
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <array>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "gas/grid.h"

namespace cohbench::gas {

enum class Preconditioner { Jacobi, IncompleteCholesky, Fft };
const char* to_string(Preconditioner p);
/// "jacobi", "incomplete_cholesky" or "fft"; throws InvalidParameter naming the value otherwise.
Preconditioner preconditioner_from_string(const std::string& s);

/// Result of one solve.
struct PoissonStats {
  int iterations = 0;            ///< CG iterations
  double relative_residual = 0;  ///< Eigen's estimate of ||b' - A x|| / ||b'||
  double removed_mean = 0;       ///< mean of b removed before the solve (unit of b)
  double rhs_scale = 0;          ///< max |b| (unit of b), to judge removed_mean against
};

class PoissonOperator;
}  // namespace cohbench::gas

namespace Eigen::internal {
// The matrix-free operator behaves as a sparse matrix of doubles to Eigen's iterative solvers.
template <>
struct traits<cohbench::gas::PoissonOperator> : public traits<SparseMatrix<double>> {};
}  // namespace Eigen::internal

namespace cohbench::gas {

/// -L_eps applied matrix-free from the face coefficients w_a = eps_f,a / h_a^2 (the FFT-preconditioned
/// solve: the stencil loop is vectorised along x and nothing is refilled per update, where the
/// sparse matrix's values had to be rewritten face by face). Usable as the matrix of Eigen's
/// ConjugateGradient (Eigen's "matrix-free solvers" protocol: rows/cols and a product).
class PoissonOperator : public Eigen::EigenBase<PoissonOperator> {
 public:
  using Scalar = double;
  using RealScalar = double;
  using StorageIndex = int;
  enum { ColsAtCompileTime = Eigen::Dynamic, MaxColsAtCompileTime = Eigen::Dynamic, IsRowMajor = false };

  explicit PoissonOperator(const PeriodicGrid* grid) : grid_(grid) {}
  Eigen::Index rows() const { return static_cast<Eigen::Index>(grid_->size()); }
  Eigen::Index cols() const { return rows(); }
  template <typename Rhs>
  Eigen::Product<PoissonOperator, Rhs, Eigen::AliasFreeProduct> operator*(const Eigen::MatrixBase<Rhs>& x) const {
    return Eigen::Product<PoissonOperator, Rhs, Eigen::AliasFreeProduct>(*this, x.derived());
  }
  /// Sets w_a = eps_face[a] / h_a^2 and the diagonal sum_a (eps_f,a(c) + eps_f,a(c + e_a)) / h_a^2.
  void set_coefficients(const std::array<std::vector<double>, 3>& eps_face);
  /// y = -L_eps x (grid.size() values each; y must not alias x).
  void apply(const double* x, double* y) const;
  const std::vector<double>& diagonal() const { return diag_; }
  std::vector<double>& scratch() const { return scratch_; }  ///< grid.size() values for the product

 private:
  const PeriodicGrid* grid_;
  mutable std::vector<double> scratch_;
  std::array<std::vector<double>, 3> w_;
  std::vector<double> diag_;
};

/// Eigen-compatible preconditioner (analyzePattern/factorize/compute/solve/info): the exact FFT
/// inverse of the constant-coefficient periodic operator, scaled by the mean diagonal of the
/// operator it is given. set_grid() must be called before compute().
class FftPreconditioner {
 public:
  FftPreconditioner();
  ~FftPreconditioner();
  FftPreconditioner(const FftPreconditioner&) = delete;
  FftPreconditioner& operator=(const FftPreconditioner&) = delete;
  void set_grid(const PeriodicGrid* grid);
  template <typename MatType>
  FftPreconditioner& analyzePattern(const MatType&) { return *this; }
  FftPreconditioner& factorize(const PoissonOperator& op) {
    double d = 0;
    for (double v : op.diagonal()) d += v;
    set_scale(d / static_cast<double>(op.diagonal().size()));
    return *this;
  }
  FftPreconditioner& compute(const PoissonOperator& op) { return factorize(op); }
  /// z = M^-1 r. The result lives in this object until the next call (CG copies it at once).
  const Eigen::VectorXd& solve(const Eigen::VectorXd& r) const;
  Eigen::ComputationInfo info() const { return Eigen::Success; }

 private:
  void set_scale(double mean_diagonal);
  struct Fftw;  // the FFTW plans and their aligned buffers (pressure_poisson.cpp)
  const PeriodicGrid* grid_ = nullptr;
  std::unique_ptr<Fftw> fftw_;
  std::vector<double> inv_eig_;  ///< 1 / (eps_ref mu_m N) on the half spectrum, 0 for the zero mode
  std::vector<double> eig_;      ///< mu_m = sum_a 4 sin^2(pi m_a/n_a)/h_a^2 on the half spectrum
  mutable Eigen::VectorXd z_;    ///< solve()'s result
  double sum_ih2_ = 0;
};

class PressurePoisson {
 public:
  PressurePoisson(const PeriodicGrid& grid, Preconditioner pc, double tolerance, int max_iterations);
  ~PressurePoisson();
  PressurePoisson(const PressurePoisson&) = delete;
  PressurePoisson& operator=(const PressurePoisson&) = delete;
  PressurePoisson(PressurePoisson&&) = delete;
  PressurePoisson& operator=(PressurePoisson&&) = delete;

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
  PeriodicGrid grid_;  ///< own copy: the FFT preconditioner points at it, so this object is not movable
  Preconditioner pc_;
  double tolerance_;
  int max_iterations_;
  bool pinned_ = true;                  ///< cell 0 removed (Jacobi, IC) or the full singular system (FFT)
  SpMat a_;                             ///< -L_eps (without cell 0's row and column when pinned)
  std::vector<int> nz_axis_;            ///< per stored value: axis of its face, or -1 on the diagonal
  std::vector<std::size_t> nz_face_;    ///< per stored value: cell index of its face (or the row's cell)
  std::array<std::vector<double>, 3> eps_face_;
  std::unique_ptr<Eigen::ConjugateGradient<SpMat, Eigen::Lower | Eigen::Upper, Eigen::DiagonalPreconditioner<double>>> cg_jacobi_;
  std::unique_ptr<Eigen::ConjugateGradient<SpMat, Eigen::Lower | Eigen::Upper, Eigen::IncompleteCholesky<double>>> cg_ic_;
  std::unique_ptr<PoissonOperator> op_;  ///< the unpinned FFT solves' matrix-free -L_eps
  std::unique_ptr<Eigen::ConjugateGradient<PoissonOperator, Eigen::Lower | Eigen::Upper, FftPreconditioner>> cg_fft_;
};

}  // namespace cohbench::gas

namespace Eigen::internal {
/// dst += alpha * (-L_eps) rhs, evaluated by the stencil loop (PoissonOperator::apply); dst = (-L_eps) rhs
/// (CG's residual and search-direction products) is written by the stencil straight into a plain
/// vector, without the base's zero fill, scratch pass and axpy (the same values: 0 + 1 y = y).
template <typename Rhs>
struct generic_product_impl<cohbench::gas::PoissonOperator, Rhs, SparseShape, DenseShape, GemvProduct>
    : generic_product_impl_base<cohbench::gas::PoissonOperator, Rhs,
                                generic_product_impl<cohbench::gas::PoissonOperator, Rhs>> {
  using Scalar = typename Product<cohbench::gas::PoissonOperator, Rhs>::Scalar;
  template <typename Dest>
  static void evalTo(Dest& dst, const cohbench::gas::PoissonOperator& lhs, const Rhs& rhs) {
    const Ref<const VectorXd> x(rhs);
    if constexpr (std::is_same_v<Dest, VectorXd>) {
      if (dst.size() == x.size() && dst.data() != x.data()) {
        lhs.apply(x.data(), dst.data());
        return;
      }
    }
    dst.setZero();
    scaleAndAddTo(dst, lhs, rhs, Scalar(1));
  }
  template <typename Dest>
  static void scaleAndAddTo(Dest& dst, const cohbench::gas::PoissonOperator& lhs, const Rhs& rhs, const Scalar& alpha) {
    const Ref<const VectorXd> x(rhs);  // no copy for a plain vector (CG's x and p)
    std::vector<double>& y = lhs.scratch();
    lhs.apply(x.data(), y.data());
    dst += alpha * Map<const VectorXd>(y.data(), x.size());
  }
};
}  // namespace Eigen::internal
