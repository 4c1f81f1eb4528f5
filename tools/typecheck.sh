#!/usr/bin/env bash
# Type-checks the Python of every package with Debian's mypy (mypy 1.0, package mypy)
# and the [tool.mypy] settings of pyproject.toml; exits non-zero on any error. Debian's mypy
# runs on /usr/bin/python3, which sees Debian's numpy (typed) and the untyped libraries that
# pyproject.toml lets through by name (scipy, yaml, rospy, the ROS message packages, ...).
# The pybind11 module rs_symbol_grounding._core carries no types: its stub _core.pyi does,
# and stubtest compares the two once the module is built (tools/setup.sh). It runs first, so
# that a stub out of date leaves no mypy junit file, which tools/test.sh counts as a failure.
# Arguments go to mypy, e.g. --junit-xml FILE (tools/test.sh counts its result).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

DEVEL_PYTHON="$ROOT/devel/lib/python3/dist-packages"
if compgen -G "$DEVEL_PYTHON/rs_symbol_grounding/_core*.so" >/dev/null; then
  echo "== stubtest rs_symbol_grounding._core (its stub against the built module)"
  PYTHONPATH="$DEVEL_PYTHON${PYTHONPATH:+:$PYTHONPATH}" stubtest --mypy-config-file pyproject.toml \
    --allowlist tools/stubtest_allowlist.txt rs_symbol_grounding._core
else
  echo "== stubtest rs_symbol_grounding._core: skipped, the module is not built (tools/setup.sh)"
fi

# Every package's Python, its nodes included (scripts without .py only call their main()).
PACKAGES=(rs_util rs_msgs rs_behavior_recovery rs_symbol_grounding rs_speech en_nav en_behavior en_sim rs_exp)
SOURCES=()
for package in "${PACKAGES[@]}"; do
  SOURCES+=("$package/src/$package")
done
echo "== mypy ${PACKAGES[*]}"
mypy --config-file pyproject.toml "$@" "${SOURCES[@]}"
