#!/bin/bash
# Interrupted runs, the heavier case: the splash scene killed with SIGKILL
# at seeded points and restarted, against the uninterrupted run.
#   bench/restart/run.sh [--nx 64] [--end-time 0.08] [--kills 6] [--seed 7]
cd "$(dirname "${BASH_SOURCE[0]}")/../.." || exit 1
# shellcheck disable=SC1091
. etc/bashrc || exit 1
exec nice -n 10 build/venv/bin/python bench/restart/run.py "$@"
