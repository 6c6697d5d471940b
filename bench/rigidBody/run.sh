#!/bin/bash
#------------------------------------------------------------------------------
# bench/rigidBody: the two 3D checks of issue 5 for rigidBodyPenalisation.
#
#   ./run.sh [heavy|light|all] [cellSize]
#
# heavy: a sphere (d = 12 mm, density 1100) falls from rest in a water tank
#        (0.06 x 0.06 x 0.15 m); its terminal speed is compared with the
#        standard drag curve (Schiller-Naumann below Re 1000, Cd 0.44 above).
#        Target: within 20%.
# light: a sphere (d = 12 mm, density 500) released at the surface floats;
#        its draught (depth of the lowest point below the mean water level,
#        after 0.6 s) is compared with Archimedes' (for density ratio 0.5 it
#        is the radius).  Target: within 10%.
# Cases are built from tests/cases/rigidBody2D in bench/rigidBody/run/ with
# a 3D blockMesh (default cell 1.5 mm: 4 cells per radius); results are
# printed and appended to results.txt.  Runs one case at a time.
#------------------------------------------------------------------------------
cd "${0%/*}" || exit 1
here="$(pwd -P)"
root="$(cd ../.. && pwd -P)"
# shellcheck disable=SC1091
. "$root/etc/bashrc" || exit 1

which="${1:-all}"
dx="${2:-0.0015}"
python="$root/build/venv/bin/python"

makeCase()  # name density centreZ endTime waterLevel
{
    local case="$here/run/$1"
    rm -rf "$case"
    cp -r "$root/tests/cases/rigidBody2D" "$case"
    cp -r "$case/0.orig" "$case/0"
    "$python" "$here/setup.py" "$case" "$dx" "$2" "$3" "$4" "$5" || return 1
    (cd "$case" && blockMesh > log.blockMesh && setFields > log.setFields)
}

runCase()
{
    local case="$here/run/$1"
    (cd "$case" && /usr/bin/time -f "%e" -o log.time \
        hybridInterFoam > log.hybridInterFoam 2>&1) || {
        echo "$1: hybridInterFoam failed (see $case/log.hybridInterFoam)"
        return 1
    }
}

if [ "$which" = heavy ] || [ "$which" = all ]
then
    makeCase heavy 1100 0.12 0.6 0.145 && runCase heavy \
        && "$python" "$here/analyse.py" heavy "$here/run/heavy" "$dx" \
        | tee -a "$here/results.txt"
fi
if [ "$which" = light ] || [ "$which" = all ]
then
    makeCase light 500 0.1 0.8 0.1 && runCase light \
        && "$python" "$here/analyse.py" light "$here/run/light" "$dx" \
        | tee -a "$here/results.txt"
fi
