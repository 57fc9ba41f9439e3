// cohbench extraction — reader of the per-replicate statistics of `cohbench shear`.
//
// Model card
//   What: the typed, validated in-memory form of one replicate's `stats.json` (format
//         `cohbench-shear-stats/1`, the contract in docs/shear-statistics.md) — the DEM event counts
//         and time-averaged state per shear interval that Sec. 2.1.3 of [Kellogg2023] extracts from.
//   References: [Kellogg2023, Sec. 2.1.3]; format: docs/shear-statistics.md.
//   Units: SI throughout. θ = T/m in m^2/s^2 (docs/conventions.md), number densities in 1/m^3,
//          exposure (sampled time x box volume) in m^3 s, so counts / exposure = events / (m^3 s).
//   Sizes: 1-based in the file; in the C++ vectors below index i-1. Pairs i <= j <= S, stored
//          densely by pair_index(i, j, S).
//   A missing per-size θ (JSON null: no agglomerate of that size present) is stored as NaN.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/json.h"

namespace cohbench::extraction {

/// The format identifier this reader accepts (docs/shear-statistics.md).
inline constexpr const char* kShearStatsFormat = "cohbench-shear-stats/1";

/// Number of unordered pairs i <= j over S sizes: S(S+1)/2.
constexpr int pair_count(int sizes) { return sizes * (sizes + 1) / 2; }
/// Dense 0-based index of pair (i, j), 1 <= i <= j <= S (row-major over the upper triangle).
constexpr int pair_index(int i, int j, int sizes) { return (i - 1) * sizes - (i - 1) * (i - 2) / 2 + (j - i); }

/// Outcome counts of the collision episodes of one pair that started in one interval.
struct PairCounts {
  double collisions = 0;      ///< agglomerations + breakages + rebounds [-]
  double agglomerations = 0;  ///< episodes that ended stuck [-]
  double breakages = 0;       ///< episodes that ended in breakage [-]
  double rebounds = 0;        ///< episodes that ended apart with the bodies intact [-]
  double interrupted = 0;     ///< episodes cut by the interval end (excluded from collisions) [-]
};

/// Daughter distribution counts (of one replicate, or of one of its intervals).
struct DaughterCounts {
  double breakages = 0;     ///< breakage events counted for the daughter distribution [-]
  double singlet_only = 0;  ///< of these, the ones whose fragments were all singlets [-]
  bool has_exchanges = false;  ///< `exchanges` recorded (runs from ff09e49 on)
  double exchanges = 0;     ///< of these, the ones that ended in the two incoming sizes (member swap) [-]
};

/// One shear interval of one replicate (a constant shear rate).
struct IntervalStats {
  int index = 0;
  double shear_rate_s = 0;          ///< γ̇ [1/s]
  double t_start_s = 0, t_end_s = 0;
  double sampled_time_s = 0;        ///< time over which averages and counts were taken [s]
  double exposure_m3_s = 0;         ///< sampled_time_s x box volume [m^3 s]
  double theta_particle_m2_s2 = 0;  ///< particle-level θ, time average [m^2/s^2]
  std::vector<double> theta_by_size_m2_s2;     ///< θ_i of agglomerate centres of mass; NaN if absent
  std::vector<double> number_density_m3;       ///< time-averaged n_i [1/m^3]
  std::vector<PairCounts> pairs;               ///< dense, pair_index(i, j, S)
  /// Per-interval daughters (breakages that started in the interval) and time-averaged fraction
  /// of particles in bodies > S [-]; absent in runs made before they were recorded.
  bool has_daughters = false;
  DaughterCounts daughters;
  double fraction_particles_above_S = 0;
  /// Normal impact speeds of the singlet-singlet collisions that started in the interval: counts
  /// per bin of width impact_bin_m_s from 0 (empty in runs made before they were recorded).
  std::vector<double> impact_11_counts;
  double impact_bin_m_s = 0;
};


/// One replicate (one `cohbench shear` run).
struct ReplicateStats {
  std::string source;            ///< file it was read from (provenance)
  std::string commit, date;
  /// stats.json `temperature_frame` ("measured_profile", docs/conventions.md) and `collision_definition`
  /// ("every-onset"); read from files written before them as "imposed_profile" /
  /// "episodes+quarantine"; empty for replicates not read from a file (synthetic).
  std::string temperature_frame, collision_definition;
  std::uint64_t seed = 0;
  int replicate = 0;
  int sizes = 0;                 ///< S
  int particles = 0;
  double box_volume_m3 = 0;
  double particle_mass_kg = 0;   ///< m_1 [kg]
  double particle_diameter_m = 0;  ///< d_1 [m]
  std::vector<IntervalStats> intervals;
  DaughterCounts daughters;
  double fraction_particles_above_S = 0;  ///< time-averaged fraction of particles in bodies > S [-]
  Json scene;                    ///< the effective scene as written (may be empty)
};

/// Parses a stats.json document. `origin` names it in error messages. Throws InvalidParameter
/// naming the origin, the key and the problem for a wrong format, missing keys, negative counts,
/// collisions != agglomerations + breakages + rebounds, or a pair outside 1 <= i <= j <= S.
ReplicateStats parse_replicate_stats(const Json& doc, const std::string& origin);
/// Reads RUN_DIR/stats.json (or the file itself if `path` is a file).
ReplicateStats read_replicate_stats(const std::filesystem::path& path);

/// Checks that replicates can be merged: same S, d_1, m_1 and box volume (relative 1e-12), and
/// distinct (seed, replicate) pairs. Throws InvalidParameter naming the offending files.
void check_mergeable(const std::vector<ReplicateStats>& reps);

}  // namespace cohbench::extraction
