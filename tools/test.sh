#!/usr/bin/env bash
# Sets the workspace up (tools/setup.sh) and runs every test:
#   - pytest for the ROS-free modules of each package, mypy (tools/typecheck.sh),
#   - the C++ unit tests and rostests registered with catkin (make run_tests),
#   - the cross-package rostests in tests/, each launched with its own roscore by rostest.
# The fleet tests of the experience store get a PostgreSQL server of their own
# (tools/start_postgres.sh, loopback only), the cluster tests a Dask cluster of their own
# (tools/start_dask.sh: a scheduler and two workers on loopback).
# Ends with one line "tests: N passed, N failed" and exits non-zero when anything failed.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
bash tools/setup.sh

set +u
# shellcheck disable=SC1091
source devel/setup.bash
set -u
PYTHON="$ROOT/.venv/bin/python"
RESULTS="$ROOT/build/test_results"
rm -rf "$RESULTS"
mkdir -p "$RESULTS"
# Plots are drawn without a screen.
export MPLBACKEND=Agg
status=0

# A real PostgreSQL on loopback for the fleet tests of the experience store, and a Dask
# scheduler with two workers on loopback for the sweeps and the dataset on a cluster
# (RS_DASK_SCHEDULER); both stopped at exit.
trap 'bash tools/start_dask.sh stop >/dev/null 2>&1 || true
      bash tools/start_postgres.sh stop >/dev/null 2>&1 || true' EXIT
eval "$(bash tools/start_postgres.sh --export)"
eval "$(bash tools/start_dask.sh --export)"

echo "== pytest"
# Exit 5 (nothing collected) is a failure as well; the verdict below says so.
"$PYTHON" -m pytest -q -p no:cacheprovider --junitxml="$RESULTS/pytest.xml" || status=1
"$PYTHON" tools/test_results.py junit pytest "$RESULTS/pytest.xml" "$RESULTS" || status=1

bash tools/typecheck.sh --junit-xml "$RESULTS/mypy.xml" || status=1
"$PYTHON" tools/test_results.py junit mypy "$RESULTS/mypy.xml" "$RESULTS" || status=1

echo "== catkin run_tests"
make -C build -s run_tests >"$RESULTS/run_tests.log" 2>&1 || { tail -n 40 "$RESULTS/run_tests.log"; status=1; }
"$PYTHON" tools/test_results.py junit gtest_core "$RESULTS/rs_symbol_grounding/gtest-test_core.xml" \
  "$RESULTS" || status=1

echo "== rostest tests/"
# A rostest counts as passed only if its test nodes ran tests and no required node died,
# whatever rostest's own RESULT line says (tools/test_results.py).
while IFS= read -r launch; do
  name="$(basename "$(dirname "$launch")")_$(basename "$launch" .test)"
  echo "-- $launch"
  rostest --results-base-dir="$RESULTS/rostest" --results-filename="$name.xml" "$launch" \
    >"$RESULTS/$name.log" 2>&1 || { tail -n 40 "$RESULTS/$name.log"; status=1; }
  grep -E "SUMMARY|RESULT|TESTS:|ERRORS:|FAILURES:" "$RESULTS/$name.log" | tr '\n' ' '; echo
  "$PYTHON" tools/test_results.py rostest "$name" "$RESULTS/$name.log" "$RESULTS" || status=1
done < <(find tests -name '*.test' | sort)

# One closing line over every junit file written above.
"$PYTHON" tools/test_results.py summary "$RESULTS" || status=1
exit $status
