#!/bin/bash
# Run the no-cloud overhead bench with the project environment.
cd "$(dirname "${BASH_SOURCE[0]}")/../.." || exit 1
# shellcheck disable=SC1091
. etc/bashrc || exit 1
exec build/venv/bin/python bench/interFoamOverhead/run.py "$@"
