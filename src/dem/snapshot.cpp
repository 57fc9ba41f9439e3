// cohbench dem — extended XYZ snapshots (see snapshot.h).
#include "dem/snapshot.h"

#include <array>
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

std::string vtk_polydata(const Snapshot& s, const std::vector<std::uint64_t>& labels,
                         const std::vector<std::uint32_t>& sizes) {
  const std::size_t n = s.size();
  std::string out;
  out.reserve(200 * n + 2048);
  char buf[256];
  auto field = [&](const char* name, double v) {
    std::snprintf(buf, sizeof buf,
                  "      <DataArray type=\"Float64\" Name=\"%s\" NumberOfTuples=\"1\" format=\"ascii\">%.17g</DataArray>\n",
                  name, v);
    out += buf;
  };
  out += "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\">\n  <PolyData>\n";
  out += "    <FieldData>\n";
  field("TIME", s.time_s);
  field("shear_rate_1_s", s.shear_rate_s);
  field("lees_edwards_offset_m", s.offset_m);
  field("box_length_m", s.box_length_m);
  out += "    </FieldData>\n";
  out += "    <Piece NumberOfPoints=\"" + std::to_string(n) + "\" NumberOfVerts=\"" + std::to_string(n) +
         "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  // One DataArray of n tuples; row(p) appends particle p's tuple (without the newline).
  auto array = [&](const char* type, const char* name, int components, auto&& row) {
    out += std::string("        <DataArray type=\"") + type + "\" Name=\"" + name + "\"";
    if (components > 1) out += " NumberOfComponents=\"" + std::to_string(components) + "\"";
    out += " format=\"ascii\">\n";
    for (std::size_t p = 0; p < n; ++p) {
      row(p);
      out += '\n';
    }
    out += "        </DataArray>\n";
  };
  auto vec3 = [&](const std::array<double, 3>& v) {
    std::snprintf(buf, sizeof buf, "%.9e %.9e %.9e", v[0], v[1], v[2]);
    out += buf;
  };
  out += "      <PointData Scalars=\"radius_m\" Vectors=\"velocity_m_s\">\n";
  array("Float64", "velocity_m_s", 3, [&](std::size_t p) { vec3(s.velocity_m_s[p]); });
  array("Float64", "radius_m", 1, [&](std::size_t p) {
    std::snprintf(buf, sizeof buf, "%.6e", s.radius_m[p]);
    out += buf;
  });
  array("Int64", "agglomerate", 1,
        [&](std::size_t p) { out += std::to_string(labels.empty() ? -1LL : static_cast<long long>(labels[p])); });
  array("UInt32", "agglomerate_size", 1, [&](std::size_t p) { out += std::to_string(sizes.empty() ? 1u : sizes[p]); });
  out += "      </PointData>\n      <Points>\n";
  array("Float64", "position_m", 3, [&](std::size_t p) { vec3(s.position_m[p]); });
  out += "      </Points>\n      <Verts>\n";
  array("Int64", "connectivity", 1, [&](std::size_t p) { out += std::to_string(p); });
  array("Int64", "offsets", 1, [&](std::size_t p) { out += std::to_string(p + 1); });
  out += "      </Verts>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  return out;
}

std::string paraview_collection(const std::vector<CollectionEntry>& entries) {
  std::string out = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\">\n  <Collection>\n";
  char buf[512];
  for (const auto& e : entries) {
    std::snprintf(buf, sizeof buf, "    <DataSet timestep=\"%.17g\" part=\"0\" file=\"%s\"/>\n", e.time_s, e.file.c_str());
    out += buf;
  }
  out += "  </Collection>\n</VTKFile>\n";
  return out;
}

void write_extended_xyz(const std::filesystem::path& path, const Snapshot& s,
                        const std::vector<std::uint64_t>& labels, const std::vector<std::uint32_t>& sizes) {
  write_file_atomic(path, extended_xyz(s, labels, sizes));
}

}  // namespace cohbench::dem
