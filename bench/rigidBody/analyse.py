"""Measured figures of a bench/rigidBody case."""
import sys
from pathlib import Path

import numpy as np

name, case, dx = sys.argv[1], Path(sys.argv[2]), float(sys.argv[3])
d = np.loadtxt(case / "postProcessing/rigidBody/0/rigidBody.dat", ndmin=2)
t, z, vz = d[:, 0], d[:, 3], d[:, 6]
wall = (case / "log.time").read_text().split()[0]
r, nu, rhow, g = 0.006, 1e-6, 1000.0, 9.81

if name == "heavy":
    rhob = 1100.0
    # Terminal speed from the standard drag curve: weight - buoyancy = drag
    def cd(re):
        return 24 / re * (1 + 0.15 * re**0.687) if re < 1000 else 0.44
    u = 0.1
    for _ in range(200):
        re = u * 2 * r / nu
        u = np.sqrt(8 * r * (rhob - rhow) * g / (3 * rhow * cd(re)))
    late = t > t[-1] - 0.1
    meas = -vz[late].mean()
    drift = abs(vz[late][-1] - vz[late][0]) / meas
    print(f"heavy sphere, dx {dx} m (r/dx {r/dx:.1f}), {wall} s: terminal"
          f" speed {meas:.4f} m/s (change over the last 0.1 s "
          f"{100*drift:.1f}%), drag curve {u:.4f} m/s (Re {u*2*r/nu:.0f}):"
          f" error {100*(meas/u-1):+.1f}% (target 20%)")
else:
    late = t > t[-1] - 0.2
    # Mean water level from the liquid volume of the ledger: the body's
    # submerged part is full of (penalised) water, so level = volume/area
    import re as _re
    log = (case / "log.hybridInterFoam").read_text()
    vol = float(_re.findall(r"cells = (\S+)", log)[-1])
    level_body = vol / 0.06**2
    zc = z[late].mean()
    # Archimedes for density ratio 0.5: half the sphere under water
    draught = level_body - (zc - r)
    print(f"light sphere, dx {dx} m, {wall} s: centre {zc:.5f} m, "
          f"water level {level_body:.5f} m, draught {draught*1e3:.2f} mm,"
          f" Archimedes {r*1e3:.2f} mm: error {100*(draught/r-1):+.1f}% "
          f"(target 10%); bobbing amplitude {1e3*np.ptp(z[late])/2:.2f} mm")
