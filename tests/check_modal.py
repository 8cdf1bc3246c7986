#!/usr/bin/env python3
"""solver.type: modal (engine/solvers/modal.c, docs/modal.md) against closed
forms. Usage: check_modal.py ANCF SOURCE_DIR OUT_DIR

1. cantilever (cases/modal/cantilever.yaml), 16 and 32 elements: the first
   four bending frequencies against Euler-Bernoulli,
   omega_n = (beta_n L)^2 sqrt(E I / (rho A L^4)), beta_n L = 1.87510407,
   4.69409113, 7.85475744, 10.99554073 (Blevins, Formulas for Natural
   Frequency and Mode Shape, 1979, Table 8-1). Tolerance from the mesh
   convergence, not fitted: the ANCF beam linearised about a straight state
   is the cubic Hermite Euler-Bernoulli element, whose eigenvalue error is
   O(h^(2(k+1-m))) = O(h^4) (k = 3, m = 2; Strang & Fix, An Analysis of the
   Finite Element Method, 1973, Sec. 6.3). So the observed order
   p = log2(e_h / e_h/2) must be near 4 (3.5 .. 4.5), and the fine mesh's
   error below the Richardson estimate |f_h - f_h/2| / (2^3.5 - 1) (the
   estimate for the lowest order accepted).
2. free-free beam: five rigid-body modes reported 0 (the gradient-deficient
   beam has no rotation about its own axis: 3 translations + 2 rotations),
   then the first bending pair, beta L = 4.73004074 (Blevins Table 8-1),
   with the convergence criterion of 1.
3. prestressed string (about: static): f_1 against the exact pinned-pinned
   beam with axial tension, f_n = (n/2L) sqrt(T/(rho A))
   sqrt(1 + n^2 pi^2 EI/(T L^2)) (Blevins Table 8-8), corrected for the
   static stretch eps = T/(EA) (mass per length / (1 + eps), length
   x (1 + eps): f x (1 - eps/2)); tolerance 1e-5: the neglected O(eps^2)
   and the stretch's effect on the bending term (1.5e-2 of omega^2 x eps
   = 2.4e-6), discretisation of mode 1 with 32 elements < 1e-7 (1.).
   Also: f_1 above the taut-string value by at most the bending correction,
   and rising with T (T = 0, 100, 400 N).
4. the cantilever's f_1 against the period of generalized-alpha's free
   vibration (cases/modal/cantilever_release.yaml, released tip deflection)
   from the tip displacement's zero crossings (interpolated, least-squares
   slope over all), within 0.1%.
5. bad input: an unknown key, modes: 0, a material without rho: exit 2 with
   file:line:column.
6. a square cantilever plate (cases/modal/cantilever_plate.yaml, 16 x 16
   and 32 x 32) against tests/reference/cfff_plate_ritz.csv: Kirchhoff
   plate, nu = 0.3, computed by the project's maintainers with an
   independent Rayleigh-Ritz code (not this engine, unpublished; N = 30,
   correct to about 1e-5). Each of the five lowest lambda at 32 x 32 within
   5e-4 relative of it (the acceptance bound set for this benchmark; our
   own estimate of the 32 x 32 error, |lambda_16 - lambda_32| / 3 for the
   order 2 seen in modes 2-5, is at most 2.2e-4, plus the reference's
   1e-5; mode 1 is pre-asymptotic but its error, 9.5e-6, is of the
   reference's size), and the mesh converged (16 -> 32 changes each by
   less than 0.2%). Leissa, Vibration of Plates, NASA SP-160 (1969), Table
   4.20 (after Barton 1951; Ritz with few terms, so upper bounds) is
   printed for context and must lie above both the reference and the
   32 x 32 values.
"""
import csv
import math
import os
import re
import subprocess
import sys

ANCF, SRC, OUT = sys.argv[1], sys.argv[2], sys.argv[3]
CASES = os.path.join(SRC, "cases", "modal")
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def run(case, out, *sets):
    args = [ANCF, "run", case, "-o", out]
    for s in sets:
        args += ["--set", s]
    p = subprocess.run(args, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit("FAIL %s: exit %d\n%s" % (" ".join(args), p.returncode,
                                           p.stderr))


def modes(case, name, *sets):
    out = os.path.join(OUT, name)
    run(os.path.join(CASES, case), out, *sets)
    with open(os.path.join(out, "modes.csv")) as f:
        return [float(r["frequency_hz"]) for r in csv.DictReader(f)]


# Section data of cantilever.yaml and free_free_beam.yaml
E, H, RHO, L = 2.1e11, 0.01, 7850.0, 1.0
EI_RHOA = E * H**4 / 12 / (RHO * H * H)


def root(g, lo, hi):
    """g's root in [lo, hi] by bisection, to round-off: the closed form's
    beta L to more digits than the 9 of the tables (whose rounding, 5e-9
    relative in f, is the size of the 32-element error of mode 1)."""
    for _ in range(200):
        mid = (lo + hi) / 2
        if (g(lo) < 0) == (g(mid) < 0):
            lo = mid
        else:
            hi = mid
    return (lo + hi) / 2


def clamped_free(b):
    return math.cos(b) * math.cosh(b) + 1


def free_free(b):
    return math.cos(b) * math.cosh(b) - 1


def eb_hz(beta_l):
    return beta_l**2 * math.sqrt(EI_RHOA / L**4) / (2 * math.pi)


def pair(f, target):
    """The two computed frequencies nearest target (a bending pair of the
    square section): their mean, and their relative split."""
    near = sorted(f, key=lambda x: abs(x - target))[:2]
    return sum(near) / 2, abs(near[0] - near[1]) / target


def converges(name, coarse, fine, exact):
    e_h, e_h2 = abs(coarse - exact) / exact, abs(fine - exact) / exact
    p = math.log2(e_h / e_h2) if e_h2 > 0 else float("inf")
    rich = abs(coarse - fine) / exact / (2**3.5 - 1)
    print("     %s: closed form %.6f Hz, h %.6f (%.2e), h/2 %.6f (%.2e), "
          "order %.2f, Richardson bound %.2e" %
          (name, exact, coarse, e_h, fine, e_h2, p, rich))
    check(e_h2 < e_h and 3.5 <= p <= 4.5 and e_h2 <= rich,
          "%s converges at order ~4 within the Richardson estimate" % name)


# 1. cantilever
BETA = [root(clamped_free, b - 1e-6, b + 1e-6)
        for b in (1.87510407, 4.69409113, 7.85475744, 10.99554073)]
f16 = modes("cantilever.yaml", "cantilever_16")
f32 = modes("cantilever.yaml", "cantilever_32", "bodies.0.elements=32")
for n, b in enumerate(BETA, 1):
    exact = eb_hz(b)
    c, split_c = pair(f16, exact)
    fi, split_f = pair(f32, exact)
    check(split_c < 1e-8 and split_f < 1e-8,
          "cantilever bending mode %d appears twice (y and z)" % n)
    converges("cantilever mode %d" % n, c, fi, exact)

# 2. free-free beam
g16 = modes("free_free_beam.yaml", "free_free_16")
g32 = modes("free_free_beam.yaml", "free_free_32", "bodies.0.elements=32")
check(g16[:5] == [0.0] * 5 and g32[:5] == [0.0] * 5 and g16[5] > 0,
      "free-free beam: five rigid-body modes reported 0 (%s)" % g16[:6])
exact = eb_hz(root(free_free, 4.73004074 - 1e-6, 4.73004074 + 1e-6))
converges("free-free first bending pair", pair(g16, exact)[0],
          pair(g32, exact)[0], exact)

# 3. prestressed string (prestressed_string.yaml's data)
Es, D, T = 2.0e11, 0.002, 100.0
A, I = math.pi * D * D / 4, math.pi * D**4 / 64
eps = T / (Es * A)
string = math.sqrt(T / (RHO * A)) / (2 * L)
bend = math.pi**2 * Es * I / (T * L * L)
beam_tension = string * math.sqrt(1 + bend)
s100 = modes("prestressed_string.yaml", "string_100")
rel = s100[0] / (beam_tension * (1 - eps / 2)) - 1
print("     string T = 100 N: f_1 %.6f Hz, taut string %.6f, with bending "
      "%.6f, stretch-corrected %.6f (rel %.2e)" %
      (s100[0], string, beam_tension, beam_tension * (1 - eps / 2), rel))
check(abs(rel) < 1e-5, "prestressed string f_1 = the beam-with-tension "
      "closed form within 1e-5")
check(0 < s100[0] / string - 1 <= math.sqrt(1 + bend) - 1,
      "prestressed string f_1 above the taut string by at most the bending "
      "correction %.2e" % (math.sqrt(1 + bend) - 1))
s0 = modes("prestressed_string.yaml", "string_0", "solver.about=reference")
s400 = modes("prestressed_string.yaml", "string_400", "parameters.T=400")
print("     f_1 at T = 0, 100, 400 N: %.4f, %.4f, %.4f Hz" %
      (s0[0], s100[0], s400[0]))
check(s0[0] < s100[0] < s400[0], "the string's f_1 rises with the tension")

# 4. generalized-alpha free vibration
out = os.path.join(OUT, "release")
run(os.path.join(CASES, "cantilever_release.yaml"), out)
with open(os.path.join(out, "probes.csv")) as f:
    rows = list(csv.DictReader(f))
t = [float(r["t"]) for r in rows]
y = [float(r["tip.uy"]) for r in rows]
cross = [t[i - 1] + (t[i] - t[i - 1]) * y[i - 1] / (y[i - 1] - y[i])
         for i in range(1, len(y)) if (y[i - 1] < 0) != (y[i] < 0)]
n = len(cross)
mean_k, mean_t = (n - 1) / 2, sum(cross) / n
half = sum((k - mean_k) * (c - mean_t) for k, c in enumerate(cross)) / \
    sum((k - mean_k)**2 for k in range(n))
f_ga = 1 / (2 * half)
rel = f_ga / f16[0] - 1
print("     generalized-alpha: %d zero crossings, f %.6f Hz; modal %.6f Hz "
      "(rel %.2e)" % (n, f_ga, f16[0], rel))
check(n >= 10 and abs(rel) < 1e-3,
      "generalized-alpha's free vibration period = modal f_1 within 0.1%")

# 6. cantilever plate against the independent Ritz values (tests/reference/
# cfff_plate_ritz.csv, the N = 30 row) within 5e-4 relative at 32 x 32 (the
# acceptance bound; the reference is correct to about 1e-5, and our 32 x 32
# error, O(h^2) in modes 2-5 (16/32/64 per side: 8.7e-4, 2.2e-4, 5.5e-5 in
# mode 3), is estimated by |lambda_16 - lambda_32| / 3 <= 2.2e-4); the mesh
# converged (16 -> 32 changes each by less than 0.2%). Leissa 1969 Table 4.20
# (tests/reference/leissa1969_cantilever_plate.csv), Rayleigh-Ritz with few
# terms, hence upper bounds: printed for context; it must lie above the
# reference and above the 32 x 32 values (0.2-0.7% above; docs/modal.md).
REFDIR = os.path.join(SRC, "tests", "reference")


def table(name):
    with open(os.path.join(REFDIR, name)) as f:
        return list(csv.DictReader(ln for ln in f if not ln.startswith("#")))


RITZ = [float(r["lambda%d" % i]) for r in table("cfff_plate_ritz.csv")
        if r["a_over_b"] == "1" and r["N"] == "30" for i in range(1, 6)]
LEISSA = [float(r["lambda"]) for r in table("leissa1969_cantilever_plate.csv")]
D_PLATE = 2.1e11 * 0.01**3 / (12 * (1 - 0.3**2))
LAMBDA = 2 * math.pi / math.sqrt(D_PLATE / (7850.0 * 0.01))  # a = 1 m
p16 = modes("cantilever_plate.yaml", "plate16", "parameters.n=16")
p32 = modes("cantilever_plate.yaml", "plate32", "parameters.n=32")
check(len(RITZ) == 5 and len(LEISSA) == 5,
      "plate: five reference values each (Ritz N = 30, Leissa)")
for i, (ritz, leissa) in enumerate(zip(RITZ, LEISSA)):
    lam16, lam32 = p16[i] * LAMBDA, p32[i] * LAMBDA
    change = abs(lam32 - lam16) / lam32
    err16, err32 = (lam16 - ritz) / ritz, (lam32 - ritz) / ritz
    print("     plate mode %d: lambda 16x16 %.5f (%+.2e), 32x32 %.5f "
          "(%+.2e), Ritz %.6f; change %.1e, estimate %.1e; Leissa %.4g "
          "(%.2f%% above the Ritz, %.2f%% above ours)"
          % (i + 1, lam16, err16, lam32, err32, ritz, change, change / 3,
             leissa, 100 * (leissa - ritz) / ritz,
             100 * (leissa - lam32) / lam32))
    check(change < 2e-3 and abs(err32) <= 5e-4,
          "plate mode %d: converged, 32 x 32 within 5e-4 of the Ritz value"
          % (i + 1))
    check(leissa > ritz and leissa > lam32,
          "plate mode %d: Leissa's upper bound lies above the Ritz value "
          "and ours" % (i + 1))

# 5. bad input
with open(os.path.join(CASES, "cantilever.yaml")) as f:
    base = f.read()
bad = {
    "unknown_key": base.replace("  modes: 8", "  modes: 8\n  mdoes: 4"),
    "zero_modes": base.replace("  modes: 8", "  modes: 0"),
    "no_rho": base.replace(", rho: 7850", ""),
}
for name, text in bad.items():
    path = os.path.join(OUT, "bad_%s.yaml" % name)
    os.makedirs(OUT, exist_ok=True)
    with open(path, "w") as f:
        f.write(text)
    p = subprocess.run([ANCF, "run", path, "-o", os.path.join(OUT, "bad")],
                       capture_output=True, text=True)
    where = re.search(re.escape(path) + r":\d+:\d+", p.stderr)
    check(p.returncode == 2 and where is not None and text != base,
          "bad input %s: exit 2 (got %d) with file:line:column: %s" %
          (name, p.returncode, p.stderr.strip()[:160]))

# a shift far beyond the spectrum is refused with why (it made ARPACK stop
# with "28 of 8 modes had converged")
p = subprocess.run([ANCF, "run", os.path.join(SRC, "cases", "modal", "cantilever.yaml"),
                    "-o", os.path.join(OUT, "shift_huge"), "--quiet",
                    "--set", "solver.shift=1e300"], capture_output=True, text=True)
check(p.returncode == 2 and "solver.shift = 1e+300" in p.stderr and
      "could not be told apart" in p.stderr,
      "shift 1e300: exit 2 with the reason (got %d: %s)" %
      (p.returncode, p.stderr.strip()[:160]))

# a lone rigid-body mode (modes: 1 on the free-free beam) is 0 Hz, not the
# round-off of K - sigma M (it read -0.000144 Hz: zero was relative to the
# computed modes only)
p = subprocess.run([ANCF, "run", os.path.join(SRC, "cases", "modal", "free_free_beam.yaml"),
                    "-o", os.path.join(OUT, "lone_rigid"), "--quiet",
                    "--set", "solver.modes=1"], capture_output=True, text=True)
f1 = None
if p.returncode == 0:
    with open(os.path.join(OUT, "lone_rigid", "modes.csv")) as f:
        f1 = float(f.read().splitlines()[1].split(",")[1])
check(f1 == 0.0, "free-free beam, modes: 1: the rigid-body mode is 0 Hz "
      "(got %s)" % f1)

if failures:
    sys.exit("%d checks failed" % len(failures))
print("all modal checks passed")
