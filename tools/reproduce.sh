#!/usr/bin/env bash
# Sets the workspace up (tools/setup.sh) and runs the main job: the reproduction of the
# thesis experiments, written to results/ (REPORT.md, summary.csv, metrics.csv, figures).
# Arguments go to `rosrun rs_exp reproduce`, e.g. --quick for a first look with fewer runs.
# A full run then measures the benchmarks (each the median of repeated runs) and the crash
# test of the experience store into results/metrics.csv, and refreshes the report. The kill
# tests of the brain (its crash test and the store faults) mostly wait on their brains and
# worlds, each on a master of its own: they run from the start beside everything else,
# nice, their output in results/kill_tests.log, and the report waits for them.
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
PYTHON="$ROOT/.venv/bin/python"
METRICS="$RESULTS/metrics.csv"
KILL_LOG="$RESULTS/kill_tests.log"

kill_tests() {
  nice -n 5 "$PYTHON" tools/brain_crash_test.py --metrics "$METRICS" ||
    echo "brain crash test: a check failed (figures above)"
  for fault in disk-full deleted; do
    nice -n 5 "$PYTHON" tools/brain_store_fault_test.py --fault "$fault" --metrics "$METRICS" ||
      echo "brain store-fault test ($fault): a check failed (figures above)"
  done
}

KILLS=""
case " $* " in
  *" --quick "* | *" -h "* | *" --help "*) ;;
  *)
    mkdir -p "$RESULTS"
    echo "kill tests of the brain: beside the job, output in $KILL_LOG"
    # A session of their own, so that an early end of the job ends them with their nodes.
    export -f kill_tests
    export PYTHON METRICS
    setsid -w bash -c kill_tests >"$KILL_LOG" 2>&1 &
    KILLS=$!
    # SIGINT: each test ends its brains, worlds and master before it exits.
    trap 'kill -INT -- "-$KILLS" 2>/dev/null && wait "$KILLS"; true' EXIT
    ;;
esac

rosrun rs_exp reproduce --out "$RESULTS" "$@"
[ -n "$KILLS" ] || exit 0

echo "benchmarks -> $METRICS"
"$PYTHON" tools/benchmark_fig41.py --out "$RESULTS"
"$PYTHON" tools/benchmark_non_symbolic.py --metrics "$METRICS"
"$PYTHON" tools/benchmark_non_symbolic.py --preset discovery --metrics "$METRICS"
"$PYTHON" tools/benchmark_non_symbolic.py --preset views --metrics "$METRICS"
"$PYTHON" tools/benchmark_symbolic.py --metrics "$METRICS"
"$PYTHON" tools/benchmark_store.py --metrics "$METRICS"
"$PYTHON" tools/crash_test.py --metrics "$METRICS"
"$PYTHON" tools/benchmark_perception.py --dataset "$ROOT/data/dataset" --workers "$(nproc)" --metrics "$METRICS"
"$PYTHON" tools/benchmark_node_load.py --dataset "$ROOT/data/dataset" \
  --templates "$ROOT/data/perception/templates.npz" --repeats 3 --metrics "$METRICS"
echo "kill tests of the brain: waiting for them"
wait "$KILLS" || true
trap - EXIT
grep -E "(crash|store-fault) test.*(PASSED|FAILED|SKIPPED|failed)" "$KILL_LOG" ||
  echo "kill tests of the brain: no verdict; see $KILL_LOG"
"$PYTHON" -c "import sys; from rs_exp.report import write_report; print('report:', write_report(sys.argv[1]))" "$RESULTS"
