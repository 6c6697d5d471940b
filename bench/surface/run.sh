#!/bin/bash
#------------------------------------------------------------------------------
# Cost of the liquid surface step: surfaceBench on a 32 x 32 x 48 tank with
# 1e4 to 1e6 spray particles (one core), and the function object's share of
# the pipeJet short run.  Table in bench/surface/results.md.
#
#   bench/surface/run.sh [--counts 10000 100000] [--no-share]
#
# Builds the benchmark with wmake (not part of Allwmake), then runs it.
#------------------------------------------------------------------------------
cd "${0%/*}" || exit 1
# shellcheck disable=SC1091
. ../../etc/bashrc || exit 1

wmake . > log.wmake 2>&1 || { cat log.wmake; exit 1; }
exec nice -n 10 ../../build/venv/bin/python run.py "$@"
#------------------------------------------------------------------------------
