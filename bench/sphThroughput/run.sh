#!/bin/bash
#------------------------------------------------------------------------------
# SPH throughput on one core: particle-steps per second of sphMorrisDynamics
# for 1e4, 1e5 and 1e6 particles (about 44 neighbours each).
#
#   bench/sphThroughput/run.sh
#
# Builds the benchmark with wmake (not part of Allwmake), then runs it.
#------------------------------------------------------------------------------
cd "${0%/*}" || exit 1
# shellcheck disable=SC1091
. ../../etc/bashrc || exit 1

wmake -j2 libso ../../src/sphCloud > log.wmake 2>&1 || { cat log.wmake; exit 1; }
wmake . >> log.wmake 2>&1 || { cat log.wmake; exit 1; }

for spec in "10000 40" "100000 40" "1000000 40"
do
    read -r nParticles nSteps <<< "$spec"
    taskset -c 0 sphThroughput -n "$nParticles" -steps "$nSteps" 2>&1 \
        | grep '^nParticles'
done
#------------------------------------------------------------------------------
