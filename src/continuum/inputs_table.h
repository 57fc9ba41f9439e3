// cohbench continuum — the continuum-inputs table (critical velocities, collision diameters).
//
// Model card
//   Content: for every pair of agglomerate sizes i <= j, the critical velocity of agglomeration
//          v_a,crit,ij [m/s] (Eq. 18), of breakage v_b,crit,ij [m/s] (Eq. 19) and the collision
//          cylinder diameter d_coll,ij [m] (Eq. 17), as extracted from DEM of oscillating shear
//          [Kellogg2023, Sec. 3.1, Figure 3] by the extraction issue, or written by a user.
//   Format: a cohbench CSV table (src/core/table.h): '#' comment lines, then a header with at
//          least the columns i,j,v_a_crit_m_s,v_b_crit_m_s,d_coll_m (1-based sizes, each pair once
//          with i <= j; extra columns are ignored). For a model with S sizes every pair with
//          i <= j <= S must be present; rows with j > S are ignored.
//   Unobserved pairs: a row whose `censored` column (written by `cohbench extract`) holds
//          "no_collisions" carries no measurement (v_crit nan, d_coll a zero-count upper bound).
//          Such pairs are filled, and listed in `filled`: d_ij = d_11 (i^(1/3) + j^(1/3))/2 (the
//          equivalent-sphere scaling of the measured singlet diameter); v_a,crit and v_b,crit
//          from the nearest observed pair (smallest |i - i'| + |j - j'|; ties: the larger i' + j',
//          then the smaller i'). Without a `censored` column a nan is an error, as before.
//          Why: in a dispersed shear flow pairs of two triplets or larger never meet (the rerun
//          hot-start ensemble: 0 collisions for (2,5) and every pair of sizes >= 3); their rates
//          n_i n_j d_ij^2 are negligible, but the upper bound of d (up to 0.7 m) is not.
//   Units: SI, as the column names say.
#pragma once
#include <Eigen/Dense>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/table.h"

namespace cohbench::continuum {

/// Symmetric S x S matrices (0-based) of the per-pair continuum inputs.
struct ContinuumInputs {
  Eigen::MatrixXd v_a_crit;  ///< v_a,crit,ij [m/s] >= 0  [Kellogg2023, Eq. (18)]
  Eigen::MatrixXd v_b_crit;  ///< v_b,crit,ij [m/s] >= 0 (+inf: no breakage)  [Kellogg2023, Eq. (19)]
  Eigen::MatrixXd d_coll;    ///< d_ij [m] > 0  [Kellogg2023, Eq. (17)]
  std::string origin;        ///< file name or "built-in"
  std::vector<std::pair<int, int>> filled;  ///< 1-based pairs (i <= j) filled as unobserved (see above)
  int sizes() const { return static_cast<int>(d_coll.rows()); }
};

/// Parses a table (see the model card) for S sizes. Throws InvalidParameter naming the origin,
/// the row, the column and the value for a missing column, a missing or duplicated pair, i > j,
/// a size outside 1..S, or a value out of range.
ContinuumInputs parse_continuum_inputs(const Table& table, int sizes, const std::string& origin);
/// Reads and parses a file.
ContinuumInputs read_continuum_inputs(const std::filesystem::path& path, int sizes);

/// Inputs without cohesion for tests and verification: v_a = 0 (no agglomeration), v_b = +inf
/// (no breakage), d_ij = (d_i + d_j)/2 with d_i = d_1 i^(1/3).
ContinuumInputs cohesionless_inputs(int sizes, double d1_m);

/// The same inputs as a table (columns i,j,v_a_crit_m_s,v_b_crit_m_s,d_coll_m).
Table to_table(const ContinuumInputs& in);

}  // namespace cohbench::continuum
