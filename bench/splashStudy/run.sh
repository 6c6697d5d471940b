#!/bin/bash
# Splash study: stock interFoam and hybridInterFoam on a 2D ball of water
# thrown into a tank at several resolutions, errors against the finest
# interFoam run, against CPU time; CSV, table and plots.
#   bench/splashStudy/run.sh [--resolutions 16 32 64 128] [--reference 128]
#       [--end-time 0.08] [--write-interval 0.004] [--gamma 0.25]
#       [--results DIR] [--summary-only]
# Installs bench/requirements.txt (matplotlib) into build/venv if missing.
cd "$(dirname "${BASH_SOURCE[0]}")/../.." || exit 1
# shellcheck disable=SC1091
. etc/bashrc || exit 1
if ! build/venv/bin/python -c "import matplotlib" 2>/dev/null
then
    build/venv/bin/python -m pip install -q -r bench/requirements.txt || exit 1
fi
exec build/venv/bin/python bench/splashStudy/run.py "$@"
