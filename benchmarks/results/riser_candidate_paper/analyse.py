#!/usr/bin/env python3
"""The candidate gas defaults at paper scale against the committed full-depth Figure 4 table.

Reads the *.stats.json beside this script (riser-dem summaries) and figure4-dem-old-defaults.csv
(reference-data/figure4-dem.csv as it was before the switch of 2026-12-21: the old
defaults, one replicate per eps_s) and prints the table of README.md: phi_1, phi_2,
slip_1, theta_1, the bin-local theta and J_all per run, then the candidate/old ratios per eps_s.
Run from anywhere: python3 benchmarks/results/riser_candidate_paper/analyse.py
"""
import csv
import json
import math
import pathlib

here = pathlib.Path(__file__).resolve().parent
rows = [r for r in csv.DictReader(l for l in open(here / "figure4-dem-old-defaults.csv") if not l.startswith("#"))]
old = {float(r["eps_s"]): r for r in rows}


def load(name):
    p = here / name
    return json.load(open(p)) if p.exists() else None


def line(label, s):
    return (f"| | {label} | {s['phi'][0]:.4f} +- {s['phi_stderr'][0]:.4f} | {s['phi'][1]:.4f} | "
            f"{s['slip_velocity_m_s'][0]:.4f} +- {s['slip_velocity_stderr_m_s'][0]:.4f} | "
            f"{s['theta_m2_s2'][0]:.3e} +- {s['theta_stderr_m2_s2'][0]:.1e} | {s['theta_local_m2_s2']:.2e} | "
            f"{s['total_entrainment_all_kg_m2_s']:.3f} +- {s['total_entrainment_all_stderr_kg_m2_s']:.3f} |")


print("| eps_s (N) | run | phi_1 | phi_2 | slip_1 [m/s] | theta_1 [m^2/s^2] | theta_local [m^2/s^2] | J_all [kg/(m^2 s)] |")
print("|---|---|---|---|---|---|---|---|")
ratios = {"theta_1": [], "phi_2": [], "slip_1": [], "J_all": []}
for e in ["0.0075", "0.01", "0.0125", "0.015", "0.0175", "0.02"]:
    r = old[float(e)]
    print(f"| {e} ({int(r['particles']):,}) | old defaults r0 (figure4-dem-old-defaults.csv) | {float(r['phi_1']):.4f} "
          f"[{float(r['phi_1_lo']):.4f}, {float(r['phi_1_hi']):.4f}] | {float(r['phi_2']):.4f} | {float(r['slip_1_m_s']):.4f} | "
          f"{float(r['theta_1_m2_s2']):.3e} | {float(r['theta_local_m2_s2']):.2e} | {float(r['J_total_kg_m2_s']):.3f} |")
    s = load(f"{e}-candidate-r0.stats.json")
    if s is None:
        continue
    print(line("candidate r0", s))
    for label, name in (("old defaults r1", f"{e}-old-r1.stats.json"), ("candidate r1", f"{e}-candidate-r1.stats.json")):
        if load(name):
            print(line(label, load(name)))
    ratios["theta_1"].append(s["theta_m2_s2"][0] / float(r["theta_1_m2_s2"]))
    ratios["phi_2"].append(s["phi"][1] / float(r["phi_2"]))
    ratios["slip_1"].append(s["slip_velocity_m_s"][0] / float(r["slip_1_m_s"]))
    ratios["J_all"].append(s["total_entrainment_all_kg_m2_s"] / float(r["J_total_kg_m2_s"]))
print()
print("candidate r0 / old r0 per eps_s (mean +- standard error over eps_s):")
for k, v in ratios.items():
    m = sum(v) / len(v)
    sd = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1))
    print(f"  {k}: " + " ".join(f"{x:.3f}" for x in v) + f"  mean {m:.3f} +- {sd / math.sqrt(len(v)):.3f}")
