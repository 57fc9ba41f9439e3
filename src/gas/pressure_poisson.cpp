// cohbench gas — pressure Poisson problem (see pressure_poisson.h).
#include "gas/pressure_poisson.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <unsupported/Eigen/FFT>

#include "core/error.h"
#include "core/validate.h"

namespace cohbench::gas {

const char* to_string(Preconditioner p) {
  switch (p) {
    case Preconditioner::Jacobi: return "jacobi";
    case Preconditioner::IncompleteCholesky: return "incomplete_cholesky";
    case Preconditioner::Fft: return "fft";
    default: throw InvalidParameter("gas::Preconditioner: unknown value");
  }
}

Preconditioner preconditioner_from_string(const std::string& s) {
  if (s == "jacobi") return Preconditioner::Jacobi;
  if (s == "incomplete_cholesky") return Preconditioner::IncompleteCholesky;
  if (s == "fft") return Preconditioner::Fft;
  throw InvalidParameter("gas preconditioner = \"" + s + "\": must be one of jacobi, incomplete_cholesky, fft");
}

void FftPreconditioner::set_grid(const PeriodicGrid* grid) {
  grid_ = grid;
  const std::size_t n = grid_->size();
  eig_.assign(n, 0.0);
  sum_ih2_ = 0;
  for (int a = 0; a < 3; ++a) sum_ih2_ += 1 / (grid_->h(a) * grid_->h(a));
  for (std::size_t c = 0; c < n; ++c) {
    const auto m = grid_->ijk(c);
    double mu = 0;
    for (int a = 0; a < 3; ++a) {
      const double s = std::sin(M_PI * m[static_cast<std::size_t>(a)] / grid_->n(a));
      mu += 4 * s * s / (grid_->h(a) * grid_->h(a));
    }
    eig_[c] = mu;
  }
  inv_eig_.assign(n, 0.0);
}

void FftPreconditioner::set_scale(double mean_diagonal) {
  // the diagonal of -L_eps is sum_a (eps_f+ + eps_f-)/h_a^2, so eps_ref = mean diagonal / (2 sum 1/h^2)
  const double eps_ref = mean_diagonal / (2 * sum_ih2_);
  for (std::size_t c = 0; c < eig_.size(); ++c) inv_eig_[c] = c == 0 ? 0.0 : 1 / (eps_ref * eig_[c]);
}

Eigen::VectorXd FftPreconditioner::solve(const Eigen::VectorXd& r) const {
  // 3-D DFT as 1-D transforms along x, y, z (Eigen FFT, kissfft: any n), divide, inverse.
  const int nx = grid_->n(0), ny = grid_->n(1), nz = grid_->n(2);
  const std::size_t n = grid_->size();
  std::vector<std::complex<double>> w(n);
  for (std::size_t c = 0; c < n; ++c) w[c] = r(static_cast<Eigen::Index>(c));
  thread_local Eigen::FFT<double> fft;
  thread_local std::vector<std::complex<double>> line_in, line_out;
  auto pass = [&](int axis, bool inverse) {
    const int len = grid_->n(axis);
    line_in.resize(static_cast<std::size_t>(len));
    line_out.resize(static_cast<std::size_t>(len));
    const std::size_t stride = axis == 0 ? 1 : axis == 1 ? static_cast<std::size_t>(nx) : static_cast<std::size_t>(nx) * ny;
    const int o1 = axis == 0 ? ny : nx, o2 = axis == 2 ? ny : nz;
    for (int q2 = 0; q2 < o2; ++q2)
      for (int q1 = 0; q1 < o1; ++q1) {
        const std::size_t base = axis == 0 ? grid_->index(0, q1, q2) : axis == 1 ? grid_->index(q1, 0, q2) : grid_->index(q1, q2, 0);
        for (int i = 0; i < len; ++i) line_in[static_cast<std::size_t>(i)] = w[base + stride * static_cast<std::size_t>(i)];
        if (inverse)
          fft.inv(line_out.data(), line_in.data(), len);
        else
          fft.fwd(line_out.data(), line_in.data(), len);
        for (int i = 0; i < len; ++i) w[base + stride * static_cast<std::size_t>(i)] = line_out[static_cast<std::size_t>(i)];
      }
  };
  for (int a = 0; a < 3; ++a) pass(a, false);
  for (std::size_t c = 0; c < n; ++c) w[c] *= inv_eig_[c];
  for (int a = 0; a < 3; ++a) pass(a, true);
  Eigen::VectorXd z(static_cast<Eigen::Index>(n));
  for (std::size_t c = 0; c < n; ++c) z(static_cast<Eigen::Index>(c)) = w[c].real();
  return z;
}

PressurePoisson::PressurePoisson(const PeriodicGrid& grid, Preconditioner pc, double tolerance, int max_iterations)
    : grid_(grid), pc_(pc), tolerance_(tolerance), max_iterations_(max_iterations) {
  require_in_range("GasParams.pressure_tolerance", tolerance, Range::open_closed(0.0, 1e-2), "");
  require_in_range("GasParams.pressure_max_iterations", max_iterations, Range::at_least(1), "");
  const std::size_t n = grid_.size();
  pinned_ = pc_ != Preconditioner::Fft;
  const std::size_t first = pinned_ ? 1 : 0;  // unknowns: cells first..n-1 (cell 0 pinned or not)
  const auto m = static_cast<Eigen::Index>(n - first);
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(7 * n);
  for (std::size_t c = first; c < n; ++c) {
    const auto r = static_cast<Eigen::Index>(c - first);
    t.emplace_back(r, r, 1.0);
    for (int a = 0; a < 3; ++a)
      for (int s : {-1, 1}) {
        const std::size_t q = grid_.neighbour(c, a, s);
        if (q >= first) t.emplace_back(r, static_cast<Eigen::Index>(q - first), -1.0);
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
      const std::size_t rc = static_cast<std::size_t>(it.row()) + first, cc = static_cast<std::size_t>(col) + first;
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
  } else if (pc_ == Preconditioner::Fft) {
    cg_fft_ = std::make_unique<std::remove_reference_t<decltype(*cg_fft_)>>();
    cg_fft_->setTolerance(tolerance_);
    cg_fft_->setMaxIterations(max_iterations_);
    cg_fft_->preconditioner().set_grid(&grid_);
    cg_fft_->analyzePattern(a_);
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
        d += (eps_face_[b][c] + eps_face_[b][grid_.plus(c, static_cast<int>(b))]) * ih2[b];
      v[pos] = d;
    }
  }
  if (cg_jacobi_) cg_jacobi_->factorize(a_);
  if (cg_fft_) cg_fft_->factorize(a_);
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
      const std::size_t up = grid_.plus(c, a), lo = grid_.minus(c, a);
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
  const std::size_t first = pinned_ ? 1 : 0;
  const double ref = pinned_ ? phi[0] : 0.0;
  Eigen::VectorXd rhs(static_cast<Eigen::Index>(n - first)), guess(static_cast<Eigen::Index>(n - first));
  for (std::size_t c = first; c < n; ++c) {
    rhs(static_cast<Eigen::Index>(c - first)) = -(b[c] - mean);  // A = -L_eps
    guess(static_cast<Eigen::Index>(c - first)) = phi[c] - ref;
  }
  Eigen::VectorXd x;
  Eigen::ComputationInfo info;
  if (cg_jacobi_) {
    x = cg_jacobi_->solveWithGuess(rhs, guess);
    info = cg_jacobi_->info();
    st.iterations = static_cast<int>(cg_jacobi_->iterations());
    st.relative_residual = cg_jacobi_->error();
  } else if (cg_fft_) {
    x = cg_fft_->solveWithGuess(rhs, guess);
    info = cg_fft_->info();
    st.iterations = static_cast<int>(cg_fft_->iterations());
    st.relative_residual = cg_fft_->error();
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
  for (std::size_t c = first; c < n; ++c) phi[c] = x(static_cast<Eigen::Index>(c - first));
  for (double p : phi) pm += p;
  pm /= static_cast<double>(n);
  for (double& p : phi) p -= pm;
  return st;
}

}  // namespace cohbench::gas
