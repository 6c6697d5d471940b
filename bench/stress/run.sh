#!/bin/bash
# The stress matrix of drop splashes; see run.py.
cd "$(dirname "${BASH_SOURCE[0]}")/../.." || exit 1
# shellcheck disable=SC1091
. etc/bashrc || exit 1
exec build/venv/bin/python bench/stress/run.py "$@"
