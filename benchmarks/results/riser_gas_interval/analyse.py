#!/usr/bin/env python3
"""Replicate statistics of the reduced-box riser runs: per setting the mean of phi_1,
slip_1, theta_1 and J_all over the replicates with the standard error of that mean, the replicate
standard deviation of phi_1, and two distribution-free comparisons with the defaults: a permutation
test of the difference of the means and one of the ratio of the absolute deviations from the
group medians (Brown-Forsythe's statistic; robust when a few replicates grow a large agglomerate
and phi_1 is not normal). Run from the repository root:
    python3 benchmarks/results/riser_gas_interval/analyse.py
"""
import glob, json, os, random, statistics as st

R = "benchmarks/results/"
SETS = [  # (name, files): replicate R of each setting starts from the same positions
    ("defaults (heun)", [R + "riser_gas_step/0.0075-default.stats.json", R + "riser_gas_step/0.0075-default-r1.stats.json",
                         R + "riser_gas_step/0.0075-default-r2.stats.json"] +
     sorted(glob.glob(R + "riser_gas_scheme/0.0075-default-r*.stats.json")) +
     sorted(glob.glob(R + "riser_gas_interval/0.0075-default-r*.stats.json"), key=lambda f: int(f.split("-r")[-1].split(".")[0]))),
    ("half step (gas_step_fraction 0.45)", sorted(glob.glob(R + "riser_gas_interval/0.0075-half-r*.stats.json"))),
    ("heun_incremental", [R + "riser_gas_scheme/0.0075-inc.stats.json", R + "riser_gas_scheme/0.0075-inc-r1.stats.json",
                          R + "riser_gas_scheme/0.0075-inc-r2.stats.json"]),
    ("longer step (heun)", [R + "riser_gas_step/0.0075-fast.stats.json", R + "riser_gas_step/0.0075-fast-r1.stats.json",
                            R + "riser_gas_step/0.0075-fast-r2.stats.json"]),
    ("heun_incremental + longer step", [R + "riser_gas_scheme/0.0075-incfast.stats.json"] +
     [R + "riser_gas_scheme/0.0075-incfast-r%d.stats.json" % r for r in range(1, 6)]),
    ("heun_incremental + longer step, M = 2", sorted(glob.glob(R + "riser_gas_interval/0.0075-incfast-m2-r*.stats.json"))),
]


def first(d, k):
    v = d[k]
    return v[0] if isinstance(v, list) else v


def bf(x):  # absolute deviations from the median
    m = st.median(x)
    return [abs(v - m) for v in x]


def perm_p(a, b, stat, n=20000, seed=1):
    """Two-sided Monte Carlo permutation p-value of stat(a, b) (label exchange)."""
    rng = random.Random(seed)
    obs = abs(stat(a, b))
    pool = a + b
    hits = 0
    for _ in range(n):
        rng.shuffle(pool)
        if abs(stat(pool[:len(a)], pool[len(a):])) >= obs - 1e-15:
            hits += 1
    return (hits + 1) / (n + 1)


def main():
    base = None
    print("| setting | replicates | phi_1 per replicate | phi_1 | sd(phi_1) | slip_1 [m/s] | theta_1 [m^2/s^2] | J_all [kg/(m^2 s)] | "
          "p (mean phi_1 = defaults') | p (scatter = defaults') |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for name, files in SETS:
        files = [f for f in files if os.path.exists(f)]
        if len(files) < 2:
            continue
        ds = [json.load(open(f)) for f in files]
        p1 = [first(d, "phi") for d in ds]
        cols = []
        for k, fmt in (("phi", "%.4f +- %.4f"), ("slip_velocity_m_s", "%.4f +- %.4f"), ("theta_m2_s2", "%.3e +- %.1e"),
                       ("total_entrainment_all_kg_m2_s", "%.3f +- %.3f")):
            v = [first(d, k) for d in ds]
            cols.append(fmt % (st.mean(v), st.stdev(v) / len(v) ** 0.5))
        if base is None:
            base = p1
            pm = ps = "-"
        else:
            pm = "%.3f" % perm_p(base, p1, lambda a, b: st.mean(a) - st.mean(b))
            ps = "%.3f" % perm_p(bf(base), bf(p1), lambda a, b: st.mean(a) - st.mean(b))
        print("| %s | %d | %s | %s | %.4f | %s | %s | %s | %s | %s |" % (
            name, len(ds), " ".join("%.3f" % v for v in p1), cols[0], st.stdev(p1), cols[1], cols[2], cols[3], pm, ps))


if __name__ == "__main__":
    main()
