// cohbench dem — opt-in particle snapshots: extended XYZ (OVITO, ASE) and VTK PolyData (ParaView).
//
// Model card
//   Format: extended XYZ [OVITO manual, "XYZ file reader"; ASE extxyz]: line 1 the particle count,
//     line 2 `Lattice="L 0 0 0 L 0 0 0 L" Properties=species:S:1:pos:R:3:velo:R:3:radius:R:1:
//     agglomerate:I:1:agglomerate_size:I:1 Time=t shear_rate=... lees_edwards_offset=... pbc="T T T"`,
//     then one line per particle. Positions are wrapped into [0, L)^3 (the Lees–Edwards offset is
//     stated in the header; the cell itself is drawn unsheared). agglomerate = persistent label.
//   Format vtp [VTK file formats, "XML PolyData"]: ASCII PolyData, one vertex
//     per particle, point data velocity_m_s (3), radius_m, agglomerate, agglomerate_size, field
//     data TIME, shear_rate_1_s, lees_edwards_offset_m, box_length_m; snapshots.pvd (ParaView
//     collection) lists every snap_*.vtp with its time and is rewritten atomically after each one.
//     In ParaView: open snapshots.pvd, Glyph filter, sphere glyphs scaled by radius_m (scale 2).
//   Units: SI (m, m/s, s, 1/s).
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "dem/observe_snapshot.h"

namespace cohbench::dem {

/// The extended-XYZ text of one snapshot. labels[p] = persistent agglomerate label of particle p,
/// sizes[p] = size of its agglomerate (both may be empty: written as -1 / 1).
std::string extended_xyz(const Snapshot& s, const std::vector<std::uint64_t>& labels,
                         const std::vector<std::uint32_t>& sizes);

/// The VTK XML PolyData (.vtp) text of one snapshot (labels, sizes as for extended_xyz).
std::string vtk_polydata(const Snapshot& s, const std::vector<std::uint64_t>& labels,
                         const std::vector<std::uint32_t>& sizes);

/// One entry of a ParaView collection: the file (relative to the .pvd) and its time [s].
struct CollectionEntry {
  std::string file;
  double time_s = 0;
};
/// The ParaView collection (.pvd) text listing `entries` in order.
std::string paraview_collection(const std::vector<CollectionEntry>& entries);

/// Writes extended_xyz(...) atomically to `path`.
void write_extended_xyz(const std::filesystem::path& path, const Snapshot& s,
                        const std::vector<std::uint64_t>& labels, const std::vector<std::uint32_t>& sizes);

}  // namespace cohbench::dem
