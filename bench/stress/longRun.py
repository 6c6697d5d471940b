#!/usr/bin/env python3
"""A long drop-splash run (thousands of grid steps) with the ledger's
drift, alpha's bounds and the particle count reported.

    . etc/bashrc && build/venv/bin/python bench/stress/longRun.py \
        [--end-time 2] [--speed 3] [--max-co 0.5]
"""

import argparse
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))
from hybridcases.splash import (  # noqa: E402
    ledger, make_splash, run_and_check)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--end-time", type=float, default=2.0)
    parser.add_argument("--speed", type=float, default=3.0)
    parser.add_argument("--max-co", type=float, default=0.5)
    parser.add_argument("--gamma", type=float, default=0.25)
    opts = parser.parse_args()

    with tempfile.TemporaryDirectory() as tmp:
        case = make_splash(Path(tmp) / "splash", speed=opts.speed,
                           gamma=opts.gamma, max_co=opts.max_co,
                           end_time=opts.end_time)
        r = run_and_check(case, timeout=7200)
        drift = ledger(case)["drift"]
    print(f"drop splash at {opts.speed} m/s, maxCo {opts.max_co}, gamma "
          f"{opts.gamma}, to {opts.end_time} s: exit {r['exit']}, "
          f"{r['steps']} steps, NaN/Inf {r['nan']}")
    print(f"ledger drift: max |drift| {abs(drift).max():.3g}, final "
          f"{drift[-1]:.3g}")
    print(f"alpha in [{r['alphaMin']:.3g}, {r['alphaMax']:.8g}]; particles "
          f"seeded {r['seeded']}, at most {r['particlesMax']} at once; "
          f"outside the domain {r['outside']}")


if __name__ == "__main__":
    main()
