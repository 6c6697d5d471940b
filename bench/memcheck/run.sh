#!/bin/bash
#------------------------------------------------------------------------------
# Memory errors: the unit tests and one short case of each kind (2D, 3D with
# polyhedra, with a body, decomposed) under valgrind's memcheck.  README.md
# gives what it runs and what it found.
#
#   bench/memcheck/run.sh [--only unit 2D 3D body parallel] [--keep]
#
# Exits 1 if any run has a memory error or fails.
#------------------------------------------------------------------------------
cd "${0%/*}" || exit 1
# shellcheck disable=SC1091
. ../../etc/bashrc || exit 1

exec nice -n 10 ../../build/venv/bin/python run.py "$@"
#------------------------------------------------------------------------------
