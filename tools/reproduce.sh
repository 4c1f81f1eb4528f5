#!/usr/bin/env bash
# Sets the workspace up (tools/setup.sh) and runs the main job: the reproduction of the
# thesis experiments, written to results/ (REPORT.md, summary.csv, metrics.csv, figures).
# Arguments go to `rosrun rs_exp reproduce`, e.g. --quick for a first look with fewer runs.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
bash tools/setup.sh

set +u
# shellcheck disable=SC1091
source devel/setup.bash
set -u
export MPLBACKEND=Agg
exec rosrun rs_exp reproduce --out "$ROOT/results" "$@"
