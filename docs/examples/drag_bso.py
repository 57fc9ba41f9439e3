#!/usr/bin/env python3
"""An independent implementation of the gas-solid drag law of Kellogg et al. (2023), Appendix A
(the Benyahia-Syamlal-O'Brien extension of Hill-Koch-Ladd), with the corrections of
docs/errata.md, written from the paper alone (standard library only). It writes the CSV that
`cohbench compare` checks against reference-data/drag-bso.csv:

    python3 docs/examples/drag_bso.py > mine.csv
    ./cohbench compare mine.csv reference-data/drag-bso.csv        # PASS, exit 0

    python3 docs/examples/drag_bso.py --printed-f1 > wrong.csv     # F1 = sqrt(phi/2)/40 as printed
    ./cohbench compare wrong.csv reference-data/drag-bso.csv       # FAIL, exit 1, names row and column

phi is the TOTAL solids fraction, Re = rho_g (1 - phi) |u_g - u_i| d_i / (2 mu_g) (radius based).
The corrections (docs/errata.md, "Kinetic closures", App. A): F1 = sqrt(2/phi)/40 for
0.01 < phi <= 0.1 (printed sqrt(phi/2)/40), F2's linear numerator coefficient 17.89 (printed 17.14; F0 keeps 17.14).
F is discontinuous at phi = 0.01 by construction: phi <= 0.01 uses the dilute formulas.
"""
import math
import sys

PRINTED_F1 = "--printed-f1" in sys.argv[1:]


def dense_limit(phi):
    return 10.0 * phi / (1.0 - phi) ** 3


def blended(phi, w, lin, d1, d2, d3):
    """(1 - w) [(1 + 3 sqrt(phi/2) + (135/64) phi ln phi + lin phi) / (1 + d1 phi + d2 phi^2 + d3 phi^3)]
    + w 10 phi/(1 - phi)^3 for phi < 0.4, else the dense limit (F0 and F2 of App. A)."""
    if phi >= 0.4:
        return dense_limit(phi)
    plp = phi * math.log(phi) if phi > 0 else 0.0
    num = 1.0 + 3.0 * math.sqrt(phi / 2.0) + 135.0 / 64.0 * plp + lin * phi
    den = 1.0 + d1 * phi + d2 * phi * phi + d3 * phi ** 3
    return (1.0 - w) * num / den + w * dense_limit(phi)


def drag(phi, re):
    """Returns (branch, F, F0, F1, F2, F3, w, Re_transition); F0, F1 are nan for phi <= 0.01."""
    w = math.exp(-10.0 * (0.4 - phi) / phi) if phi > 0 else 0.0
    f2 = blended(phi, w, 17.89, 0.681, -11.03, 15.41)
    f3 = 0.9351 * phi + 0.03667 if phi < 0.0953 else 0.0673 + 0.212 * phi + 0.0232 / (1.0 - phi) ** 5
    if phi <= 0.01:
        re_t = (f2 - 1.0) / (3.0 / 8.0 - f3)
        if re <= re_t:
            return "dilute-low", 1.0 + 3.0 / 8.0 * re, math.nan, math.nan, f2, f3, w, re_t
        return "dilute-high", f2 + f3 * re, math.nan, math.nan, f2, f3, w, re_t
    f0 = blended(phi, w, 17.14, 0.681, -8.48, 8.16)
    if phi <= 0.1:
        f1 = (math.sqrt(phi / 2.0) if PRINTED_F1 else math.sqrt(2.0 / phi)) / 40.0
    else:
        f1 = 0.11 + 0.00051 * math.exp(11.6 * phi)
    re_t = (f3 + math.sqrt(f3 * f3 - 4.0 * f1 * (f0 - f2))) / (2.0 * f1)
    if re <= re_t:
        return "dense-low", f0 + f1 * re * re, f0, f1, f2, f3, w, re_t
    return "dense-high", f2 + f3 * re, f0, f1, f2, f3, w, re_t


# The grid of reference-data/drag-bso.csv (docs/check-your-implementation.md), rows in this order.
PHIS = [0.0, 0.001, 0.005, 0.0099, 0.01, math.nextafter(0.01, 1.0), 0.0101, 0.0125, 0.015, 0.02, 0.05, 0.0953, 0.1,
        0.2, 0.3, 0.39, 0.4, 0.5, 0.6]
RES = [0.0, 0.1, 1.0, 3.0, 10.0, 30.0, 100.0, 300.0, 1000.0]


def main():
    out = sys.stdout
    out.write("phi,Re,branch,F,F0,F1,F2,F3,w,Re_transition\n")
    for phi in PHIS:
        for re in RES:
            row = drag(phi, re)
            out.write(",".join([repr(phi), repr(re), row[0]] + [repr(x) for x in row[1:]]) + "\n")


if __name__ == "__main__":
    main()
