// cohbench dem — extended XYZ snapshots (see snapshot.h).
#include "dem/snapshot.h"

#include <cstdio>

#include "core/atomic_file.h"
#include "core/validate.h"

namespace cohbench::dem {

std::string extended_xyz(const Snapshot& s, const std::vector<std::uint64_t>& labels,
                         const std::vector<std::uint32_t>& sizes) {
  const std::size_t n = s.size();
  std::string out = std::to_string(n) + "\n";
  const std::string L = format_number(s.box_length_m);
  out += "Lattice=\"" + L + " 0 0 0 " + L + " 0 0 0 " + L +
         "\" Properties=species:S:1:pos:R:3:velo:R:3:radius:R:1:agglomerate:I:1:agglomerate_size:I:1 Time=" +
         format_number(s.time_s) + " shear_rate=" + format_number(s.shear_rate_s) +
         " lees_edwards_offset=" + format_number(s.offset_m) + " pbc=\"T T T\"\n";
  char buf[512];
  for (std::size_t p = 0; p < n; ++p) {
    const long long lab = labels.empty() ? -1 : static_cast<long long>(labels[p]);
    const unsigned sz = sizes.empty() ? 1u : sizes[p];
    const auto& r = s.position_m[p];
    const auto& v = s.velocity_m_s[p];
    std::snprintf(buf, sizeof buf, "P %.9e %.9e %.9e %.9e %.9e %.9e %.6e %lld %u\n", r[0], r[1], r[2], v[0], v[1], v[2],
                  s.radius_m[p], lab, sz);
    out += buf;
  }
  return out;
}

void write_extended_xyz(const std::filesystem::path& path, const Snapshot& s,
                        const std::vector<std::uint64_t>& labels, const std::vector<std::uint32_t>& sizes) {
  write_file_atomic(path, extended_xyz(s, labels, sizes));
}

}  // namespace cohbench::dem
