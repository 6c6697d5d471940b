#!/bin/bash
#------------------------------------------------------------------------------
# bench/scenes: the full-length sphere and cube splash scenes on one core.
#
#   bench/scenes/run.sh [--scenes "sphereSplash cubeSplash"] [--work DIR]
#                       [--end-time T]
#
# Each scene's tutorial is copied to DIR/<scene> (default /tmp/bench-scenes),
# run serially by its own "./Allrun -full" (with OpenFOAM's profiling on, for
# the time in the body's fvOption) under nice, with a snapshot of the solver
# and the project libraries (others rebuild build/ while this runs).
# --end-time runs a fraction of the scene instead of its full length.
# analyse.py then writes results/<scene>.json and results/particles_<scene>.csv
# and prints the table of bench/README.md.
#------------------------------------------------------------------------------
cd "$(dirname "${BASH_SOURCE[0]}")/../.." || exit 1
root="$(pwd -P)"
# shellcheck disable=SC1091
. etc/bashrc || exit 1

scenes="sphereSplash cubeSplash"
work=/tmp/bench-scenes
endTime=
while [ "$#" -gt 0 ]
do
    case "$1" in
        --scenes) scenes="$2"; shift 2 ;;
        --work) work="$2"; shift 2 ;;
        --end-time) endTime="$2"; shift 2 ;;
        *) echo "run.sh: unknown option '$1'" 1>&2; exit 1 ;;
    esac
done

# The binaries of this moment
snapshot="$work/build"
rm -rf "$snapshot"
mkdir -p "$snapshot/bin" "$snapshot/lib"
cp "$FOAM_USER_APPBIN/hybridInterFoam" "$FOAM_USER_APPBIN/hybridSurface" \
    "$snapshot/bin/" || exit 1
cp "$FOAM_USER_LIBBIN"/*.so "$snapshot/lib/" || exit 1
export PATH="$snapshot/bin:$PATH"
export LD_LIBRARY_PATH="$snapshot/lib:$LD_LIBRARY_PATH"
export FOAM_USER_LIBBIN="$snapshot/lib"

for scene in $scenes
do
    case="$work/$scene"
    rm -rf "$case"
    cp -r "$root/tutorials/$scene" "$case" || exit 1
    # Appended (foamDictionary would expand the file's #includeIfPresent)
    cat >> "$case/system/controlDict" <<EOF_PROFILING

profiling
{
    active true; cpuInfo false; memInfo false; sysInfo false;
}
EOF_PROFILING
    if [ -n "$endTime" ]
    then
        # Allrun -full sets the end time: change it in the script's copy
        sed -i "s/-full) endTime=[0-9.]* ;;/-full) endTime=$endTime ;;/" \
            "$case/Allrun" || exit 1
    fi
    echo "run.sh: $scene in $case"
    (cd "$case" && nice -n 10 ./Allrun -full) \
        || { echo "run.sh: $scene failed" 1>&2; exit 1; }
    # The surfaces once more, timed on their own (CPU of the utility)
    (cd "$case" && rm -rf postProcessing/hybridSurface \
        && nice -n 10 /usr/bin/time -f "%U %S %e" -o log.time.hybridSurface \
        hybridSurface -noZero > log.hybridSurface.timed 2>&1) || exit 1
done

exec build/venv/bin/python bench/scenes/analyse.py --work "$work" \
    --scenes "$scenes"
#------------------------------------------------------------------------------
