#!/bin/bash
# Lobovsky et al. (2014) dam break, H = 300 mm: wall pressure at the
# impact against the experiment, the particles the default cloud seeds and
# the cost per step, stock interFoam against hybridInterFoam with the
# project's default cloud; CSV, table and plots.
#   bench/lobovskyDamBreak/run.sh [--cells-x 161] [--cells-y 60]
#       [--end-time 1.5] [--repeats 1] [--results DIR] [--data DIR]
#       [--keep DIR] [--summary-only]
# Installs bench/requirements.txt (matplotlib) into build/venv if missing.
cd "$(dirname "${BASH_SOURCE[0]}")/../.." || exit 1
# shellcheck disable=SC1091
. etc/bashrc || exit 1
if ! build/venv/bin/python -c "import matplotlib" 2>/dev/null
then
    build/venv/bin/python -m pip install -q -r bench/requirements.txt || exit 1
fi
exec build/venv/bin/python bench/lobovskyDamBreak/run.py "$@"
