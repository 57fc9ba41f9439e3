#!/usr/bin/env python3
"""Per-interval fraction of particles in agglomerates larger than S, from the timeseries.csv of
`cohbench shear` runs (column particles_above_S, one row every shear.output_interval).

For runs made before stats.json recorded it per interval (builds before 6ebaffe), this is the
way to see how much of the whole-run `fraction_particles_above_S` comes from the cold-start
interval. It is a subsample (one row per output interval) of the statistic in stats.json, which
averages every observer sample; the whole-run values agree to about 1e-3 (docs/theory-extraction.md).

Usage: scripts/timeseries_above_S.py RUN_DIR...
"""
import csv
import json
import os
import sys


def main(argv):
    dirs = argv
    if not dirs or any(a.startswith("-") for a in dirs):
        print(__doc__, file=sys.stderr)
        return 2
    whole, kept = [], []
    for d in dirs:
        stats = json.load(open(os.path.join(d, "stats.json")))
        n = stats["particles"]
        ivs = stats["intervals"]
        with open(os.path.join(d, "timeseries.csv")) as f:
            rows = list(csv.reader(line for line in f if not line.startswith("#")))
        head, rows = rows[0], rows[1:]
        it, ia = head.index("t_s"), head.index("particles_above_S")
        per = [[] for _ in ivs]
        for r in rows:
            t = float(r[it])
            if t <= 0:
                continue  # the initial state (no statistics at t = 0)
            k = max(i for i, iv in enumerate(ivs) if iv["t_start_s"] < t or i == 0)
            per[k].append(float(r[ia]) / n)
        means = [sum(v) / len(v) if v else float("nan") for v in per]
        allv = [x for v in per for x in v]
        restv = [x for v in per[1:] for x in v]
        whole.append(sum(allv) / len(allv))
        kept.append(sum(restv) / len(restv) if restv else float("nan"))
        print("%s: per interval %s | whole run %.4f (stats.json %.4f) | without interval 0 %.4f"
              % (d, " ".join("%.3f" % m for m in means), whole[-1], stats.get("fraction_particles_above_S", float("nan")),
                 kept[-1]))
    print("mean over %d runs: whole run %.4f, without interval 0 %.4f" % (len(dirs), sum(whole) / len(whole),
                                                                           sum(kept) / len(kept)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
