#!/usr/bin/env bash
# Sets the workspace up (tools/setup.sh) and runs every test:
#   - pytest for the ROS-free modules of each package, mypy (tools/typecheck.sh),
#   - the C++ unit tests and rostests registered with catkin (make run_tests),
#   - each libFuzzer target of the perception core briefly (tools/fuzz.sh),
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
# The rostests' datasets, templates and recordings (RS_TEST_TMP, /tmp when unset) go to this
# run's own folder: runs of other clones on the same machine write the same /tmp names.
export RS_TEST_TMP="$RESULTS/tmp"
mkdir -p "$RS_TEST_TMP"
status=0

# A real PostgreSQL on loopback for the fleet tests of the experience store, and a Dask
# scheduler with two workers on loopback for the sweeps and the dataset on a cluster
# (RS_DASK_SCHEDULER); both stopped at exit.
trap 'bash tools/start_dask.sh stop >/dev/null 2>&1 || true
      bash tools/start_postgres.sh stop >/dev/null 2>&1 || true' EXIT
eval "$(bash tools/start_postgres.sh --export)"
eval "$(bash tools/start_dask.sh --export)"

# Independent parts run side by side, each on its own share of the cores: pytest's test files
# spread over RS_TEST_JOBS workers (pytest-xdist, a file's tests in one worker, so that a
# file's shared server or cluster is used by one test at a time), beside mypy, catkin's
# tests and a short run of each fuzz target, and beside the cross-package rostests,
# RS_TEST_JOBS at a time, each on a master of its own (most of their time is waiting on
# their worlds' clocks and timers, so they fill the cores the others leave idle). The others
# run 5 nice levels below them: a rostest's world and learner get the core when they wake, so
# that its timings (a recovery's duration, simulated time against a wall-time limit) are
# those of a machine running it alone.
JOBS="${RS_TEST_JOBS:-$(nproc)}"
[[ "$JOBS" =~ ^[1-9][0-9]*$ ]] || { echo "test.sh: RS_TEST_JOBS must be a positive integer, not '$JOBS'" >&2; exit 2; }
# The CPU seconds (user + sys) of this shell's finished children so far (bash's `times`), in
# CPU: the stage lines and each part's .cpu file give the work, not only the wall. It must run
# in the shell itself: in a command substitution it would count that subshell's children alone.
children_cpu() {
  local file="$RESULTS/.times.$BASHPID"
  times >"$file"
  CPU=$(awk 'function s(t) { split(t, a, "m"); sub("s", "", a[2]); return a[1] * 60 + a[2] }
       NR == 2 { printf "%.0f\n", s($1) + s($2) }' "$file")
  rm -f "$file"
}
stage_start() { stage_began=$SECONDS; children_cpu; stage_cpu=$CPU; echo "== $1"; }
stage_end() { children_cpu; echo "== $1: $((SECONDS - stage_began)) s wall, $((CPU - stage_cpu)) s CPU"; }

stage_start "pytest on $JOBS workers; mypy, catkin run_tests, fuzzing and the rostests beside it"
# Exit 5 (nothing collected) is a failure as well; the verdict below says so.
{
  status=0
  nice -n 5 "$PYTHON" -m pytest -q -p no:cacheprovider -n "$JOBS" --dist loadfile \
    --junitxml="$RESULTS/pytest.xml" >"$RESULTS/pytest.log" 2>&1 || status=$?
  echo "$status" >"$RESULTS/pytest.rc"
  children_cpu
  echo "$CPU" >"$RESULTS/pytest.cpu"
} &
pytest_pid=$!
{
  # Each part's status is kept, not fatal: a type error must not skip the C++ tests.
  rc=0
  nice -n 5 bash tools/typecheck.sh --junit-xml "$RESULTS/mypy.xml" >"$RESULTS/mypy.log" 2>&1 || rc=$?
  echo $rc >"$RESULTS/mypy.rc"
  children_cpu
  mypy_cpu=$CPU
  echo "$mypy_cpu" >"$RESULTS/mypy.cpu"
  rc=0
  nice -n 5 make -C build -s run_tests >"$RESULTS/run_tests.log" 2>&1 || rc=$?
  echo $rc >"$RESULTS/run_tests.rc"
  children_cpu
  run_tests_cpu=$((CPU - mypy_cpu))
  echo "$run_tests_cpu" >"$RESULTS/run_tests.cpu"
  # Each fuzz target of the perception core for 10 s (tools/fuzz.sh builds them first).
  rc=0
  nice -n 5 bash tools/fuzz.sh all 10 --junit-xml "$RESULTS/fuzz.xml" >"$RESULTS/fuzz.log" 2>&1 || rc=$?
  echo $rc >"$RESULTS/fuzz.rc"
  children_cpu
  echo $((CPU - mypy_cpu - run_tests_cpu)) >"$RESULTS/fuzz.cpu"
} &
beside_pid=$!
# The cross-package rostests run beside all of it, $JOBS at a time, the longest first (their
# last measured wall times), the rest by name. A rostest counts as passed only if its test
# nodes ran tests and no required node died, whatever rostest's own RESULT line says
# (tools/test_results.py). rostest starts each master on a free port of its own, so that runs
# side by side do not meet, nor meet the servers and files of the pytest run.
LONGEST_ROSTESTS=(recovery_layer/recovery_layer.test brain/brain_ground_truth.test
  recovery_layer/recovery_layer_kill.test replay/replay_symbolic.test replay/replay_perception.test
  speech/speech_teaching.test replay/replay_perception_calibrated.test)
rostest_one() {
  local launch="$1" name rc=0
  name="$(basename "$(dirname "$launch")")_$(basename "$launch" .test)"
  rostest --results-base-dir="$RESULTS/rostest" --results-filename="$name.xml" "$launch" \
    >"$RESULTS/$name.log" 2>&1 || rc=$?
  echo $rc >"$RESULTS/$name.rc"
  children_cpu
  echo "$CPU" >"$RESULTS/$name.cpu"
}
# Rostests of data kept outside git (docs/perception.md says how to fetch it) are not started
# without it: each counts as one skipped case that names what is missing.
declare -A NEEDS=([tests/real_camera/real_camera_bag.test]="${RS_WORKSPACE:-$ROOT}/data/mOSD/learn")
lacks_data() { [[ -n "${NEEDS[$1]:-}" && ! -d "${NEEDS[$1]}" ]]; }
mapfile -t launches < <(
  printf 'tests/%s\n' "${LONGEST_ROSTESTS[@]}"
  find tests -name '*.test' | sort | grep -vxF -f <(printf 'tests/%s\n' "${LONGEST_ROSTESTS[@]}")
)
{
  running=()
  for launch in "${launches[@]}"; do
    [[ -f "$launch" ]] || continue
    lacks_data "$launch" && continue
    while ((${#running[@]} >= JOBS)); do
      wait -n || true
      alive=()
      for pid in "${running[@]}"; do kill -0 "$pid" 2>/dev/null && alive+=("$pid"); done
      running=("${alive[@]}")
    done
    rostest_one "$launch" &
    running+=($!)
  done
  wait
} &
rostests_pid=$!
wait "$pytest_pid" || true
[[ "$(cat "$RESULTS/pytest.rc")" == 0 ]] || status=1
echo "-- pytest: $((SECONDS - stage_began)) s wall, $(cat "$RESULTS/pytest.cpu") s CPU"
# Its failures in full when there are any (up to 2000 lines), else its closing lines.
if grep -q '^=* FAILURES =*$' "$RESULTS/pytest.log"; then
  sed -n '/^=* FAILURES =*$/,$p' "$RESULTS/pytest.log" | head -n 2000
else
  tail -n 30 "$RESULTS/pytest.log"
fi
"$PYTHON" tools/test_results.py junit pytest "$RESULTS/pytest.xml" "$RESULTS" || status=1
wait "$beside_pid" || true
echo "-- mypy, catkin run_tests, fuzz: $(cat "$RESULTS/mypy.cpu"), $(cat "$RESULTS/run_tests.cpu"), $(cat "$RESULTS/fuzz.cpu") s CPU"
echo "-- mypy"
tail -n 20 "$RESULTS/mypy.log"
[[ "$(cat "$RESULTS/mypy.rc")" == 0 ]] || status=1
"$PYTHON" tools/test_results.py junit mypy "$RESULTS/mypy.xml" "$RESULTS" || status=1
echo "-- catkin run_tests"
[[ "$(cat "$RESULTS/run_tests.rc")" == 0 ]] || { tail -n 40 "$RESULTS/run_tests.log"; status=1; }
"$PYTHON" tools/test_results.py junit gtest_core "$RESULTS/rs_symbol_grounding/gtest-test_core.xml" \
  "$RESULTS" || status=1
echo "-- fuzz"
tail -n 10 "$RESULTS/fuzz.log"
[[ "$(cat "$RESULTS/fuzz.rc")" == 0 ]] || status=1
"$PYTHON" tools/test_results.py junit fuzz "$RESULTS/fuzz.xml" "$RESULTS" || status=1
wait "$rostests_pid" || true
echo "-- rostest tests/: $((SECONDS - stage_began)) s wall after the start"
for launch in "${launches[@]}"; do
  [[ -f "$launch" ]] || continue
  name="$(basename "$(dirname "$launch")")_$(basename "$launch" .test)"
  if lacks_data "$launch"; then
    "$PYTHON" tools/test_results.py skipped "$name" "no ${NEEDS[$launch]}" "$RESULTS" || status=1
    continue
  fi
  echo "-- $launch ($(cat "$RESULTS/$name.cpu" 2>/dev/null) s CPU)"
  [[ "$(cat "$RESULTS/$name.rc" 2>/dev/null)" == 0 ]] || { tail -n 40 "$RESULTS/$name.log"; status=1; }
  grep -E "SUMMARY|RESULT|TESTS:|ERRORS:|FAILURES:" "$RESULTS/$name.log" | tr '\n' ' '; echo
  "$PYTHON" tools/test_results.py rostest "$name" "$RESULTS/$name.log" "$RESULTS" || status=1
done
stage_end "pytest, mypy, catkin run_tests, fuzzing and the rostests"


# The slowest 20 test cases of every runner, then one closing line over every junit file.
"$PYTHON" tools/test_results.py slowest "$RESULTS" 20
"$PYTHON" tools/test_results.py summary "$RESULTS" || status=1
exit $status
