// cohbench gas — pressure Poisson problem (see pressure_poisson.h).
#include "gas/pressure_poisson.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <fftw3.h>
#include <mutex>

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

// FFTW's planner is not thread-safe (its execute is): plans are made and destroyed under a lock,
// so that solvers may be built in several threads at once.
namespace {
std::mutex& fftw_planner_mutex() {
  static std::mutex m;
  return m;
}
}  // namespace

struct FftPreconditioner::Fftw {
  std::size_t n_real = 0, n_half = 0;
  double* real = nullptr;
  fftw_complex* half = nullptr;
  fftw_plan fwd = nullptr, inv = nullptr;
  Fftw(int nx, int ny, int nz) {
    // cohbench's layout is x fastest (index = i + nx (j + ny k)): FFTW's row-major (nz, ny, nx)
    n_real = static_cast<std::size_t>(nx) * ny * nz;
    n_half = static_cast<std::size_t>(nx / 2 + 1) * ny * nz;
    std::lock_guard<std::mutex> lock(fftw_planner_mutex());
    real = fftw_alloc_real(n_real);
    half = fftw_alloc_complex(n_half);
    if (real == nullptr || half == nullptr) {
      fftw_free(real);
      fftw_free(half);
      throw NumericalFailure("gas FFT preconditioner: FFTW could not allocate its buffers");
    }
    fwd = fftw_plan_dft_r2c_3d(nz, ny, nx, real, half, FFTW_ESTIMATE);
    inv = fftw_plan_dft_c2r_3d(nz, ny, nx, half, real, FFTW_ESTIMATE);
    if (fwd == nullptr || inv == nullptr) {
      release();
      throw NumericalFailure("gas FFT preconditioner: FFTW could not plan the transforms");
    }
  }
  ~Fftw() {
    std::lock_guard<std::mutex> lock(fftw_planner_mutex());
    release();
  }
  Fftw(const Fftw&) = delete;
  Fftw& operator=(const Fftw&) = delete;

 private:
  void release() {
    if (fwd) fftw_destroy_plan(fwd);
    if (inv) fftw_destroy_plan(inv);
    fftw_free(real);
    fftw_free(half);
    fwd = inv = nullptr;
    real = nullptr;
    half = nullptr;
  }
};

FftPreconditioner::FftPreconditioner() = default;
FftPreconditioner::~FftPreconditioner() = default;

void FftPreconditioner::set_grid(const PeriodicGrid* grid) {
  grid_ = grid;
  const int nx = grid_->n(0), ny = grid_->n(1), nz = grid_->n(2);
  fftw_ = std::make_unique<Fftw>(nx, ny, nz);
  sum_ih2_ = 0;
  for (int a = 0; a < 3; ++a) sum_ih2_ += 1 / (grid_->h(a) * grid_->h(a));
  // eigenvalues of -L_1 on FFTW's half spectrum (kz, ky, kx), kx = 0..nx/2 fastest
  const int hx = nx / 2 + 1;
  eig_.assign(fftw_->n_half, 0.0);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < hx; ++i) {
        const int m[3] = {i, j, k};
        double mu = 0;
        for (int a = 0; a < 3; ++a) {
          const double s = std::sin(M_PI * m[a] / grid_->n(a));
          mu += 4 * s * s / (grid_->h(a) * grid_->h(a));
        }
        eig_[static_cast<std::size_t>(i) + static_cast<std::size_t>(hx) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(ny) * k)] = mu;
      }
  inv_eig_.assign(fftw_->n_half, 0.0);
}

void FftPreconditioner::set_scale(double mean_diagonal) {
  // the diagonal of -L_eps is sum_a (eps_f+ + eps_f-)/h_a^2, so eps_ref = mean diagonal / (2 sum 1/h^2);
  // FFTW's inverse is unnormalised: the 1/N of the inverse transform is folded in here
  const double eps_ref = mean_diagonal / (2 * sum_ih2_);
  const double n = static_cast<double>(fftw_->n_real);
  for (std::size_t c = 0; c < eig_.size(); ++c) inv_eig_[c] = c == 0 ? 0.0 : 1 / (eps_ref * eig_[c] * n);
}

const Eigen::VectorXd& FftPreconditioner::solve(const Eigen::VectorXd& r) const {
  // z = (-eps_ref L_1)^+ r: forward real-to-complex transform, divide, inverse
  Fftw& f = *fftw_;
  for (std::size_t c = 0; c < f.n_real; ++c) f.real[c] = r(static_cast<Eigen::Index>(c));
  fftw_execute(f.fwd);
  for (std::size_t c = 0; c < f.n_half; ++c) {
    f.half[c][0] *= inv_eig_[c];
    f.half[c][1] *= inv_eig_[c];
  }
  fftw_execute(f.inv);
  z_.resize(static_cast<Eigen::Index>(f.n_real));
  for (std::size_t c = 0; c < f.n_real; ++c) z_(static_cast<Eigen::Index>(c)) = f.real[c];
  return z_;
}

void PoissonOperator::set_coefficients(const std::array<std::vector<double>, 3>& eps_face) {
  using Off = std::array<std::ptrdiff_t, 3>;
  const std::size_t n = grid_->size();
  const double ih2[3] = {1 / (grid_->h(0) * grid_->h(0)), 1 / (grid_->h(1) * grid_->h(1)),
                         1 / (grid_->h(2) * grid_->h(2))};
  for (std::size_t a = 0; a < 3; ++a) {
    w_[a].resize(n);
    for (std::size_t c = 0; c < n; ++c) w_[a][c] = eps_face[a][c] * ih2[a];
  }
  diag_.resize(n);
  scratch_.resize(n);
  const double* const ex = eps_face[0].data();
  const double* const ey = eps_face[1].data();
  const double* const ez = eps_face[2].data();
  double* const d = diag_.data();
  // the same sum, in the same order, as the sparse matrix's diagonal (update())
  grid_->for_each_cell([&](std::size_t c, const Off& up, const Off&) {
    const auto i = static_cast<std::ptrdiff_t>(c);
    double s = 0;
    s += (ex[c] + ex[i + up[0]]) * ih2[0];
    s += (ey[c] + ey[i + up[1]]) * ih2[1];
    s += (ez[c] + ez[i + up[2]]) * ih2[2];
    d[c] = s;
  });
}

void PoissonOperator::apply(const double* x, double* y) const {
  // (-L_eps x)_c = diag_c x_c - sum_a (w_a(c + e_a) x_{c+e_a} + w_a(c) x_{c-e_a})
  using Off = std::array<std::ptrdiff_t, 3>;
  const double* const wx = w_[0].data();
  const double* const wy = w_[1].data();
  const double* const wz = w_[2].data();
  const double* const d = diag_.data();
  grid_->for_each_cell([&](std::size_t c, const Off& up, const Off& down) {
    const auto i = static_cast<std::ptrdiff_t>(c);
    y[c] = d[c] * x[c] - (wx[i + up[0]] * x[i + up[0]] + wx[c] * x[i + down[0]]) -
           (wy[i + up[1]] * x[i + up[1]] + wy[c] * x[i + down[1]]) -
           (wz[i + up[2]] * x[i + up[2]] + wz[c] * x[i + down[2]]);
  });
}

PressurePoisson::PressurePoisson(const PeriodicGrid& grid, Preconditioner pc, double tolerance, int max_iterations)
    : grid_(grid), pc_(pc), tolerance_(tolerance), max_iterations_(max_iterations) {
  require_in_range("GasParams.pressure_tolerance", tolerance, Range::open_closed(0.0, 1e-2), "");
  require_in_range("GasParams.pressure_max_iterations", max_iterations, Range::at_least(1), "");
  const std::size_t n = grid_.size();
  pinned_ = pc_ != Preconditioner::Fft;
  if (!pinned_) {  // FFT: the full singular system, matrix-free
    op_ = std::make_unique<PoissonOperator>(&grid_);
    cg_fft_ = std::make_unique<std::remove_reference_t<decltype(*cg_fft_)>>();
    cg_fft_->setTolerance(tolerance_);
    cg_fft_->setMaxIterations(max_iterations_);
    cg_fft_->preconditioner().set_grid(&grid_);
    return;
  }
  // Jacobi, incomplete Cholesky: the assembled sparse matrix with cell 0 pinned
  const std::size_t first = 1;  // unknowns: cells 1..n-1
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
  if (op_) {  // matrix-free: the operator's coefficients, no sparse values to refill
    op_->set_coefficients(eps_face_);
    cg_fft_->compute(*op_);
    return;
  }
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
  if (eps_face_[0].size() != n)
    throw InvalidParameter("PressurePoisson::solve: no face coefficients yet; call update(eps_face) first");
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
