// cohbench figure4 — private to src/figure4: what run.cpp takes from points.cpp (the DEM and
// continuum points and their comparison), explain.cpp (the explanation study) and report.cpp (the
// outputs). Callers outside src/figure4 use figure4.h.
#pragma once
#include <filesystem>
#include <limits>
#include <vector>

#include "continuum/inputs_table.h"
#include "continuum/riser_solver.h"
#include "figure4/figure4.h"
#include "scene/scene.h"

namespace cohbench::figure4::detail {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Eqs. (17)-(19), (26) at the DEM's own state against its own collisions (CollisionCheck).
/// d1_m: the singlet diameter [m]; eps_s: the runs' total solids fraction.
std::vector<CollisionCheck> collision_checks(const DemPoint& d, const ContinuumPoint& cont,
                                             const continuum::ContinuumInputs& in, double d1_m, double eps_s);

/// The DEM point of one eps_s from its finished runs (dirs: one per replicate).
/// rho_eps: rho_s eps_s of the runs (the spec's eps_s after rounding N, as their J uses) [kg/m^3].
DemPoint dem_point(double eps, const std::vector<std::filesystem::path>& dirs, int sizes, int blocks, double target,
                   double rho_eps);

/// The continuum point of one solve; rho_s [kg/m^3], target: the gas velocity of the frame [m/s].
ContinuumPoint continuum_point(const continuum::RiserResult& r, double rho_s, double target);

/// The metrics of figure4.h (ratios, relative error, inside the DEM interval) of d and c.
Point compare(DemPoint d, ContinuumPoint c);

/// The explanation study: the continuum's open choices and the inputs' intervals against the DEM
/// points already in res (S sizes; base: the continuum's solves at eps, which start the study's).
void explain(Result& res, const scene::Scene& riser_scene, const continuum::ContinuumInputs& in,
             const std::filesystem::path& inputs, const std::vector<double>& eps, const Options& opt, int S,
             const std::vector<continuum::RiserResult>& base);

/// run()'s outputs in opt.out_dir (atomic writes; provenance names the command and inputs).
void write_outputs(const Result& res, const Options& opt, const std::filesystem::path& inputs);

}  // namespace cohbench::figure4::detail
