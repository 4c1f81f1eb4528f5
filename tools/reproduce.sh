#!/usr/bin/env bash
# Sets the workspace up (tools/setup.sh) and runs the main job: the reproduction of the
# thesis experiments, written to results/ (REPORT.md, summary.csv, metrics.csv, figures).
# Arguments go to `rosrun rs_exp reproduce`, e.g. --quick for a first look with fewer runs.
# A full run then measures the benchmarks (each the median of repeated runs), the crash
# test of the experience store and that of the brain into results/metrics.csv, and
# refreshes the report.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
bash tools/setup.sh

set +u
# shellcheck disable=SC1091
source devel/setup.bash
set -u
export MPLBACKEND=Agg
RESULTS="$ROOT/results"
rosrun rs_exp reproduce --out "$RESULTS" "$@"
case " $* " in *" --quick "*) exit 0 ;; esac

PYTHON="$ROOT/.venv/bin/python"
METRICS="$RESULTS/metrics.csv"
echo "benchmarks -> $METRICS"
"$PYTHON" tools/benchmark_fig41.py --out "$RESULTS"
"$PYTHON" tools/benchmark_non_symbolic.py --metrics "$METRICS"
"$PYTHON" tools/benchmark_non_symbolic.py --preset discovery --metrics "$METRICS"
"$PYTHON" tools/benchmark_non_symbolic.py --preset views --metrics "$METRICS"
"$PYTHON" tools/benchmark_symbolic.py --metrics "$METRICS"
"$PYTHON" tools/benchmark_store.py --metrics "$METRICS"
"$PYTHON" tools/crash_test.py --metrics "$METRICS"
nice -n 5 "$PYTHON" tools/brain_crash_test.py --metrics "$METRICS" || echo "brain crash test: a check failed (figures above)"
for fault in disk-full deleted; do
  nice -n 5 "$PYTHON" tools/brain_store_fault_test.py --fault "$fault" --metrics "$METRICS" ||
    echo "brain store-fault test ($fault): a check failed (figures above)"
done
"$PYTHON" tools/benchmark_perception.py --dataset "$ROOT/data/dataset" --metrics "$METRICS"
"$PYTHON" tools/benchmark_node_load.py --dataset "$ROOT/data/dataset" \
  --templates "$ROOT/data/perception/templates.npz" --repeats 3 --metrics "$METRICS"
"$PYTHON" -c "import sys; from rs_exp.report import write_report; print('report:', write_report(sys.argv[1]))" "$RESULTS"
