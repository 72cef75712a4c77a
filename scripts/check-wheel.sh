#!/usr/bin/env bash
# The wheel check (CI runs it after the tests; run it by hand the same way): build a wheel,
# install it into a fresh venv made with --system-site-packages (the heavy dependencies already
# installed are reused; the wheel goes in with --no-deps) and, from a folder outside the
# checkout, write editable copies with `init`, validate them, and talk to the robot once.
# Fails if the installed package cannot find its own files or gives no reply.
set -euo pipefail
cd "$(dirname "$0")/.."
export PIP_DISABLE_PIP_VERSION_CHECK=1
check=$(mktemp -d)
trap 'rm -rf "$check"' EXIT
python -m pip wheel --no-deps . -w "$check/wheel"
python -m venv --system-site-packages "$check/venv"
"$check/venv/bin/python" -m pip install --no-deps "$check"/wheel/manigpt_bt-*.whl
mkdir "$check/elsewhere"
(
  cd "$check/elsewhere"
  # The package must come from the venv, not from the checkout's editable install.
  "$check/venv/bin/python" -c 'import sys, manigpt_bt as m; sys.exit(0 if m.__file__.startswith(sys.argv[1]) else f"manigpt_bt imported from {m.__file__}, not from the wheel")' "$check/venv/"
  "$check/venv/bin/manigpt-bt" init site
  "$check/venv/bin/manigpt-bt" tree validate site/trees/*.yaml
  "$check/venv/bin/manigpt-bt" run --say "hand me the apple" | tee run.log
  if ! grep -q '^robot> ' run.log || grep -q 'no reply in time' run.log; then
    echo "wheel check: the installed package gave no reply" >&2
    exit 1
  fi
)
echo "wheel check: OK"
