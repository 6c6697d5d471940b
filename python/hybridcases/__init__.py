"""Case builders shared by the tests (tests/) and the benchmarks (bench/).

- ``hybridcases.splash``: the drop splash of tests/cases/dropSplash2D,
  varied for stress runs, and the checks made on a finished run
- ``hybridcases.restart``: interrupted and restarted runs
- ``hybridcases.terminal``: the terminal-speed case of a falling sphere
- ``hybridcases.ball``: the 2D ball of the splash-accuracy study
- ``hybridcases.surface``: the unit cube and the polyDualMesh box of the
  liquid surface tests

Importable once ``python/`` is on ``sys.path``: tests/conftest.py and the
bench scripts put it there.
"""

from pathlib import Path

PROJECT = Path(__file__).resolve().parents[2]
CASES = PROJECT / "tests" / "cases"
