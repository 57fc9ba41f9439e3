#!/usr/bin/env bash
# The teaching labs (docs/labs/NN-*.md) never rot: every ```sh block marked `<!-- lab-test -->`
# runs (in order, per lab, in a fresh directory laid out like the repository root), every figure
# a page shows must be produced by its commands and committed under docs/labs/figures/, and each
# page's instructor answers must equal what scripts/labs.py computes from the outputs now: the
# answers table, and every number the instructor prose names (cited `NUMBER <!-- = KEY -->`,
# KEY recomputed from the same outputs; an uncited decimal number in the "Expected answers"
# prose fails too, and each page checks that a changed cited number would be caught).
# Args: CLI SOURCE_DIR. A failure names the page, the block or the differing answer lines;
# `python3 scripts/labs.py --cli CLI --update` regenerates answers and figures after a change.
set -u
cli="$1"; src="$2"
command -v gnuplot >/dev/null || { echo "labs: gnuplot is required (scripts/deps.sh installs gnuplot-nox)"; exit 1; }
python3 "$src/scripts/labs.py" --cli "$cli" --check
