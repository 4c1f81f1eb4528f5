#!/usr/bin/env bash
# Starts a private Dask cluster on loopback for the tests of the sweeps and of the dataset
# renderer on a cluster (docs/sweeps.md): a scheduler and two single-threaded workers, each
# run by the workspace's interpreter (.venv/bin/python) with devel/setup.bash sourced, as
# any worker of the stack must be. It prints the scheduler's address:
#   1. picks a free port on 127.0.0.1 (or $RS_DASK_PORT);
#   2. starts dask-scheduler there and two dask-worker processes (with their nannies),
#      their logs and pids in $RS_DASK_DIR (default build/dask_cluster of this tree);
#   3. waits until both workers have joined.
# "tools/start_dask.sh stop" stops them (by the pids it wrote), politely first.
#
# Use:  eval "$(tools/start_dask.sh --export)"   # sets RS_DASK_SCHEDULER=tcp://127.0.0.1:PORT
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
DIR="${RS_DASK_DIR:-$ROOT/build/dask_cluster}"
PYTHON="$ROOT/.venv/bin/python"
WORKERS=2
mode="${1:-start}"

log() { printf '[dask] %s\n' "$*" >&2; }

stop() {
  local pid
  for name in worker-1 worker-2 scheduler; do
    [[ -s "$DIR/$name.pid" ]] || continue
    pid="$(cat "$DIR/$name.pid")"
    # Only a process of ours: a pid left from before a reboot may be another program's now.
    if kill -0 "$pid" 2>/dev/null && tr '\0' ' ' <"/proc/$pid/cmdline" | grep -q distributed.cli; then
      kill -TERM "$pid" 2>/dev/null || true
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.2; done
      kill -0 "$pid" 2>/dev/null && kill -KILL "$pid" 2>/dev/null || true
    fi
    rm -f "$DIR/$name.pid"
  done
}

case "$mode" in
  start | --export) ;;
  stop) stop; log "stopped"; exit 0 ;;
  *) echo "usage: $0 [start|--export|stop]" >&2; exit 2 ;;
esac

set +u
# shellcheck disable=SC1091
source "$ROOT/devel/setup.bash"
set -u
export MPLBACKEND=Agg
mkdir -p "$DIR"
stop  # a cluster left by an earlier run goes first
PORT="${RS_DASK_PORT:-$("$PYTHON" -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')}"
ADDRESS="tcp://127.0.0.1:$PORT"

log "starting a scheduler on $ADDRESS and $WORKERS workers"
"$PYTHON" -m distributed.cli.dask_scheduler --host 127.0.0.1 --port "$PORT" --no-dashboard \
  >"$DIR/scheduler.log" 2>&1 &
echo $! >"$DIR/scheduler.pid"
for n in $(seq "$WORKERS"); do
  "$PYTHON" -m distributed.cli.dask_worker "$ADDRESS" --host 127.0.0.1 --nthreads 1 \
    --no-dashboard --name "test-worker-$n" --local-directory "$DIR/worker-$n" \
    >"$DIR/worker-$n.log" 2>&1 &
  echo $! >"$DIR/worker-$n.pid"
done

if ! "$PYTHON" - "$ADDRESS" "$WORKERS" <<'PY'; then
import sys

from distributed import Client

with Client(sys.argv[1], timeout="60s") as client:
    client.wait_for_workers(int(sys.argv[2]), timeout=120)
PY
  tail -n 20 "$DIR"/*.log >&2
  stop
  log "the cluster did not come up"
  exit 1
fi
log "ready: $ADDRESS (logs in $DIR)"
if [[ "$mode" == --export ]]; then
  printf 'export RS_DASK_SCHEDULER=%q\n' "$ADDRESS"
else
  echo "RS_DASK_SCHEDULER=$ADDRESS"
fi
