#!/usr/bin/env bash
# Create or update the virtual environment .venv in the repository root and install smedirl.
# Usage: bash scripts/setup.sh [--dev]    (every optional part: the `all` extra; --dev also
# installs the test tools and, as root with apt-get, Debian's chromium for the browser tests)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
python="${PYTHON:-python3}"
if [ ! -x .venv/bin/python ]; then
    "$python" -m venv .venv
fi
dev=""
if [ "${1:-}" = "--dev" ]; then dev=",dev"; fi
# the browser tests (tests/web) drive Debian's chromium: install it where we may
if [ -n "$dev" ] && ! command -v chromium >/dev/null && command -v apt-get >/dev/null && [ "$(id -u)" = 0 ]; then
    { apt-get update -q >/dev/null && apt-get install -y -q chromium >/dev/null; } || echo "setup.sh: could not install chromium; tests/web will skip" >&2
fi
.venv/bin/python -m pip install --quiet --upgrade pip
.venv/bin/python -m pip install --quiet -c constraints.txt -e ".[all${dev}]"
