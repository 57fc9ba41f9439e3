// cohbench continuum — the continuum-inputs table; see inputs_table.h.
#include "continuum/inputs_table.h"

#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"
#include "core/validate.h"

namespace cohbench::continuum {

namespace {
double cell_number(const Table& t, std::size_t row, int col, const std::string& origin) {
  const std::string& s = t.rows[row].at(static_cast<std::size_t>(col));
  try {
    std::size_t pos = 0;
    const double v = std::stod(s, &pos);
    if (pos != s.size()) throw std::invalid_argument("trailing");
    return v;
  } catch (const std::exception&) {
    // "inf" is accepted by stod; anything else that does not parse is an error.
    throw InvalidParameter(origin + ": data row " + std::to_string(row + 1) + ", column " + t.columns[static_cast<std::size_t>(col)].name +
                           " = '" + s + "': must be a number");
  }
}
}  // namespace

ContinuumInputs parse_continuum_inputs(const Table& table, int sizes, const std::string& origin) {
  require_in_range("continuum inputs: sizes", sizes, Range::closed(1, 64));
  const char* names[] = {"i", "j", "v_a_crit_m_s", "v_b_crit_m_s", "d_coll_m"};
  int col[5];
  for (int c = 0; c < 5; ++c) {
    col[c] = table.column_index(names[c]);
    if (col[c] < 0)
      throw InvalidParameter(origin + ": missing column '" + names[c] +
                             "' (needs i,j,v_a_crit_m_s,v_b_crit_m_s,d_coll_m)");
  }
  const int censored_col = table.column_index("censored");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::vector<bool>> unobserved(static_cast<std::size_t>(sizes), std::vector<bool>(static_cast<std::size_t>(sizes), false));
  ContinuumInputs in;
  in.origin = origin;
  in.v_a_crit = Eigen::MatrixXd::Constant(sizes, sizes, nan);
  in.v_b_crit = in.v_a_crit;
  in.d_coll = in.v_a_crit;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const std::string where = origin + ": data row " + std::to_string(r + 1);
    const double di = cell_number(table, r, col[0], origin), dj = cell_number(table, r, col[1], origin);
    if (di != std::floor(di) || dj != std::floor(dj) || di < 1 || dj < 1)
      throw InvalidParameter(where + ": i = " + format_number(di) + ", j = " + format_number(dj) +
                             ": sizes must be integers >= 1");
    if (di > dj) throw InvalidParameter(where + ": i = " + format_number(di) + " > j = " + format_number(dj) + ": each pair once with i <= j");
    if (dj > sizes) continue;  // pairs beyond the model's S are not used
    const int i = static_cast<int>(di) - 1, j = static_cast<int>(dj) - 1;
    if (!std::isnan(in.d_coll(i, j)))
      throw InvalidParameter(where + ": pair (" + std::to_string(i + 1) + "," + std::to_string(j + 1) + ") appears twice");
    if (censored_col >= 0 &&
        table.rows[r].at(static_cast<std::size_t>(censored_col)).find("no_collisions") != std::string::npos) {
      unobserved[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = true;
      in.d_coll(i, j) = in.d_coll(j, i) = 0.0;  // present; filled below
      continue;
    }
    const double va = cell_number(table, r, col[2], origin);
    const double vb = cell_number(table, r, col[3], origin);
    const double d = cell_number(table, r, col[4], origin);
    require_in_range(where + " v_a_crit_m_s", va, Range::closed_open(0.0, Range::inf), "m/s");
    require_in_range(where + " v_b_crit_m_s", vb, {0.0, Range::inf, true, true}, "m/s");
    require_in_range(where + " d_coll_m", d, Range::open(0.0, 1.0), "m");
    in.v_a_crit(i, j) = in.v_a_crit(j, i) = va;
    in.v_b_crit(i, j) = in.v_b_crit(j, i) = vb;
    in.d_coll(i, j) = in.d_coll(j, i) = d;
  }
  for (int i = 0; i < sizes; ++i)
    for (int j = i; j < sizes; ++j)
      if (std::isnan(in.d_coll(i, j)))
        throw InvalidParameter(origin + ": pair (i,j) = (" + std::to_string(i + 1) + "," + std::to_string(j + 1) +
                               ") is missing: a model with S = " + std::to_string(sizes) +
                               " sizes needs every pair i <= j <= S");
  // fill the unobserved pairs (model card)
  for (int i = 0; i < sizes; ++i)
    for (int j = i; j < sizes; ++j) {
      if (!unobserved[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]) continue;
      if (unobserved[0][0])
        throw InvalidParameter(origin + ": pair (1,1) has no collisions: no measured diameter to scale the unobserved pairs from");
      int bi = -1, bj = -1, best = 1 << 30;
      for (int p = 0; p < sizes; ++p)
        for (int q = p; q < sizes; ++q) {
          if (unobserved[static_cast<std::size_t>(p)][static_cast<std::size_t>(q)]) continue;
          const int dist = std::abs(p - i) + std::abs(q - j);
          if (dist < best || (dist == best && (p + q > bi + bj || (p + q == bi + bj && p < bi)))) best = dist, bi = p, bj = q;
        }
      in.v_a_crit(i, j) = in.v_a_crit(j, i) = in.v_a_crit(bi, bj);
      in.v_b_crit(i, j) = in.v_b_crit(j, i) = in.v_b_crit(bi, bj);
      in.d_coll(i, j) = in.d_coll(j, i) = in.d_coll(0, 0) * 0.5 * (std::cbrt(i + 1.0) + std::cbrt(j + 1.0));
      in.filled.emplace_back(i + 1, j + 1);
    }
  return in;
}

ContinuumInputs read_continuum_inputs(const std::filesystem::path& path, int sizes) {
  return parse_continuum_inputs(Table::read(path), sizes, path.string());
}

ContinuumInputs cohesionless_inputs(int sizes, double d1_m) {
  require_in_range("cohesionless_inputs.sizes", sizes, Range::closed(1, 64));
  require_in_range("cohesionless_inputs.d1", d1_m, Range::positive(), "m");
  ContinuumInputs in;
  in.origin = "built-in (cohesionless)";
  in.v_a_crit = Eigen::MatrixXd::Zero(sizes, sizes);
  in.v_b_crit = Eigen::MatrixXd::Constant(sizes, sizes, std::numeric_limits<double>::infinity());
  in.d_coll.resize(sizes, sizes);
  for (int i = 0; i < sizes; ++i)
    for (int j = 0; j < sizes; ++j)
      in.d_coll(i, j) = 0.5 * d1_m * (std::cbrt(i + 1.0) + std::cbrt(j + 1.0));  // d_ij = (d_i + d_j)/2
  return in;
}

Table to_table(const ContinuumInputs& in) {
  Table t;
  t.add_column("i", "-");
  t.add_column("j", "-");
  t.add_column("v_a_crit_m_s", "m/s");
  t.add_column("v_b_crit_m_s", "m/s");
  t.add_column("d_coll_m", "m");
  for (int i = 0; i < in.sizes(); ++i)
    for (int j = i; j < in.sizes(); ++j) t.add_row({i + 1.0, j + 1.0, in.v_a_crit(i, j), in.v_b_crit(i, j), in.d_coll(i, j)});
  return t;
}

}  // namespace cohbench::continuum
