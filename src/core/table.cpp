#include "core/table.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/validate.h"

namespace cohbench {
namespace {

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(trim(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(trim(cur));
  return out;
}

bool parse_double(const std::string& s, double& out) {
  if (s.empty()) return false;
  const char* b = s.c_str();
  char* end = nullptr;
  out = std::strtod(b, &end);
  return end == b + s.size();
}

}  // namespace

void Table::add_column(std::string name, std::string unit, double rel_tol, double abs_tol) {
  columns.push_back({std::move(name), std::move(unit), rel_tol, abs_tol});
}

void Table::add_row(const std::vector<double>& values) {
  std::vector<std::string> cells;
  cells.reserve(values.size());
  for (double v : values) cells.push_back(format_number(v));
  rows.push_back(std::move(cells));
}

void Table::add_text_row(std::vector<std::string> cells) {
  // The format has no quoting (table.h): a comma or a line break would shift every later cell of
  // the row, so such a cell is refused where it is added, before anything is written.
  for (std::size_t i = 0; i < cells.size(); ++i)
    if (cells[i].find_first_of(",\n\r") != std::string::npos)
      throw InvalidParameter("table cell \"" + cells[i] + "\" (row " + std::to_string(rows.size() + 1) + ", column " +
                             (i < columns.size() ? columns[i].name : std::to_string(i + 1)) +
                             "): must not contain a comma or a line break");
  rows.push_back(std::move(cells));
}

void Table::set_meta(const std::string& key, const std::string& value) {
  for (auto& kv : meta)
    if (kv.first == key) {
      kv.second = value;
      return;
    }
  meta.emplace_back(key, value);
}

std::string Table::meta_value(const std::string& key) const {
  for (const auto& kv : meta)
    if (kv.first == key) return kv.second;
  return "";
}

int Table::column_index(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i].name == name) return static_cast<int>(i);
  return -1;
}

std::vector<double> Table::numeric_column(const std::string& name) const {
  const int c = column_index(name);
  if (c < 0) throw InvalidParameter("table column '" + name + "': not present");
  std::vector<double> out;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    double v = 0;
    if (!parse_double(rows[r][static_cast<std::size_t>(c)], v))
      throw InvalidParameter("table column '" + name + "' row " + std::to_string(r + 1) + " = '" +
                             rows[r][static_cast<std::size_t>(c)] + "': must be a number");
    out.push_back(v);
  }
  return out;
}

void Table::stamp_provenance(const std::string& generator) {
  std::vector<std::pair<std::string, std::string>> rest;
  for (auto& kv : meta)
    if (kv.first != "generator" && kv.first != "commit" && kv.first != "date") rest.push_back(kv);
  meta = {{"generator", generator}, {"commit", build_commit()}, {"date", utc_timestamp()}};
  meta.insert(meta.end(), rest.begin(), rest.end());
}

std::string Table::to_csv() const {
  std::ostringstream os;
  os << "# cohbench-table: 1\n";
  for (const auto& [k, v] : meta) os << "# " << k << ": " << v << "\n";
  for (const auto& c : columns)
    os << "# column: " << c.name << " | unit=" << (c.unit.empty() ? "-" : c.unit)
       << " | rel_tol=" << format_number(c.rel_tol) << " | abs_tol=" << format_number(c.abs_tol) << "\n";
  for (std::size_t i = 0; i < columns.size(); ++i) os << (i ? "," : "") << columns[i].name;
  os << "\n";
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < r.size(); ++i) os << (i ? "," : "") << r[i];
    os << "\n";
  }
  return os.str();
}

Table Table::parse(const std::string& text, const std::string& origin) {
  Table t;
  // A UTF-8 byte-order mark (spreadsheets write one) is dropped, as are CR line ends below:
  // both are accepted (docs/reference-data.md).
  const bool bom = text.size() >= 3 && text.compare(0, 3, "\xEF\xBB\xBF") == 0;
  std::istringstream in(bom ? text.substr(3) : text);
  std::string line;
  int lineno = 0;
  bool have_header = false;
  std::vector<TableColumn> declared;
  auto fail = [&](const std::string& what) {
    throw InvalidParameter(origin + ":" + std::to_string(lineno) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string stripped = trim(line);
    if (stripped.empty()) continue;
    // a line whose first non-blank character is '#' is a header line, indented or not (an
    // indented one read as column names would be written back as a comment)
    if (stripped[0] == '#') {
      const std::string body = trim(stripped.substr(1));
      const auto colon = body.find(':');
      if (colon == std::string::npos) continue;  // free comment
      const std::string key = trim(body.substr(0, colon));
      const std::string value = trim(body.substr(colon + 1));
      if (key == "cohbench-table") continue;
      if (key == "column") {
        auto parts = split(value, '|');
        TableColumn c;
        c.name = parts[0];
        for (std::size_t i = 1; i < parts.size(); ++i) {
          const auto eq = parts[i].find('=');
          if (eq == std::string::npos) fail("column attribute '" + parts[i] + "': expected key=value");
          const std::string k = trim(parts[i].substr(0, eq)), v = trim(parts[i].substr(eq + 1));
          double x = 0;
          if (k == "unit") {
            c.unit = v;
          } else if (k == "rel_tol" || k == "abs_tol") {
            if (!parse_double(v, x) || !(x >= 0)) fail(k + " = '" + v + "': must be a number >= 0");
            (k == "rel_tol" ? c.rel_tol : c.abs_tol) = x;
          } else {
            fail("column attribute '" + k + "': unknown (allowed: unit, rel_tol, abs_tol)");
          }
        }
        declared.push_back(c);
      } else {
        t.meta.emplace_back(key, value);
      }
      continue;
    }
    auto cells = split(line, ',');
    if (!have_header) {
      have_header = true;
      for (const auto& name : cells) {
        // '|' separates the attributes of a "# column:" line, so a name holding one could not be
        // declared (nor written back readably)
        if (name.find('|') != std::string::npos) fail("column name '" + name + "': must not contain '|'");
        TableColumn c{name, "", 0.0, 0.0};
        for (const auto& d : declared)
          if (d.name == name) c = d;
        t.columns.push_back(c);
      }
      for (const auto& d : declared)
        if (t.column_index(d.name) < 0) fail("'# column: " + d.name + "' names no column of the header");
      continue;
    }
    if (cells.size() != t.columns.size())
      fail("row has " + std::to_string(cells.size()) + " cells, header has " + std::to_string(t.columns.size()));
    t.rows.push_back(std::move(cells));
  }
  if (!have_header) throw InvalidParameter(origin + ": no header line (column names) found");
  return t;
}

Table Table::read(const std::filesystem::path& path) { return parse(read_file(path), path.string()); }

void Table::write(const std::filesystem::path& path) const { write_file_atomic(path, to_csv()); }

std::string utc_timestamp() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

CompareResult compare_tables(const Table& cand, const Table& ref) {
  CompareResult res;
  for (const auto& c : ref.columns)
    if (cand.column_index(c.name) < 0) res.structure_errors.push_back("candidate lacks column '" + c.name + "'");
  if (cand.rows.size() != ref.rows.size())
    res.structure_errors.push_back("row count " + std::to_string(cand.rows.size()) + " differs from reference's " +
                                   std::to_string(ref.rows.size()));
  res.structure_ok = res.structure_errors.empty();
  const std::size_t nrows = std::min(cand.rows.size(), ref.rows.size());
  for (std::size_t rc = 0; rc < ref.columns.size(); ++rc) {
    const TableColumn& col = ref.columns[rc];
    const int cc = cand.column_index(col.name);
    if (cc < 0) continue;
    CellExcess worst;
    worst.ratio = -1;
    for (std::size_t r = 0; r < nrows; ++r) {
      const std::string& cs = cand.rows[r][static_cast<std::size_t>(cc)];
      const std::string& rs = ref.rows[r][rc];
      CellExcess e;
      e.row = r;
      e.column = col.name;
      e.candidate = cs;
      e.reference = rs;
      double cv = 0, rv = 0;
      const bool cn = parse_double(cs, cv), rn = parse_double(rs, rv);
      if (cn && rn) {
        e.allowed = std::max(col.rel_tol * std::fabs(rv), col.abs_tol);
        if (std::isnan(cv) || std::isnan(rv)) {
          e.abs_err = (std::isnan(cv) && std::isnan(rv)) ? 0.0 : HUGE_VAL;
          e.ratio = e.abs_err == 0.0 ? 0.0 : HUGE_VAL;
        } else if (cv == rv) {  // covers equal infinities
          e.abs_err = 0;
          e.ratio = 0;
        } else if (std::isinf(cv) || std::isinf(rv)) {
          // an infinity against anything else is out of every tolerance (rel_tol * |inf| would
          // otherwise allow it: inf / inf = NaN compared as inside)
          e.abs_err = HUGE_VAL;
          e.ratio = HUGE_VAL;
        } else {
          e.abs_err = std::fabs(cv - rv);
          e.ratio = e.allowed > 0 ? e.abs_err / e.allowed : HUGE_VAL;
        }
      } else {
        e.abs_err = cs == rs ? 0.0 : HUGE_VAL;
        e.ratio = cs == rs ? 0.0 : HUGE_VAL;
      }
      ++res.cells_compared;
      if (e.ratio > 1.0) res.excesses.push_back(e);
      if (e.ratio > worst.ratio) worst = e;
    }
    if (worst.ratio >= 0) res.worst.push_back(worst);
  }
  std::sort(res.worst.begin(), res.worst.end(), [](const auto& a, const auto& b) { return a.ratio > b.ratio; });
  std::sort(res.excesses.begin(), res.excesses.end(), [](const auto& a, const auto& b) { return a.ratio > b.ratio; });
  return res;
}

}  // namespace cohbench
