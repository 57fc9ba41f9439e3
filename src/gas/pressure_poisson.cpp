// cohbench gas — pressure Poisson problem (see pressure_poisson.h).
#include "gas/pressure_poisson.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/validate.h"

namespace cohbench::gas {

const char* to_string(Preconditioner p) {
  switch (p) {
    case Preconditioner::Jacobi: return "jacobi";
    case Preconditioner::IncompleteCholesky: return "incomplete_cholesky";
    default: throw InvalidParameter("gas::Preconditioner: unknown value");
  }
}

Preconditioner preconditioner_from_string(const std::string& s) {
  if (s == "jacobi") return Preconditioner::Jacobi;
  if (s == "incomplete_cholesky") return Preconditioner::IncompleteCholesky;
  throw InvalidParameter("gas preconditioner = \"" + s + "\": must be one of jacobi, incomplete_cholesky");
}

PressurePoisson::PressurePoisson(const PeriodicGrid& grid, Preconditioner pc, double tolerance, int max_iterations)
    : grid_(grid), pc_(pc), tolerance_(tolerance), max_iterations_(max_iterations) {
  require_in_range("GasParams.pressure_tolerance", tolerance, Range::open_closed(0.0, 1e-2), "");
  require_in_range("GasParams.pressure_max_iterations", max_iterations, Range::at_least(1), "");
  const std::size_t n = grid_.size();
  const auto m = static_cast<Eigen::Index>(n - 1);  // unknowns: cells 1..n-1 (cell 0 pinned)
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(7 * n);
  for (std::size_t c = 1; c < n; ++c) {
    const auto r = static_cast<Eigen::Index>(c - 1);
    t.emplace_back(r, r, 1.0);
    for (int a = 0; a < 3; ++a)
      for (int s : {-1, 1}) {
        const std::size_t q = grid_.neighbour(c, a, s);
        if (q != 0) t.emplace_back(r, static_cast<Eigen::Index>(q - 1), -1.0);
      }
  }
  a_.resize(m, m);
  a_.setFromTriplets(t.begin(), t.end());
  a_.makeCompressed();
  // Which face each stored off-diagonal value belongs to (the face between the two cells).
  nz_axis_.assign(static_cast<std::size_t>(a_.nonZeros()), -1);
  nz_face_.assign(static_cast<std::size_t>(a_.nonZeros()), 0);
  for (Eigen::Index col = 0; col < a_.outerSize(); ++col)
    for (SpMat::InnerIterator it(a_, col); it; ++it) {
      const std::size_t pos = static_cast<std::size_t>(&it.valueRef() - a_.valuePtr());
      const std::size_t rc = static_cast<std::size_t>(it.row()) + 1, cc = static_cast<std::size_t>(col) + 1;
      nz_face_[pos] = rc;
      if (rc == cc) continue;
      for (int a = 0; a < 3; ++a) {
        if (grid_.neighbour(rc, a, 1) == cc) { nz_axis_[pos] = a; nz_face_[pos] = cc; break; }
        if (grid_.neighbour(rc, a, -1) == cc) { nz_axis_[pos] = a; nz_face_[pos] = rc; break; }
      }
    }
  if (pc_ == Preconditioner::Jacobi) {
    cg_jacobi_ = std::make_unique<std::remove_reference_t<decltype(*cg_jacobi_)>>();
    cg_jacobi_->setTolerance(tolerance_);
    cg_jacobi_->setMaxIterations(max_iterations_);
    cg_jacobi_->analyzePattern(a_);
  } else {
    cg_ic_ = std::make_unique<std::remove_reference_t<decltype(*cg_ic_)>>();
    cg_ic_->setTolerance(tolerance_);
    cg_ic_->setMaxIterations(max_iterations_);
    cg_ic_->analyzePattern(a_);
  }
}

PressurePoisson::~PressurePoisson() = default;

void PressurePoisson::update(const std::array<std::vector<double>, 3>& eps_face) {
  eps_face_ = eps_face;
  double* v = a_.valuePtr();
  const double ih2[3] = {1 / (grid_.h(0) * grid_.h(0)), 1 / (grid_.h(1) * grid_.h(1)), 1 / (grid_.h(2) * grid_.h(2))};
  for (std::size_t pos = 0; pos < nz_axis_.size(); ++pos) {
    const int a = nz_axis_[pos];
    if (a >= 0) {
      v[pos] = -eps_face_[static_cast<std::size_t>(a)][nz_face_[pos]] * ih2[a];
    } else {  // diagonal of cell c: the six faces around it (those towards the pinned cell included)
      const std::size_t c = nz_face_[pos];
      double d = 0;
      for (std::size_t b = 0; b < 3; ++b)
        d += (eps_face_[b][c] + eps_face_[b][grid_.neighbour(c, static_cast<int>(b), 1)]) * ih2[b];
      v[pos] = d;
    }
  }
  if (cg_jacobi_) cg_jacobi_->factorize(a_);
  if (cg_ic_) {
    cg_ic_->factorize(a_);
    if (cg_ic_->preconditioner().info() != Eigen::Success)
      throw NumericalFailure("gas pressure Poisson: the incomplete Cholesky factorisation failed");
  }
}

void PressurePoisson::apply(const std::vector<double>& x, std::vector<double>& y) const {
  const std::size_t n = grid_.size();
  y.assign(n, 0.0);
  for (std::size_t c = 0; c < n; ++c) {
    double s = 0;
    for (int a = 0; a < 3; ++a) {
      const auto ua = static_cast<std::size_t>(a);
      const std::size_t up = grid_.neighbour(c, a, 1), lo = grid_.neighbour(c, a, -1);
      const double h2 = grid_.h(a) * grid_.h(a);
      s += (eps_face_[ua][up] * (x[up] - x[c]) - eps_face_[ua][c] * (x[c] - x[lo])) / h2;
    }
    y[c] = s;
  }
}

PoissonStats PressurePoisson::solve(const std::vector<double>& b, std::vector<double>& phi) {
  const std::size_t n = grid_.size();
  PoissonStats st;
  double mean = 0, scale = 0;
  for (double x : b) {
    mean += x;
    scale = std::max(scale, std::abs(x));
  }
  mean /= static_cast<double>(n);
  st.removed_mean = mean;
  st.rhs_scale = scale;
  Eigen::VectorXd rhs(static_cast<Eigen::Index>(n - 1)), guess(static_cast<Eigen::Index>(n - 1));
  for (std::size_t c = 1; c < n; ++c) {
    rhs(static_cast<Eigen::Index>(c - 1)) = -(b[c] - mean);  // A = -L_eps
    guess(static_cast<Eigen::Index>(c - 1)) = phi[c] - phi[0];
  }
  Eigen::VectorXd x;
  Eigen::ComputationInfo info;
  if (cg_jacobi_) {
    x = cg_jacobi_->solveWithGuess(rhs, guess);
    info = cg_jacobi_->info();
    st.iterations = static_cast<int>(cg_jacobi_->iterations());
    st.relative_residual = cg_jacobi_->error();
  } else {
    x = cg_ic_->solveWithGuess(rhs, guess);
    info = cg_ic_->info();
    st.iterations = static_cast<int>(cg_ic_->iterations());
    st.relative_residual = cg_ic_->error();
  }
  if (info != Eigen::Success)
    throw NumericalFailure("gas pressure Poisson: CG (" + std::string(to_string(pc_)) + ") did not converge in " +
                           std::to_string(st.iterations) + " iterations, relative residual " +
                           format_number(st.relative_residual) + " > tolerance " + format_number(tolerance_));
  phi[0] = 0;
  double pm = 0;
  for (std::size_t c = 1; c < n; ++c) {
    phi[c] = x(static_cast<Eigen::Index>(c - 1));
    pm += phi[c];
  }
  pm /= static_cast<double>(n);
  for (double& p : phi) p -= pm;
  return st;
}

}  // namespace cohbench::gas
