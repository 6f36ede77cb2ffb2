#!/usr/bin/env bash
# The README's run command: build, then open PathLab on the default Cornell box.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
exec build/pathlab "$@"
