#!/usr/bin/env python3
"""An independent pair loop (standard-library Python) for reference-data/dem-lees-edwards-forces.csv:
it reads the configuration (positions, velocities, radii, masses, offsets; the box side and shear
rate from the '# inputs:' header line) and sums every pair force by brute force over the nearest
Lees-Edwards image, then writes the whole table back with its own forces and accelerations:

    python3 docs/examples/dem_pair_loop.py reference-data/dem-lees-edwards-forces.csv > mine.csv
    ./cohbench compare mine.csv reference-data/dem-lees-edwards-forces.csv

Pair law (Kellogg et al. 2023, Table 2 with the ERRATA; Eqs. 2-7 through capillary_bridge.py):
  r_ij = r_i - r_j to the nearest image: first in y (the image above, y_j + L, is displaced by
  +offset in x and moves with +gamma_dot L in x), then in x and z; n_ij = r_ij/|r_ij|,
  delta = R_i + R_j - |r_ij|, D = -delta;
  in contact: F_n = max(0, (4/3) E_eff sqrt(R_eff) delta^1.5 + c delta^0.25 v_n),
  c = -(2 sqrt(15)/3) sqrt(m_eff E_eff) R_eff^0.25 ln(e)/sqrt(pi^2 + ln^2 e),
  1/E_eff = (1 - nu^2)/E_i + (1 - nu^2)/E_j, v_n = -(v_i - v_j - s gamma_dot L x_hat) . n_ij;
  cohesion: F_n -= F_cap(D) (attractive; F(D_min) for D < D_min, 0 beyond rupture);
  force on i: F_n n_ij.
"""
import csv
import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import capillary_bridge as cap  # noqa: E402

E, NU, E_INT = 10e6, 0.3, 0.97   # Table 1


def pair_force(pi, pj, s, dx, dy, dz, rate, box):
    dist = math.sqrt(dx * dx + dy * dy + dz * dz)
    gap = dist - pi["R"] - pj["R"]
    if gap > cap.D_R:
        return None
    nx, ny, nz = dx / dist, dy / dist, dz / dist
    fn = 0.0
    if gap < 0.0:
        delta = -gap
        e_eff = 1.0 / ((1.0 - NU * NU) / E + (1.0 - NU * NU) / E)
        r_eff = pi["R"] * pj["R"] / (pi["R"] + pj["R"])
        m_eff = pi["m"] * pj["m"] / (pi["m"] + pj["m"])
        le = math.log(E_INT)
        c = -(2.0 * math.sqrt(15.0) / 3.0) * math.sqrt(m_eff * e_eff) * r_eff ** 0.25 * le / math.sqrt(math.pi ** 2 + le * le)
        vn = -((pi["vx"] - pj["vx"] - s * rate * box) * nx + (pi["vy"] - pj["vy"]) * ny + (pi["vz"] - pj["vz"]) * nz)
        fn = max(0.0, 4.0 / 3.0 * e_eff * math.sqrt(r_eff) * delta ** 1.5 + c * delta ** 0.25 * vn)
    fn -= cap.force(gap)
    return fn * nx, fn * ny, fn * nz


def main(reference):
    lines = open(reference).read().splitlines()
    inputs = next(l for l in lines if l.startswith("# inputs:"))
    box = float(re.search(r"L = ([0-9.e+-]+) m", inputs).group(1))
    rate = float(re.search(r"gamma_dot = ([0-9.e+-]+) 1/s", inputs).group(1))
    rows = list(csv.reader(l for l in lines if not l.startswith("#")))
    head, data = rows[0], rows[1:]
    col = {name: k for k, name in enumerate(head)}
    out = csv.writer(sys.stdout, lineterminator="\n")
    out.writerow(head)
    half = 0.5 * box
    for key in dict.fromkeys(r[0] for r in data):   # offsets in file order
        block = [r for r in data if r[0] == key]
        off = float(block[0][col["offset_m"]])
        ps = [{"x": float(r[col["x_m"]]), "y": float(r[col["y_m"]]), "z": float(r[col["z_m"]]),
               "vx": float(r[col["vx_m_s"]]), "vy": float(r[col["vy_m_s"]]), "vz": float(r[col["vz_m_s"]]),
               "R": float(r[col["radius_m"]]), "m": float(r[col["mass_kg"]])} for r in block]
        for i, pi in enumerate(ps):
            f = [0.0, 0.0, 0.0]
            for j, pj in enumerate(ps):
                if i == j:
                    continue
                dx, dy, dz, s = pi["x"] - pj["x"], pi["y"] - pj["y"], pi["z"] - pj["z"], 0
                if dy > half:
                    dy, dx, s = dy - box, dx - off, 1
                elif dy < -half:
                    dy, dx, s = dy + box, dx + off, -1
                dx -= box * round(dx / box)
                dz -= box * round(dz / box)
                fij = pair_force(pi, pj, s, dx, dy, dz, rate, box)
                if fij is not None:
                    f = [a + b for a, b in zip(f, fij)]
            row = list(block[i])
            for k, name in enumerate(("fx_N", "fy_N", "fz_N")):
                row[col[name]] = repr(f[k])
            for k, name in enumerate(("ax_m_s2", "ay_m_s2", "az_m_s2")):
                row[col[name]] = repr(f[k] / pi["m"])
            out.writerow(row)


if __name__ == "__main__":
    main(sys.argv[1])
