// The measurement behind docs/results/ext-002-bias-2026-12-24.md: the elastic gas of V-EXT-002
// (dem::run_gas, e = 1, eps 0.1, 64 um) per replicate, its collision count against Eq. (17)
// (omega = 2 n^2 d^2 g0 sqrt(pi theta), Lebowitz g0, like pairs once) in three pairings:
// the tracker's (1,1) collisions with N/V, the same with the singlets' n_1 and theta_1, and all
// tracked collisions with N/V; and the engine's raw contact onsets with N/V.
// Build (after `ninja -C build/release cohbench`):
//   g++ -O2 -std=c++20 -fopenmp -DCOHBENCH_HAVE_OPENMP=1 -Isrc -isystem /usr/include/eigen3 \
//       docs/results/ext-002-bias/gas_variants.cpp build/release/libcohbench.a -lgsl -lgslcblas -o gas_variants
// Run: ./gas_variants N duration_s warmup_s replicates seed0 track [steps_per_contact_time [E_pa]]
//   e.g. ./gas_variants 471 0.02 0 5 20230915 1   (V-EXT-002's default depth and seeds)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include "dem/gas_runs.h"
#include "kinetic/radial_distribution.h"
using namespace cohbench;
int main(int argc, char** argv) {
  int N = std::atoi(argv[1]); double dur = std::atof(argv[2]); double warm = std::atof(argv[3]);
  int reps = std::atoi(argv[4]); int seed0 = std::atoi(argv[5]); int track = std::atoi(argv[6]);
  double spt = argc > 7 ? std::atof(argv[7]) : 50.0;
  double so=0, sp=0, st=0, s_old=0, s_new_pred=0, s_all=0;
  for (int k = 0; k < reps; ++k) {
    dem::GasRunSpec spec; spec.particles = N; spec.restitution = 1.0; spec.theta0_m2_s2 = 1e-2;
    spec.duration_s = dur; spec.warmup_s = warm; spec.samples = 100; spec.threads = 1; spec.track_collisions = track;
    spec.steps_per_contact_time = spt; if (argc > 8) spec.youngs_modulus_pa = std::atof(argv[8]);
    spec.seed = seed0 + k;
    auto r = dem::run_gas(spec, nullptr);
    double d = spec.diameter_m, n = r.number_density_m3, V = std::pow(r.box_length_m, 3);
    double gpy = kinetic::lebowitz_g0({d}, {0.1}, 0, 0);
    double pred = 2*n*n*d*d*gpy*std::sqrt(M_PI*r.mean_theta_m2_s2)*V*dur;
    double n1 = r.mean_singlet_number_density_m3, th1 = r.mean_singlet_theta_m2_s2;
    double pred1 = 2*n1*n1*d*d*gpy*std::sqrt(M_PI*th1)*V*dur;
    s_old += r.tracked_collisions; s_new_pred += pred1; s_all += r.tracked_collisions + r.tracked_with_clusters;
    std::printf("  n1/n %.4f th1/th %.4f ", n1/n, th1/r.mean_theta_m2_s2);
    std::printf("seed %d onsets %.0f tracked %.0f theta0 %.5f mean_theta %.5f ratio_PY %.4f\n", (int)spec.seed, r.collisions_total, r.tracked_collisions, r.theta0_sampled_m2_s2, r.mean_theta_m2_s2, r.collisions_total/pred);
    so += r.collisions_total; sp += pred; st += r.tracked_collisions;
  }
  std::printf("VARIANTS ratio (tracked 1-1, N/V) %.4f d %.4f | (tracked 1-1, n_1, th_1) %.4f d %.4f | (all tracked, N/V) %.4f d %.4f\n", s_old/sp, std::sqrt(s_old/sp), s_old/s_new_pred, std::sqrt(s_old/s_new_pred), s_all/sp, std::sqrt(s_all/sp));
  std::printf("TOTAL onsets/rep %.1f tracked/rep %.1f ratio_PY %.4f d/d %.4f\n", so/reps, st/reps, so/sp, std::sqrt(so/sp));
}
