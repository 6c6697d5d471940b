#!/bin/bash
#------------------------------------------------------------------------------
# bench/rigidBody: terminal speed of a heavy sphere for rigidBodyPenalisation
# (issue 5).
#
#   ./run.sh [penalty|fraction|all] [cellsAcross] [maxDeltaT]
#
# A sphere (d = 10 mm, density 2000) falls from rest in a liquid of density
# 1000 and nu 1e-4 (Re ~ 20); a quarter of a square tank 160 x 160 x 160 mm
# (symmetry planes through the sphere's axis; the sphere held on the axis by
# sixDoFRigidBodyMotion's line and orientation constraints), uniform cells
# of d/cellsAcross (default 10) out to 0.8 d from the axis, graded outwards.
# Its terminal speed (mean of the last 20% of 0.45 s) is compared with the
# standard drag curve (Schiller-Naumann, Clift) times the wall factor of
# Di Felice (analyseTerminal.py).  Target: within 20%.  penalty and fraction
# are the two values of the fvOption's entry coefficient.  maxDeltaT
# (default 0.002 s) caps the Courant-limited step (maxCo 0.5).  The figures are
# printed and appended to results.txt; one case at a time, niced.
# The floating draught and the spin are CI tests (tests/test_rigid_body.py).
#------------------------------------------------------------------------------
cd "${0%/*}" || exit 1
here="$(pwd -P)"
root="$(cd ../.. && pwd -P)"
# shellcheck disable=SC1091
. "$root/etc/bashrc" || exit 1

which="${1:-all}"
nd="${2:-10}"
dtMax="${3:-0.002}"
python="$root/build/venv/bin/python"

terminal()  # coefficient
{
    local case="$here/run/terminal-$1-$nd-$dtMax"
    rm -rf "$case"
    cp -r "$root/tests/cases/rigidBody2D" "$case"
    cp -r "$case/0.orig" "$case/0"
    PYTHONPATH="$root/python" "$python" -m hybridcases.terminal \
        "$case" 0.01 "$nd" 2000 1e-4 0.08 \
        0.16 0.13 0.45 "$1" "$dtMax" > "$case/log.setup" || return 1
    (
        cd "$case" || exit 1
        blockMesh > log.blockMesh && setFields > log.setFields \
            && /usr/bin/time -f "%U %S %e" -o log.time \
            nice -n 10 hybridInterFoam > log.hybridInterFoam 2>&1
    ) || {
        echo "terminal-$1: failed (see $case)"
        return 1
    }
    {
        echo "$(date -u +%F) coefficient $1, $nd cells across," \
            "maxDeltaT $dtMax," \
            "$(cat "$case/log.setup")"
        "$python" "$here/analyseTerminal.py" "$case" 0.01 2000 1e-4 0.08
    } | tee -a "$here/results.txt"
}

if [ "$which" = penalty ] || [ "$which" = all ]
then
    terminal penalty
fi
if [ "$which" = fraction ] || [ "$which" = all ]
then
    terminal fraction
fi
