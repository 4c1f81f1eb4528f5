#!/usr/bin/env bash
# Fuzzes the perception core with libFuzzer, AddressSanitizer and UndefinedBehaviorSanitizer:
# builds the targets of rs_symbol_grounding/fuzz with clang into build/fuzz (apart from
# catkin's Release build) and runs each for as long as asked.
#
#   tools/fuzz.sh <target|all> [seconds]   # default 60 s per target
#   tools/fuzz.sh all 10 --junit-xml FILE  # one test case per target (tools/test.sh)
#   tools/fuzz.sh --list                   # the targets
#
# A target starts from the seeds in rs_symbol_grounding/fuzz/corpus/<target> and keeps what
# it learns in build/fuzz/corpus/<target>. An input that crashes, trips a sanitizer, throws
# anything but std::invalid_argument or takes longer than 20 s is written to
# build/fuzz/findings/<target>/ and fails the run; replay it with
# `build/fuzz/<target> FILE`. Runs under nice -n 10. Exits 0 when no target found anything.
# RS_FUZZ_PCL_TEMPLATES=ON instantiates PCL's templates under the sanitizers as well (a build
# several times as long; rs_symbol_grounding/fuzz/CMakeLists.txt).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
SOURCE="$ROOT/rs_symbol_grounding/fuzz"
BUILD="$ROOT/build/fuzz"
TARGETS=(fuzz_perceive fuzz_segmentation fuzz_features fuzz_labelled_pcd)

usage() {
  sed -n '5,7p' "$0" | sed 's/^# *//' >&2
  exit 2
}

junit=""
positional=()
while (($#)); do
  case "$1" in
    --junit-xml) junit="${2:?--junit-xml needs a file}"; shift 2 ;;
    --list) printf '%s\n' "${TARGETS[@]}"; exit 0 ;;
    -h | --help) usage ;;
    *) positional+=("$1"); shift ;;
  esac
done
((${#positional[@]} >= 1 && ${#positional[@]} <= 2)) || usage
which="${positional[0]}"
seconds="${positional[1]:-60}"
[[ "$seconds" =~ ^[1-9][0-9]*$ ]] || { echo "fuzz.sh: seconds must be a positive integer, not '$seconds'" >&2; exit 2; }
if [[ "$which" == all ]]; then
  selected=("${TARGETS[@]}")
elif printf '%s\n' "${TARGETS[@]}" | grep -qx -- "$which"; then
  selected=("$which")
else
  echo "fuzz.sh: no target '$which' (one of: ${TARGETS[*]}, all)" >&2
  exit 2
fi

mkdir -p "$BUILD"
echo "== fuzz: building ${selected[*]} (clang, ASan, UBSan) in $BUILD"
cmake -S "$SOURCE" -B "$BUILD" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DRS_FUZZ_PCL_TEMPLATES="${RS_FUZZ_PCL_TEMPLATES:-OFF}" -DCMAKE_BUILD_TYPE= >"$BUILD.cmake.log" 2>&1 \
  || { cat "$BUILD.cmake.log"; exit 1; }
make -C "$BUILD" -s -j2 "${selected[@]}"

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:symbolize=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
cases=""
failed=0
for target in "${selected[@]}"; do
  corpus="$BUILD/corpus/$target" findings="$BUILD/findings/$target"
  mkdir -p "$corpus" "$findings"
  log="$BUILD/$target.log"
  echo "== fuzz: $target for $seconds s"
  start=$SECONDS
  status=0
  nice -n 10 "$BUILD/$target" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$findings/" "$corpus" "$SOURCE/corpus/$target" \
    >"$log" 2>&1 || status=$?
  stats="$(grep -E '^stat::(number_of_executed_units|new_units_added)' "$log" | tr '\n' ' ' || true)"
  coverage="$(grep -oE 'cov: [0-9]+ ft: [0-9]+' "$log" | tail -n 1 || true)"
  if ((status == 0)); then
    echo "$target: no finding in $((SECONDS - start)) s; $coverage; $stats"
    cases+="<testcase classname=\"fuzz\" name=\"$target\" time=\"$((SECONDS - start))\"/>"
  else
    failed=1
    finding="$(grep -E '^(==[0-9]+==ERROR|SUMMARY|.*runtime error|artifact_prefix|Test unit written)' "$log" | head -n 3 | tr '\n' ' ')"
    echo "$target: FINDING (exit $status): $finding"
    tail -n 40 "$log"
    message="$(printf '%s' "$finding" | sed 's/&/\&amp;/g; s/"/\&quot;/g; s/</\&lt;/g; s/>/\&gt;/g')"
    cases+="<testcase classname=\"fuzz\" name=\"$target\"><failure message=\"$message\"/></testcase>"
  fi
done
if [[ -n "$junit" ]]; then
  mkdir -p "$(dirname "$junit")"
  printf '<?xml version="1.0" encoding="utf-8"?><testsuite name="fuzz">%s</testsuite>\n' "$cases" >"$junit"
fi
exit $failed
