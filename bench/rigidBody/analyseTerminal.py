"""Terminal speed of the quarter-domain sphere against the drag curve.

usage: analyseTerminal.py case diameter density nu halfWidth

The reference is the terminal speed in an unbounded liquid from the
standard drag curve, weight - buoyancy = drag, with
  Schiller & Naumann (1933): Cd = 24/Re (1 + 0.15 Re^0.687), Re < 1000
  Clift, Grace & Weber (1978, table 5.2): Cd = 24/Re (1 + 0.1935 Re^0.6305),
      20 < Re < 260,
times the wall factor of Di Felice (1996, Int. J. Multiphase Flow 22,
527-533) for a sphere in a tube of diameter D = 2 halfWidth (the square
tank's inscribed circle): u/u_inf = ((1 - l)/(1 - 0.33 l))^a, l = d/D,
a = (3.3 + 0.085 Re)/(1 + 0.1 Re).  The measured terminal speed is the
mean over the last 20% of the run; its change over that window shows how
steady it is.
"""
import sys
from pathlib import Path

import numpy as np

case = Path(sys.argv[1])
d, rhob, nu, W = map(float, sys.argv[2:6])
rhow, g = 1000.0, 9.81
dat = np.loadtxt(case / "postProcessing/rigidBody/0/rigidBody.dat", ndmin=2)
t, z, vz = dat[:, 0], dat[:, 3], dat[:, 6]


def terminal(cd):
    u = 0.01
    for _ in range(500):
        u = np.sqrt(4 * d * (rhob - rhow) * g / (3 * rhow * cd(u * d / nu)))
    return u


def schiller(re):
    return 24 / re * (1 + 0.15 * re**0.687)


def clift(re):
    return 24 / re * (1 + 0.1935 * re**0.6305)


late = t > t[0] + 0.8 * (t[-1] - t[0])
meas = -vz[late].mean()
change = (-vz[late][-1] + vz[late][0]) / meas
lam = d / (2 * W)
re = meas * d / nu
wall = ((1 - lam) / (1 - 0.33 * lam)) ** ((3.3 + 0.085 * re) / (1 + 0.1 * re))
us, uc = terminal(schiller), terminal(clift)
fall = (z[0] - z[-1]) / d
cpu = (case / "log.time").read_text().split()
print(f"terminal speed {meas:.4f} m/s (Re {re:.1f}; change over the last"
      f" 20% of the run {100 * change:+.1f}%; fell {fall:.1f} d)")
print(f"  unbounded: Schiller-Naumann {us:.4f} m/s (Re {us * d / nu:.1f}),"
      f" Clift {uc:.4f} m/s; wall factor (d/D {lam:.4f}) {wall:.3f}")
for name, u in (("Schiller-Naumann", us), ("Clift", uc)):
    print(f"  error against {name}: {100 * (meas / u - 1):+.1f}% "
          f"unbounded, {100 * (meas / (wall * u) - 1):+.1f}% with the wall"
          " factor (target 20%)")
print(f"  CPU {float(cpu[0]) + float(cpu[1]):.0f} s (user+sys)")
