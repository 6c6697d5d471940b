#!/bin/bash
# Speed-up of a decomposed drop splash on 2 processors over the serial run.
cd "$(dirname "${BASH_SOURCE[0]}")/../.." || exit 1
# shellcheck disable=SC1091
. etc/bashrc || exit 1
exec build/venv/bin/python bench/parallelSpeedup/run.py "$@"
