"""Turn a copy of tests/cases/rigidBody2D into a 3D tank with a sphere.

usage: setup.py case dx density centreZ endTime waterLevel
"""
import sys
from pathlib import Path

from foamlib import FoamCase, FoamFile

case, dx, density, cz, end, level = sys.argv[1:]
case = Path(case)
dx, density, cz, end, level = map(float, (dx, density, cz, end, level))
L, H = 0.06, 0.15
n = [round(L / dx), round(L / dx), round(H / dx)]

mesh = FoamFile(case / "system" / "blockMeshDict")
mesh["vertices"] = [[0, 0, 0], [L, 0, 0], [L, L, 0], [0, L, 0],
                    [0, 0, H], [L, 0, H], [L, L, H], [0, L, H]]
mesh["blocks"] = ["hex", [0, 1, 2, 3, 4, 5, 6, 7], n,
                  "simpleGrading", [1, 1, 1]]
mesh["boundary"] = [
    ("tankWall", {"type": "wall", "faces": [[0, 4, 7, 3], [1, 2, 6, 5],
                                          [0, 1, 5, 4], [3, 2, 6, 7],
                                          [0, 3, 2, 1]]}),
    ("atmosphere", {"type": "patch", "faces": [[4, 5, 6, 7]]}),
]
# The fields' ".*Wall" entries match tankWall; frontAndBack is unused

FoamFile(case / "constant" / "g")["value"] = [0, 0, -9.81]
sf = case / "system" / "setFieldsDict"
sf.write_text(sf.read_text().replace(
    "box (-1 -1 -1) (1 0.12 1);", f"box (-1 -1 -1) (1 1 {level});"))

props = FoamFile(case / "constant" / "rigidBodyProperties")
props["shape"] = {"type": "sphere", "radius": 0.006}
props["density"] = density
props["centre"] = [L / 2, L / 2, cz]

control = FoamCase(case).control_dict
control["endTime"] = end
control["writeInterval"] = 0.2
control["maxDeltaT"] = 0.002
