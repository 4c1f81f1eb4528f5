#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine for the workspace, idempotently:
#   1. the Debian packages that tools/dependencies.txt names, installed only when missing;
#   2. a virtual environment .venv made from /usr/bin/python3 with the system site packages,
#      for what Debian lacks (requirements.txt), refreshed only when that file changes;
#   3. a check of every row of tools/dependencies.txt (executables, Python modules imported
#      by .venv/bin/python, C++ headers): one line naming what is missing and its package;
#   4. the catkin workspace, built into build/ and devel/.
# A second run with everything present only checks and rebuilds what changed.
# Options: --check (steps 2's state and 3 only: install nothing, build nothing).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
TABLE="$ROOT/tools/dependencies.txt"
# The interpreter of every node, test and script: Debian's, which sees rospy.
PYTHON=/usr/bin/python3
VENV="$ROOT/.venv"

check_only=0
case "${1:-}" in
  "") ;;
  --check) check_only=1 ;;
  *) echo "usage: $0 [--check]" >&2; exit 2 ;;
esac

log() { printf '[setup] %s\n' "$*"; }
die() { printf 'setup: error: %s\n' "$*" >&2; exit 1; }

# The table's rows: kind, name, provider (a Debian package, or pip for requirements.txt).
kinds=() names=() providers=()
while read -r kind name provider _key; do
  case "$kind" in "" | "#"*) continue ;; esac
  case "$kind" in deb | exe | py | hdr) ;; *) die "$TABLE: unknown kind '$kind' for '$name'" ;; esac
  [[ -n "$provider" ]] || die "$TABLE: row '$kind $name' names no package"
  kinds+=("$kind") names+=("$name") providers+=("$provider")
done <"$TABLE"

installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }

if ((!check_only)); then
  missing=()
  for provider in $(printf '%s\n' "${providers[@]}" | grep -vx pip | sort -u); do
    installed "$provider" || missing+=("$provider")
  done
  if ((${#missing[@]})); then
    log "installing ${#missing[@]} Debian packages: ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null \
      || die "apt-get could not install: ${missing[*]}"
  else
    log "Debian packages present"
  fi

  stamp="$VENV/.requirements.sha256"
  want="$(sha256sum requirements.txt | cut -d' ' -f1)"
  if [[ ! -x "$VENV/bin/python" ]]; then
    log "creating $VENV from $PYTHON"
    "$PYTHON" -m venv --system-site-packages "$VENV"
  fi
  if [[ "$(cat "$stamp" 2>/dev/null)" != "$want" ]]; then
    log "installing requirements.txt into $VENV"
    "$VENV/bin/python" -m pip install -q --disable-pip-version-check -r requirements.txt \
      || die "pip could not install requirements.txt into $VENV"
    echo "$want" >"$stamp"
  else
    log "virtual environment up to date"
  fi
fi

# Every row, checked as the workspace will use it.
[[ -x "$VENV/bin/python" ]] || die "missing: $VENV (run tools/setup.sh without --check)"
absent=()
modules=()
for i in "${!kinds[@]}"; do
  kind="${kinds[$i]}" name="${names[$i]}" provider="${providers[$i]}"
  from="Debian package $provider"
  [[ "$provider" == pip ]] && from="requirements.txt"
  case "$kind" in
    deb) installed "$name" || absent+=("Debian package $name") ;;
    exe)
      if [[ "$provider" == pip ]]; then
        [[ -x "$VENV/bin/$name" ]] || absent+=("executable $name ($from)")
      else
        command -v "$name" >/dev/null || absent+=("executable $name ($from)")
      fi
      ;;
    py) modules+=("$name=$from") ;;
    hdr)
      [[ -n "$(find /usr/include -path "*/$name" -print -quit 2>/dev/null)" ]] \
        || absent+=("C++ header $name ($from)")
      ;;
  esac
done
# One interpreter start for all modules: the one every node, test and script runs on.
while IFS= read -r line; do
  [[ -n "$line" ]] && absent+=("$line")
done < <("$VENV/bin/python" - "${modules[@]}" <<'PY'
import importlib.util
import sys

for row in sys.argv[1:]:
    module, provider = row.split("=", 1)
    try:
        found = importlib.util.find_spec(module) is not None
    except (ImportError, ValueError):
        found = False
    if not found:
        print(f"Python module {module} ({provider})")
PY
)
if ((${#absent[@]})); then
  joined="$(printf '%s, ' "${absent[@]}")"
  ((check_only)) && die "missing: ${joined%, }"
  die "missing after setup: ${joined%, }"
fi
log "all ${#kinds[@]} dependencies present ($TABLE)"
((check_only)) && exit 0

log "building the catkin workspace"
catkin_make --source "$ROOT" --directory "$ROOT" \
  -DPYTHON_EXECUTABLE="$VENV/bin/python" -DCATKIN_ENABLE_TESTING=ON \
  -DCMAKE_BUILD_TYPE=Release >"$ROOT/build.log" 2>&1 || {
  tail -n 40 "$ROOT/build.log"
  log "build failed; the full log is build.log"
  exit 1
}
log "workspace built (source devel/setup.bash to use it)"
