#!/usr/bin/env python3
"""An independent implementation of the capillary bridge of Kellogg et al. (2023), Eqs. (2)-(7)
with Table 1 and Table 2 (asperity radius r_s), in the ERRATA reading R_o = r_s, written from the
paper (standard library only). Run as a program it reads the D grid (the input columns) of
reference-data/capillary-bridge-force.csv and writes its own F, beta, a1, a2:

    python3 docs/examples/capillary_bridge.py reference-data/capillary-bridge-force.csv > mine.csv
    ./cohbench compare mine.csv reference-data/capillary-bridge-force.csv

Imported, it is the cohesion law of docs/examples/dem_pair_loop.py.

Model (SI): dp = -rho_l R_g T ln(RH) (Eq. 4) = sigma (1/a1 - 1/a2) (Eq. 5) with
a1 = r_s[(1 + x) sec(beta) - 1] (Eq. 6), a2 = r_s[(1 + x) tan(beta) - (1 + x) sec(beta) + 1] (Eq. 7),
x = D/(2 r_s). For fixed beta, Eq. (5) is a quadratic in x, written here in a form without
cancellation (sec - 1 = 2 sin^2(beta/2)/cos(beta)); its smaller root with a1, a2 > 0 is the
meniscus. D(beta) rises to a maximum D_r (rupture; golden-section search) and falls again; for
D_min <= D <= D_r the meniscus is on the large-beta branch (bisection). F = 2 pi a2 sigma +
pi a2^2 dp (Eq. 2); F(D) = F(D_min) for D < D_min (Eq. 3); F = 0 for D > D_r.
"""
import csv
import math
import sys

SIGMA, RH, TEMP, RHO_L, R_G = 72e-3, 0.1, 300.0, 5.56e4, 8.314   # Table 1
LAMBDA_S, RMS_S, K1, D_MIN = 369e-9, 2.411e-9, 1.817, 0.15e-9    # Table 1
DP = -RHO_L * R_G * TEMP * math.log(RH)                          # Eq. (4) [Pa]
KELVIN = SIGMA / DP                                              # [m]
R_S = LAMBDA_S ** 2 / (32.0 * K1 * RMS_S)                        # Table 2 [m]


def geometry(beta):
    """(D, a1, a2) of the meniscus at half-filling angle beta (Eqs. 5-7)."""
    c, s = math.cos(beta), math.sin(beta)
    sec, tan = 1.0 / c, s / c
    sec_m1 = 2.0 * math.sin(0.5 * beta) ** 2 / c   # sec - 1
    t_s_1 = tan - sec_m1                           # tan - sec + 1
    # r_s sec(tan - sec) x^2 + b x + c0 = 0 (Eq. 5 times a1 a2 / r_s, with u = 1 + x)
    a = R_S * sec * (tan - sec)
    b = 2.0 * a + (2.0 * sec - tan) * (R_S + KELVIN)
    c0 = R_S * sec_m1 * t_s_1 + KELVIN * (2.0 * sec_m1 - tan)
    q = -0.5 * (b + math.copysign(math.sqrt(b * b - 4.0 * a * c0), b))
    for x in sorted([q / a, c0 / q]):
        a1 = R_S * (sec_m1 + x * sec)
        a2 = R_S * (t_s_1 - x * (sec - tan))
        if a1 > 0 and a2 > 0:
            return 2.0 * R_S * x, a1, a2
    raise ValueError("no meniscus at beta = %r" % beta)


def _golden_max(f, lo, hi):
    g = (math.sqrt(5.0) - 1.0) / 2.0
    c, d = hi - g * (hi - lo), lo + g * (hi - lo)
    fc, fd = f(c), f(d)
    for _ in range(300):
        if fc > fd:
            hi, d, fd = d, c, fc
            c = hi - g * (hi - lo)
            fc = f(c)
        else:
            lo, c, fc = c, d, fd
            d = lo + g * (hi - lo)
            fd = f(d)
    return 0.5 * (lo + hi)


BETA_R = _golden_max(lambda beta: geometry(beta)[0], 1e-6, 0.5)
D_R = geometry(BETA_R)[0]   # rupture distance [m]


def solve(d):
    """beta on the large-beta branch with D(beta) = d, D_min <= d <= D_r (bisection)."""
    lo = hi = BETA_R
    while geometry(hi)[0] > d:
        hi *= 1.5
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if mid in (lo, hi):
            break
        if geometry(mid)[0] > d:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def force(d):
    """Attractive force magnitude F(D) [N] at surface gap D [m] (Eqs. 2-3)."""
    if d > D_R:
        return 0.0
    _, _, a2 = geometry(solve(max(d, D_MIN)))
    return 2.0 * math.pi * a2 * SIGMA + math.pi * a2 * a2 * DP


def main(reference):
    rows = list(csv.reader(l for l in open(reference) if not l.startswith("#")))
    head = rows[0]
    out = csv.writer(sys.stdout, lineterminator="\n")
    out.writerow(["D_m", "D_over_D_r", "region", "F_N", "beta_rad", "a1_m", "a2_m"])
    for r in rows[1:]:
        d = float(r[head.index("D_m")])
        if d < D_MIN:
            region, geo = "plateau", None
        elif d > D_R:
            region, geo = "ruptured", None
        else:
            beta = solve(d)
            region, geo = "bridge", (beta,) + geometry(beta)[1:]
        cells = [repr(x) for x in geo] if geo else ["nan"] * 3
        out.writerow([r[head.index("D_m")], r[head.index("D_over_D_r")], region, repr(force(d))] + cells)


if __name__ == "__main__":
    main(sys.argv[1])
