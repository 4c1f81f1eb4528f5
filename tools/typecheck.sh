#!/usr/bin/env bash
# Type-checks the ROS-free libraries rs_util and rs_behavior_recovery with Debian's mypy
# (mypy 1.0, package mypy) and the [tool.mypy] settings of pyproject.toml; exits non-zero
# on any error. Debian's mypy runs on /usr/bin/python3, which sees Debian's numpy (typed)
# and the untyped scipy, yaml and matplotlib that pyproject.toml lets through.
# Arguments go to mypy, e.g. --junit-xml FILE (tools/test.sh counts its result).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

echo "== mypy rs_util rs_behavior_recovery rs_speech (its ROS-free core)"
mypy --config-file pyproject.toml "$@" \
  rs_util/src/rs_util rs_behavior_recovery/src/rs_behavior_recovery \
  rs_speech/src/rs_speech --exclude '_node\.py$' --exclude 'microphone\.py$'

