#!/bin/bash
# Share of a splash run's time spent in the particle cloud.
cd "$(dirname "${BASH_SOURCE[0]}")/../.." || exit 1
# shellcheck disable=SC1091
. etc/bashrc || exit 1
exec build/venv/bin/python bench/cloudShare/run.py "$@"
