#!/usr/bin/env python3
"""cohbench teaching labs (docs/labs/NN-*.md): run every lab's test blocks, compute the instructor
answers from what the commands wrote, and check (or rewrite) the pages and their figures.

    python3 scripts/labs.py --cli build/release/cohbench --check    # what tests/cli/labs.sh runs
    python3 scripts/labs.py --cli build/release/cohbench --update   # rewrite answers + figures

A page marks a ```sh block to run with a line `<!-- lab-test -->` right before it; blocks
without the mark are shown to students but not run here (each says why). The blocks of one page
run in order, with `bash -e -o pipefail`, in a fresh directory that looks like the repository
root: `./cohbench` is the CLI under test and `reference-data/` and `scripts/` (the figure style)
are the repository's.
A line `<!-- figure: figures/NAME.png <- PATH -->` names a figure the commands produce (PATH,
relative to that directory); --update copies it to docs/labs/figures/NAME.png, --check requires
that the commands produced it and that the committed copy exists. The instructor answers sit
between `<!-- answers begin -->` and `<!-- answers end -->`; they are the table this script
computes from the command outputs (answers_labN below), so --check fails if a page's numbers
differ from what the commands give now.
A number that the instructor prose names is followed by a citation `<!-- = KEY -->` (or
`<!-- = KEY:N -->` for N significant figures, default 2): KEY is a quantity the answers function
records with cite() from the same outputs, so --check fails when the prose's number differs from
what the commands give (and --update rewrites it). Every decimal number in the "Expected
answers" prose must carry a citation, except the inputs the page's commands type, constants
listed in PROSE_CONSTANTS and bounds written after ≥, ≤, < or >. Standard library only.
"""
import argparse
import csv
import difflib
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LABS = os.path.join(ROOT, "docs", "labs")
BLOCK_MARK = "<!-- lab-test -->"
FIG_RE = re.compile(r"<!-- figure: (figures/[A-Za-z0-9_.-]+\.png) <- ([A-Za-z0-9_./-]+) -->")
ANS_BEGIN, ANS_END = "<!-- answers begin -->", "<!-- answers end -->"
CITE_RE = re.compile(r"(−?-?\d[\d.]*(?:e[-+]?\d+)?)(\s?)<!-- = ([A-Za-z0-9_]+)(?::(\d))? -->")
DECIMAL_RE = re.compile(r"(?<![\d.\w])\d+\.\d+(?![\d.])")
PROSE_CONSTANTS = {"1.96"}  # the 95 % normal quantile
CITED = {}  # KEY -> number, filled by cite() while one lab's answers are computed


def cite(key, x):
    """Records x under KEY for the prose citations `<!-- = KEY -->`; returns x."""
    CITED[key] = x
    return x


def cite_text(x, digits):
    """x to `digits` significant figures, without an exponent for 1e-5 <= |x| < 1e6."""
    if isinstance(x, str):
        return x
    r = float(f"{x:.{digits}g}")
    if r != 0 and (abs(r) < 1e-5 or abs(r) >= 1e6):
        return f"{r:.{digits}g}"
    t = f"{r:.12f}".rstrip("0").rstrip(".")
    return t


def mutation_caught(text):
    """True if changing the first cited number's last digit makes check_citations fail (the check
    can fail), or if the page cites nothing."""
    m = CITE_RE.search(text)
    if not m:
        return True
    v = m.group(1)
    k = max(i for i, ch in enumerate(v) if ch.isdigit())
    wrong = v[:k] + str((int(v[k]) + 1) % 10) + v[k + 1:]
    return bool(check_citations(text[:m.start(1)] + wrong + text[m.end(1):], False)[1])


def check_citations(text, update):
    """(new text, errors): every cited number equals its recomputed value; every decimal number
    of the "Expected answers" prose is cited."""
    errors = []

    def sub(m):
        key, digits = m.group(3), int(m.group(4) or 2)
        if key not in CITED:
            errors.append(f"citation <!-- = {key} --> names no quantity the answers function cites")
            return m.group(0)
        want = cite_text(CITED[key], digits)
        if m.group(1).replace("−", "-") != want:
            errors.append(f"the prose says {m.group(1)} for {key}; the commands give {want}")
        return want + m.group(2) + m.group(0)[len(m.group(1)) + len(m.group(2)):] if update else m.group(0)

    new = CITE_RE.sub(sub, text)
    inputs = {x for b in blocks(text) for x in DECIMAL_RE.findall(b)}  # values the commands type
    i, j = new.find("Expected answers"), new.find(ANS_BEGIN)
    if i >= 0 and j > i:
        prose = CITE_RE.sub("", new[i:j])
        for m in DECIMAL_RE.finditer(prose):
            before = prose[max(0, m.start() - 2):m.start()]
            if m.group(0) in PROSE_CONSTANTS or m.group(0) in inputs or any(c in before for c in "≥≤<>"):
                continue
            errors.append(f"the instructor prose names {m.group(0)} without a citation <!-- = KEY -->")
    return new, errors


def g(x, digits=3):
    """x to `digits` significant figures (the precision the pages quote)."""
    if x is None:
        return "none"
    if isinstance(x, str):
        return x
    if math.isnan(x):
        return "nan"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return f"{x:.{digits}g}"


def jload(work, rel):
    with open(os.path.join(work, rel)) as f:
        return json.load(f)


def table(work, rel):
    """Rows of a cohbench CSV ('#' lines skipped) as dicts of strings."""
    with open(os.path.join(work, rel)) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def num(s):
    return float(s)


def pair(rows, i, j):
    for r in rows:
        if int(r["i"]) == i and int(r["j"]) == j:
            return r
    raise KeyError(f"pair {i},{j}")


# ---- instructor answers, one function per lab: [(quantity, value string)] ----------------------

def answers_lab1(w):
    out = []
    d = "labs-out/lab1"
    ex = jload(w, f"{d}/exact-D0.json")
    out.append(("rupture distance D_r [m]", g(ex["rupture_distance_m"])))
    out.append(("cohesive energy (Eq. 3 integral) [J]", g(ex["cohesive_energy_J"])))
    out.append(("plateau force F(D_min) [N]", g(ex["plateau_force_N"])))
    out.append(("force at rupture F(D_r) [N]", g(ex["rupture_force_N"])))
    for tag in ("D0", "Dhalf", "D90", "D99", "D999"):
        e = jload(w, f"{d}/exact-{tag}.json")
        p = jload(w, f"{d}/poly-{tag}.json")
        D = e["separation_m"]
        rel = abs(p["surrogate_force_N"] / e["force_N"] - 1)
        out.append((f"D = {g(D)} m: exact F [N]", g(e["force_N"])))
        out.append((f"D = {g(D)} m: polynomial5 relative error", g(rel, 2)))
        out.append((f"D = {g(D)} m: sqrt-chebyshev relative error",
                    g(abs(e["surrogate_force_N"] / e["force_N"] - 1), 2)))
    rows = table(w, f"{d}/verify/V-COH-002/V-COH-002.csv")
    for r in rows:
        if r["kind"] == "polynomial5" or r["order"] in ("4", "12"):
            out.append((f"V-COH-002 {r['kind']} order {r['order']}: max rel. error",
                        g(num(r["max_rel_error"]), 2)))
    ce, cp = jload(w, f"{d}/vcrit-exact.json"), jload(w, f"{d}/vcrit-poly.json")
    vc, vp = ce["critical_velocity_m_s"], cp["critical_velocity_m_s"]
    e0, p0 = jload(w, f"{d}/exact-D0.json"), jload(w, f"{d}/poly-D0.json")
    out.append(("v_crit, exact law [m/s]", g(vc, 4)))
    out.append(("v_crit, polynomial5 [m/s]", g(vp, 4)))
    out.append(("v_crit relative shift with polynomial5", g(cite("vcrit_shift", vp / vc - 1), 2)))
    out.append(("W relative change with polynomial5 (cohesive_energy_J of step 3)",
                g(cite("w_change", cp["cohesive_energy_J"] / ce["cohesive_energy_J"] - 1), 2)))
    out.append(("plateau force F(D_min) relative change with polynomial5",
                g(cite("plateau_change", p0["surrogate_force_N"] / e0["force_N"] - 1), 2)))
    out.append(("D_well (d_well_J, Eq. 25) / W, exact law", g(cite("dwell_over_w", ce["d_well_J"] / ce["cohesive_energy_J"]), 3)))
    out.append(("D_well relative shift with polynomial5", g(cite("dwell_shift", cp["d_well_J"] / ce["d_well_J"] - 1), 2)))
    cite("vcrit_over_w", abs((vp / vc - 1) / (cp["cohesive_energy_J"] / ce["cohesive_energy_J"] - 1)))
    cite("vcrit_over_plateau", (vp / vc - 1) / (p0["surrogate_force_N"] / e0["force_N"] - 1))
    return out


def answers_lab2(w):
    out = []
    d = "labs-out/lab2"
    h = jload(w, f"{d}/hertz.json")
    out.append(("Hertz contact time t_c at 0.01 m/s [s]", g(h["contact_time_s"])))
    out.append(("max overlap at 0.01 m/s [m]", g(h["max_overlap_m"])))
    ref = jload(w, f"{d}/adaptive.json")
    out.append(("adaptive (reference) restitution, damped", g(ref["restitution"], 5)))
    out.append(("adaptive contact time / Hertz t_c", g(ref["contact_time_s"] / h["contact_time_s"], 4)))
    ten = jload(w, f"{d}/adaptive-tensile.json")
    out.append(("adaptive restitution, damping_force = tensile", g(ten["restitution"], 7)))
    out.append(("dt at N = 25 steps per contact time [s]",
                g(jload(w, f"{d}/semi-implicit-euler-25.json")["dt_s"])))
    for integ in ("forward-euler", "semi-implicit-euler", "velocity-verlet"):
        for n in (25, 100, 400):
            c = jload(w, f"{d}/{integ}-{n}.json")
            out.append((f"{integ}, N = {n}: restitution", g(c["restitution"], 5)))
    fe = jload(w, f"{d}/undamped-forward-euler-100.json")
    out.append(("undamped forward Euler N = 100: E_out/E_in",
                g(fe["energy_out_J"] / fe["energy_in_J"], 4)))
    rows = table(w, f"{d}/verify/V-CON-003/V-CON-003.csv")
    last = {}
    for r in rows:  # the observed order between the two finest levels, per scheme
        last[(r["damped"], r["integrator"])] = r
    for (damped, integ), r in sorted(last.items()):
        out.append((f"V-CON-003 {'damped' if damped == '1' else 'undamped'} {integ}: restitution error "
                    f"at N = {r['steps_per_tc']}, observed order",
                    f"{g(num(r['restitution_error']), 2)}, {g(num(r['observed_order']), 2)}"))
    return out


def answers_lab3(w):
    out = []
    d = "labs-out/lab3"
    s = jload(w, f"{d}/le200/summary.json")
    tm = s["granular_temperature_m2_s2"]["mean"]
    ti = s["granular_temperature_imposed_m2_s2"]["mean"]
    out.append(("theta about the measured profile [m^2/s^2]", g(tm)))
    out.append(("its block standard error [m^2/s^2]", g(s["granular_temperature_m2_s2"]["stderr"], 2)))
    out.append(("theta about the imposed profile [m^2/s^2]", g(ti)))
    out.append(("imposed / measured", g(ti / tm, 4)))
    rows = table(w, f"{d}/le200/timeseries.csv")
    late = [r for r in rows if num(r["t_s"]) >= 0.5 * num(rows[-1]["t_s"])]
    gm = sum(num(r["fitted_shear_rate_1_s"]) for r in late) / len(late)
    out.append(("mean fitted shear rate, second half [1/s]", g(cite("fit_rate_late", gm))))
    q = [rows[k * len(rows) // 4:(k + 1) * len(rows) // 4] for k in range(4)]
    qm = [sum(num(r["fitted_shear_rate_1_s"]) for r in part) / len(part) for part in q]
    out.append(("mean fitted shear rate per quarter of the run [1/s]", ", ".join(g(x) for x in qm)))
    cite("fit_rate_min", min(qm)); cite("fit_rate_max", max(qm))
    th0 = num(rows[0]["theta_m2_s2"])
    out.append(("theta(0), first row of timeseries.csv [m^2/s^2]", g(th0)))
    out.append(("theta(0) / second-half mean", g(cite("theta0_over_mean", th0 / tm))))
    cite("sqrt_n_ratio", math.sqrt(s["particles"] / 471))
    s75 = jload(w, f"{d}/le75/summary.json")
    t75 = s75["granular_temperature_m2_s2"]
    out.append(("75 1/s: theta about the measured profile [m^2/s^2]", g(t75["mean"])))
    out.append(("75 1/s: its block standard error [m^2/s^2]", g(t75["stderr"], 2)))
    cite("window_s", s75["window_s"][1] - s75["window_s"][0])
    cite("le75_stderr_pct", 100 * t75["stderr"] / t75["mean"])
    out.append(("theta(75) / theta(200), the two quick runs", g(cite("quick_ratio", t75["mean"] / tm))))
    out.append(("(75/200)^2, Lun's scaling", g(cite("lun_ratio", (75 / 200) ** 2))))
    ens = {g(num(r["shear_rate_1_s"])): num(r["theta_m2_s2"]) for r in table(w, "reference-data/dem-steady-shear.csv")}
    out.append(("theta(75) / theta(200), reference-data/dem-steady-shear.csv (471 particles, 8 replicas)",
                g(cite("ensemble_ratio", ens["75"] / ens["200"]))))
    for r in table(w, f"{d}/verify/V-LE-004/V-LE-004.csv"):
        out.append((f"V-LE-004 at {g(num(r['shear_rate_1_s']))} 1/s: theta_DEM [m^2/s^2]",
                    g(num(r["theta_dem_m2_s2"]))))
        out.append((f"V-LE-004 at {g(num(r['shear_rate_1_s']))} 1/s: theta_Lun [m^2/s^2]",
                    g(num(r["theta_lun_m2_s2"]))))
        out.append((f"V-LE-004 at {g(num(r['shear_rate_1_s']))} 1/s: ratio", g(num(r["ratio"]))))
    return out


def answers_lab4(w):
    out = []
    d = "labs-out/lab4"
    for mode in ("pooled", "per-interval"):
        rows = table(w, f"{d}/{mode}/continuum_inputs.csv")
        r = pair(rows, 1, 1)
        out.append((f"{mode}: singlet-singlet collisions", r["collisions"]))
        out.append((f"{mode}: agglomerations / breakages", f"{r['agglomerations']} / {r['breakages']}"))
        out.append((f"{mode}: d_11 [m] (95 % CI)",
                    f"{g(num(r['d_coll_m']))} ({g(num(r['d_coll_lo_m']))}, {g(num(r['d_coll_hi_m']))})"))
        out.append((f"{mode}: d_11 / d_1", g(num(r["d_coll_m"]) / 64e-6)))
        out.append((f"{mode}: v_a,crit,11 [m/s] ({r['v_a_censor']})", g(num(r["v_a_crit_m_s"]))))
        out.append((f"{mode}: v_b,crit,11 [m/s] ({r['v_b_censor']})", g(num(r["v_b_crit_m_s"]))))
        cens = sum(1 for x in rows if x["censored"] not in ("", "none"))
        out.append((f"{mode}: censored cells of {len(rows)}", str(cens)))
    th = {}
    for k in (0, 1, 2):
        for r in table(w, f"{d}/runs/r{k}/timeseries.csv"):
            th.setdefault(r["shear_rate_1_s"], []).append(num(r["theta_m2_s2"]))
    mean = {k: sum(v) / len(v) for k, v in th.items()}
    rates = sorted(mean, key=num)
    out.append((f"quick runs: mean theta at {rates[-1]} 1/s / at {rates[0]} 1/s",
                g(mean[rates[-1]] / mean[rates[0]])))
    n_quick = jload(w, f"{d}/runs/r0/summary.json")["particles"]
    cite("theta_fit_pct", 100 * 4 / (3 * n_quick))  # the fitted profile's 4/(3N) deficit of theta
    cite("d_shift_pct", 100 * ((1 - 4 / (3 * n_quick)) ** -0.25 - 1))  # d ~ theta^(-1/4)
    rows = table(w, f"{d}/verify/V-EXT-004/V-EXT-004.csv")
    best = min(rows, key=lambda r: abs(num(r["theta_ratio"]) - (200 / 75) ** 2))
    for c, what in (("bias_v_a", "v_a,crit"), ("bias_v_b", "v_b,crit"), ("bias_d", "d_11")):
        out.append((f"V-EXT-004 analytic relative bias of the pooled {what} at theta_hi/theta_lo = "
                    f"{g(num(best['theta_ratio']))}", g(num(best[c]), 3)))
    return out


def phi_row(rows, eps):
    for r in rows:
        if abs(num(r["eps_s"]) - eps) < 1e-12:
            return r
    raise KeyError(eps)


def answers_lab5(w):
    out = []
    d = "labs-out/lab5"
    rows = table(w, f"{d}/sweep/riser_continuum_sweep.csv")
    for eps in (0.0075, 0.02):
        r = phi_row(rows, eps)
        out.append((f"eps_s = {eps}: phi_1 ... phi_5",
                    ", ".join(g(num(r[f"phi_{i}"])) for i in range(1, 6))))
        out.append((f"eps_s = {eps}: theta_1 [m^2/s^2]", g(num(r["theta_1_m2_s2"]))))
    lo, mid, hi = phi_row(rows, 0.0075), phi_row(rows, 0.01), phi_row(rows, 0.0125)
    cite("J_jump", num(hi["J_total_kg_m2_s"]) - num(mid["J_total_kg_m2_s"]))
    cite("J_step_before", num(mid["J_total_kg_m2_s"]) - num(lo["J_total_kg_m2_s"]))
    cite("u1_jump", num(hi["u_1_m_s"]) - num(mid["u_1_m_s"]))
    cite("u1_step_before", num(mid["u_1_m_s"]) - num(lo["u_1_m_s"]))
    for pr in ("11", "12"):
        a, b = jload(w, f"{d}/psi-a-{pr}.json"), jload(w, f"{d}/psi-b-{pr}.json")
        out.append((f"eps_s = 0.0125, pair ({pr[0]},{pr[1]}): sigma2 [m^2/s^2], psi_a, psi_b",
                    f"{g(cite('sigma2_' + pr, a['sigma2']))}, {g(cite('psi_a_' + pr, a['psi_a']))}, "
                    f"{g(cite('psi_b_' + pr, b['psi_b']))}"))
    cite("psi_ratio_12", CITED["psi_b_12"] / CITED["psi_a_12"])
    dl, dd = jload(w, f"{d}/drag-0.01.json"), jload(w, f"{d}/drag-0.0125.json")
    for e, dr in (("0.01", dl), ("0.0125", dd)):
        out.append((f"eps_s = {e}: singlets' Re, drag branch, F", f"{g(dr['re'])}, {dr['branch']}, {g(dr['F'])}"))
    cite("drag_F_dilute", dl["F"]); cite("drag_F_dense", dd["F"])
    cite("drag_jump_pct", 100 * (dd["F"] / dl["F"] - 1))
    st = jload(w, f"{d}/steady.json")
    tr = jload(w, f"{d}/transient.json")
    out.append(("eps_s = 0.0125 direct solve: Newton iterations", str(st["newton_iterations"])))
    out.append(("eps_s = 0.0125 transient: time to steady state [s]", g(tr["time_to_steady_s"])))
    out.append(("max relative difference of phi, steady vs transient",
                g(max(abs(a / b - 1) for a, b in zip(st["phi"], tr["phi"])), 1)))
    out.append(("mass conserved to 1e-12 (transient)",
                "yes" if tr["mass_conservation_error"] <= 1e-12 else "no"))
    for case in ("V-PBE-001", "V-PBE-002", "V-PBE-003"):
        rep = open(os.path.join(w, f"{d}/verify/report.md")).read()
        m = re.search(rf"^\| {case} \|.*\| (PASS|FAIL) \|$", rep, re.M)
        out.append((f"{case} result", m.group(1) if m else "missing"))
    return out


def answers_lab6(w):
    out = []
    d = "labs-out/lab6"
    tabs = {k: table(w, f"{d}/{k}/riser_continuum_sweep.csv") for k in ("sample", "ensemble", "va-hi")}
    va = {k: num(pair(table(w, f"reference-data/{k}-continuum-inputs.csv"), 1, 1)["v_a_crit_m_s"])
          for k in ("sample", "full-ensemble")}
    for k, v in va.items():
        out.append((f"{k} table: v_a,crit,11 [m/s]", g(v)))
    out.append(("(v_a,crit,11 sample / full-ensemble)^2",
                g(cite("va_ratio_sq", (va["sample"] / va["full-ensemble"]) ** 2))))
    for eps in (0.0075, 0.0125, 0.02):
        for k, rows in tabs.items():
            r = phi_row(rows, eps)
            out.append((f"eps_s = {eps}, {k} table: phi_1, phi_2",
                        f"{g(num(r['phi_1']))}, {g(num(r['phi_2']))}"))
    for k, rows in tabs.items():
        lo, hi = phi_row(rows, 0.0075), phi_row(rows, 0.02)
        out.append((f"{k}: change of phi_1 from eps_s 0.0075 to 0.02",
                    g(cite(f"phi1_change_{k.replace('-', '_')}", num(hi["phi_1"]) - num(lo["phi_1"])), 2)))
    for k in ("sample", "ensemble", "va-hi"):
        lo, hi = phi_row(tabs[k], 0.0075), phi_row(tabs[k], 0.02)
        trend = num(hi["phi_2"]) / num(lo["phi_2"]) - 1
        cite(f"phi2_trend_{k.replace('-', '_')}_pct", 100 * trend)
        out.append((f"{k}: relative change of phi_2 from eps_s 0.0075 to 0.02", g(trend, 2)))
    e, v = phi_row(tabs["ensemble"], 0.0125), phi_row(tabs["va-hi"], 0.0125)
    shift = num(v["phi_2"]) / num(e["phi_2"]) - 1
    cite("phi2_vahi_shift_pct", 100 * shift)
    out.append(("eps_s = 0.0125: relative shift of phi_2, va-hi vs ensemble table", g(shift, 2)))
    return out


ANSWERS = {1: answers_lab1, 2: answers_lab2, 3: answers_lab3, 4: answers_lab4, 5: answers_lab5,
           6: answers_lab6}


def render(rows):
    lines = [ANS_BEGIN, "", "| quantity | value |", "|---|---|"]
    lines += [f"| {q} | {v} |" for q, v in rows]
    lines += ["", ANS_END]
    return "\n".join(lines)


def blocks(text):
    """The ```sh blocks preceded by the lab-test mark, in page order."""
    lines = text.splitlines()
    out, i = [], 0
    while i < len(lines):
        if lines[i].strip() == BLOCK_MARK:
            j = i + 1
            while j < len(lines) and not lines[j].strip():
                j += 1
            if j >= len(lines) or lines[j].strip() != "```sh":
                raise SystemExit(f"a lab-test mark (line {i + 1}) must be followed by a ```sh block")
            k = j + 1
            while k < len(lines) and lines[k].strip() != "```":
                k += 1
            out.append("\n".join(lines[j + 1:k]))
            i = k
        i += 1
    return out


def pages():
    return sorted(f for f in os.listdir(LABS) if re.match(r"^\d\d-.*\.md$", f))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cli", required=True, help="the cohbench executable to run")
    mode = ap.add_mutually_exclusive_group(required=True)
    mode.add_argument("--check", action="store_true")
    mode.add_argument("--update", action="store_true")
    ap.add_argument("--lab", type=int, action="append", help="only lab N (repeatable)")
    ap.add_argument("--keep", help="run in this directory and keep it")
    a = ap.parse_args()
    cli = os.path.abspath(a.cli)
    base = os.path.abspath(a.keep) if a.keep else tempfile.mkdtemp(prefix="cohbench-labs-")
    fails = 0
    try:
        for page in pages():
            n = int(page[:2])
            if a.lab and n not in a.lab:
                continue
            path = os.path.join(LABS, page)
            text = open(path).read()
            work = os.path.join(base, f"lab{n}")
            shutil.rmtree(work, ignore_errors=True)
            os.makedirs(work)
            os.symlink(os.path.join(ROOT, "reference-data"), os.path.join(work, "reference-data"))
            os.symlink(os.path.join(ROOT, "scripts"), os.path.join(work, "scripts"))  # the figure style
            with open(os.path.join(work, "cohbench"), "w") as f:
                f.write(f'#!/bin/sh\nexec "{cli}" "$@"\n')
            os.chmod(os.path.join(work, "cohbench"), 0o755)
            t0 = time.time()
            bl = blocks(text)
            if not bl:
                print(f"FAIL {page}: no lab-test block"); fails += 1; continue
            ok = True
            for b, code in enumerate(bl, 1):
                r = subprocess.run(["bash", "-e", "-o", "pipefail", "-c", code], cwd=work,
                                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
                if r.returncode != 0:
                    print(f"FAIL {page}: block {b} exited {r.returncode}:\n{code}\n--- output (tail)\n"
                          + "\n".join(r.stdout.splitlines()[-20:]))
                    ok = False; fails += 1
                    break
            wall = time.time() - t0
            if not ok:
                continue
            for fig, src in FIG_RE.findall(text):
                s = os.path.join(work, src)
                if not os.path.isfile(s) or open(s, "rb").read(8) != b"\x89PNG\r\n\x1a\n":
                    print(f"FAIL {page}: the commands did not produce {src} (for {fig})"); fails += 1
                    continue
                dst = os.path.join(LABS, fig)
                if a.update:
                    os.makedirs(os.path.dirname(dst), exist_ok=True)
                    shutil.copyfile(s, dst)
                elif not os.path.isfile(dst):
                    print(f"FAIL {page}: committed figure docs/labs/{fig} missing"); fails += 1
                if f"]({fig})" not in text:
                    print(f"FAIL {page}: {fig} is produced but not shown (no ]({fig}))"); fails += 1
            try:
                CITED.clear()
                want = render(ANSWERS[n](work))
            except Exception as e:  # a missing output file or column: say which
                print(f"FAIL {page}: computing the answers: {type(e).__name__}: {e}"); fails += 1
                continue
            m = re.search(re.escape(ANS_BEGIN) + r".*?" + re.escape(ANS_END), text, re.S)
            if not m:
                print(f"FAIL {page}: no answers block"); fails += 1
                continue
            text, cite_errors = check_citations(text, a.update)
            m = re.search(re.escape(ANS_BEGIN) + r".*?" + re.escape(ANS_END), text, re.S)
            if a.update:
                text = text[:m.start()] + want + text[m.end():]
                open(path, "w").write(text)
                print(f"updated {page} ({wall:.1f} s)")
                for e in cite_errors:
                    if "without a citation" in e or "names no quantity" in e:
                        print(f"FAIL {page}: {e}"); fails += 1
            elif not cite_errors and not mutation_caught(text):
                print(f"FAIL {page}: a changed cited number would not be caught (citation check broken)")
                fails += 1
            elif cite_errors:
                print(f"FAIL {page}: instructor prose differs from the commands' output:\n  " + "\n  ".join(cite_errors))
                fails += 1
            elif m.group(0) != want:
                diff = [ln for ln in difflib.unified_diff(m.group(0).splitlines(), want.splitlines(),
                                                          "page", "commands now", lineterm="", n=0)]
                print(f"FAIL {page}: instructor answers differ from the commands' output "
                      f"(python3 scripts/labs.py --cli CLI --update rewrites them):\n" + "\n".join(diff[:20]))
                fails += 1
            else:
                print(f"ok   {page} ({wall:.1f} s)")
    finally:
        if not a.keep:
            shutil.rmtree(base, ignore_errors=True)
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
