"""The terminal-speed case: a copy of tests/cases/rigidBody2D turned into a
quarter of a square tank (symmetry planes x = 0 and y = 0 through the
sphere's vertical axis), uniform cells of size dx around the axis, graded
outwards, a viscous liquid, and the sphere held on its axis (line and
orientation constraints of sixDoFRigidBodyMotion).

usage: python -m hybridcases.terminal case diameter cellsAcross density nu
                                      halfWidth height startHeight endTime
                                      [coefficient [maxDeltaT]]

coefficient: the rigidBodyPenalisation entry (penalty, the default, or
fraction); maxDeltaT: the largest time step (default 0.002 s).  Used by
tests/test_rigid_body.py and bench/rigidBody.
"""
import sys
from pathlib import Path

from foamlib import FoamCase, FoamFile


def make_terminal_case(case, d, nd, rhob, nu, W, H, z0, end,
                       coefficient="penalty", maxDeltaT=0.002):
    """Set up the copy of rigidBody2D at case (see the module's notes):
    sphere diameter d with nd cells across it, density rhob, liquid nu,
    tank half-width W and height H, the sphere's start height z0, endTime
    end."""
    case = Path(case)
    dx = d / nd

    # Lateral: uniform cells up to 0.8 d from the axis, then a geometric
    # grading whose first cell is dx
    fine = 0.8 * d
    nFine = round(fine / dx)
    fine = nFine * dx
    rest = W - fine
    nCoarse = 1
    while True:
        # ratio q with dx (q^n - 1)/(q - 1) = rest for n = nCoarse
        lo, hi = 1.0, 3.0
        for _ in range(200):
            q = 0.5 * (lo + hi)
            s = dx * (q**nCoarse - 1) / (q - 1)
            lo, hi = (q, hi) if s < rest else (lo, q)
        if q < 1.2:
            break
        nCoarse += 1
    expansion = q ** (nCoarse - 1)
    nz = round(H / dx)
    grading = (f"(({fine / W:.6f} {nFine} 1) "
               f"({rest / W:.6f} {nCoarse} {expansion:.6f}))")

    (case / "system" / "blockMeshDict").write_text(f"""\
    FoamFile
    {{
        version     2.0;
        format      ascii;
        class       dictionary;
        object      blockMeshDict;
    }}

    vertices
    (
        (0 0 0) ({W} 0 0) ({W} {W} 0) (0 {W} 0)
        (0 0 {H}) ({W} 0 {H}) ({W} {W} {H}) (0 {W} {H})
    );

    blocks
    (
        hex (0 1 2 3 4 5 6 7) ({nFine + nCoarse} {nFine + nCoarse} {nz})
        simpleGrading ({grading} {grading} 1)
    );

    boundary
    (
        symmetryX {{ type symmetryPlane; faces ((0 4 7 3)); }}
        symmetryY {{ type symmetryPlane; faces ((0 1 5 4)); }}
        tankWall {{ type wall; faces ((1 2 6 5) (3 7 6 2) (0 3 2 1)); }}
        atmosphere {{ type patch; faces ((4 5 6 7)); }}
    );
    """)

    for field in ("U", "p_rgh", "alpha.water"):
        f = FoamFile(case / "0" / field)
        bf = f["boundaryField"]
        del bf["frontAndBack"]
        bf["\"symmetry.*\""] = {"type": "symmetryPlane"}
    # Liquid up to the top: what comes in through the open top is liquid
    f = FoamFile(case / "0" / "alpha.water")
    f["boundaryField"]["atmosphere"]["inletValue"] = 1
    f["boundaryField"]["atmosphere"]["value"] = 1

    FoamFile(case / "constant" / "g")["value"] = [0, 0, -9.81]
    FoamFile(case / "constant" / "transportProperties")["water"]["nu"] = nu
    sf = case / "system" / "setFieldsDict"
    level = 2 * H  # all liquid: no free surface to slow the steps
    sf.write_text(sf.read_text().replace(
        "box (-1 -1 -1) (1 0.12 1);", f"box (-1 -1 -1) (1 1 {level});"))

    props = FoamFile(case / "constant" / "rigidBodyProperties")
    props["shape"] = {"type": "sphere", "radius": d / 2}
    props["density"] = rhob
    props["centre"] = [0, 0, z0]
    props["constraints"] = {
        "alongAxis": {"sixDoFRigidBodyMotionConstraint": "line",
                      "direction": [0, 0, 1]},
        "noTurning": {"sixDoFRigidBodyMotionConstraint": "orientation"},
    }

    fvOptions = FoamFile(case / "system" / "fvOptions")
    coeffs = fvOptions["body"]["rigidBodyPenalisationCoeffs"]
    coeffs["coefficient"] = coefficient

    control = FoamCase(case).control_dict
    control["endTime"] = end
    control["writeInterval"] = end / 2
    control["maxDeltaT"] = maxDeltaT
    print(f"mesh {nFine + nCoarse} x {nFine + nCoarse} x {nz} "
          f"({(nFine + nCoarse)**2 * nz} cells): {nFine} cells of {dx} m "
          f"then {nCoarse} graded x{q:.3f} to {W} m")

    # GAMG for the pressure: the penalised body makes the matrix stiff, DIC-PCG
    # needs ~100 iterations per solve at 85k cells
    solvers = FoamCase(case).fv_solution["solvers"]
    for name in ("p_rgh", '"pcorr.*"'):
        solvers[name]["solver"] = "GAMG"
        solvers[name]["smoother"] = "DIC"
        del solvers[name]["preconditioner"]
    # All liquid, alpha stays 1: explicit MULES, no implicit alpha solve (its
    # normalised residual of a uniform field does not converge)
    alpha = solvers['"alpha.water.*"']
    alpha["MULESCorr"] = "no"
    alpha["nAlphaSubCycles"] = 1


def main(argv):
    if len(argv) < 10:
        raise SystemExit(__doc__)
    case = Path(argv[1])
    d, nd, rhob, nu, W, H, z0, end = map(float, argv[2:10])
    coefficient = argv[10] if len(argv) > 10 else "penalty"
    maxDeltaT = float(argv[11]) if len(argv) > 11 else 0.002
    make_terminal_case(case, d, nd, rhob, nu, W, H, z0, end, coefficient,
                       maxDeltaT)


if __name__ == "__main__":
    main(sys.argv)
