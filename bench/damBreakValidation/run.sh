#!/bin/bash
# Dam break against Martin & Moyce (1952): stock interFoam and
# hybridInterFoam at several resolutions, errors, run times and plots.
#   bench/damBreakValidation/run.sh [--resolutions 5 10 20] [--solvers ...]
#       [--end-time 0.4] [--write-interval 0.0025] [--results DIR]
#       [--summary-only]
# Installs bench/requirements.txt (matplotlib) into build/venv if missing.
cd "$(dirname "${BASH_SOURCE[0]}")/../.." || exit 1
# shellcheck disable=SC1091
. etc/bashrc || exit 1
if ! build/venv/bin/python -c "import matplotlib" 2>/dev/null
then
    build/venv/bin/python -m pip install -q -r bench/requirements.txt || exit 1
fi
exec build/venv/bin/python bench/damBreakValidation/run.py "$@"
