// cohbench dem — opt-in particle snapshots in extended XYZ (read by OVITO and ParaView).
//
// Model card
//   Format: extended XYZ [OVITO manual, "XYZ file reader"; ASE extxyz]: line 1 the particle count,
//     line 2 `Lattice="L 0 0 0 L 0 0 0 L" Properties=species:S:1:pos:R:3:velo:R:3:radius:R:1:
//     agglomerate:I:1:agglomerate_size:I:1 Time=t shear_rate=... lees_edwards_offset=... pbc="T T T"`,
//     then one line per particle. Positions are wrapped into [0, L)^3 (the Lees–Edwards offset is
//     stated in the header; the cell itself is drawn unsheared). agglomerate = persistent label.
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

/// Writes extended_xyz(...) atomically to `path`.
void write_extended_xyz(const std::filesystem::path& path, const Snapshot& s,
                        const std::vector<std::uint64_t>& labels, const std::vector<std::uint32_t>& sizes);

}  // namespace cohbench::dem
