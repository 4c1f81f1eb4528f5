#!/usr/bin/env bash
# Starts a private PostgreSQL 15 server for the experience store of a fleet of robots
# (en_behavior.storage), on loopback only, and prints the database URL:
#   1. installs Debian's postgresql-15 when missing;
#   2. creates a cluster in $RS_PG_DIR/data (default /tmp/rs_experience_pg) owned by the
#      postgres user, listening on 127.0.0.1 only, on $RS_PG_PORT or a free port;
#   3. starts it (as postgres), creates the role $RS_PG_USER (rs_robot) with its password
#      and the database $RS_PG_DB (rs_experience) it owns;
#   4. writes the URL with the password to $RS_PG_DIR/url and a libpq password file to
#      $RS_PG_DIR/pgpass (both mode 600, outside the repository) and prints
#      RS_EXPERIENCE_PG_URL without the password.
# The password is PGPASSWORD if set, else the one this script generated before
# ($RS_PG_DIR/password), else a new random one: it is never in the repository.
# Idempotent: a running server is reused. "tools/start_postgres.sh stop" stops it,
# "tools/start_postgres.sh purge" stops it and removes $RS_PG_DIR.
#
# Use:  eval "$(tools/start_postgres.sh --export)"   # sets RS_EXPERIENCE_PG_URL
#  or:  tools/start_postgres.sh && export RS_EXPERIENCE_PG_URL="$(cat /tmp/rs_experience_pg/url)"
set -euo pipefail

DIR="${RS_PG_DIR:-/tmp/rs_experience_pg}"
DATA="$DIR/data"
SOCKET="$DIR/socket"
ROLE="${RS_PG_USER:-rs_robot}"
DATABASE="${RS_PG_DB:-rs_experience}"
BIN=/usr/lib/postgresql/15/bin
PYTHON=/usr/bin/python3
mode="${1:-start}"

log() { printf '[postgres] %s\n' "$*" >&2; }
as_postgres() { su postgres -s /bin/sh -c "$*"; }
running() { [[ -f "$DATA/PG_VERSION" ]] && as_postgres "$BIN/pg_ctl -D '$DATA' status" >/dev/null 2>&1; }

case "$mode" in
  start | --export) ;;
  stop | purge)
    if running; then
      log "stopping the server in $DATA"
      as_postgres "$BIN/pg_ctl -D '$DATA' -m fast -w stop" >/dev/null
    fi
    if [[ "$mode" == purge ]]; then
      log "removing $DIR"
      rm -rf "$DIR"
    fi
    exit 0
    ;;
  *) echo "usage: $0 [start|--export|stop|purge]" >&2; exit 2 ;;
esac

[[ $EUID -eq 0 ]] || { log "run as root (the server itself runs as the postgres user)"; exit 1; }
if [[ ! -x "$BIN/initdb" ]]; then
  log "installing postgresql-15"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends postgresql-15 >/dev/null
fi

mkdir -p "$DIR"
chmod 755 "$DIR"
install -d -o postgres -g postgres -m 700 "$SOCKET" "$DIR/log"

if [[ ! -f "$DATA/PG_VERSION" ]]; then
  log "creating a cluster in $DATA"
  install -d -o postgres -g postgres -m 700 "$DATA"
  as_postgres "$BIN/initdb -D '$DATA' -U postgres --auth-local=peer --auth-host=scram-sha-256 \
    --encoding=UTF8 --locale=C.UTF-8" >"$DIR/initdb.log" 2>&1 \
    || { cat "$DIR/initdb.log" >&2; exit 1; }
fi

if running; then
  PORT="$(cat "$DIR/port")"
  log "a server is running on 127.0.0.1:$PORT"
else
  PORT="${RS_PG_PORT:-$("$PYTHON" -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')}"
  echo "$PORT" >"$DIR/port"
  log "starting the server on 127.0.0.1:$PORT"
  as_postgres "$BIN/pg_ctl -D '$DATA' -l '$DIR/log/server.log' -w -t 60 start \
    -o \"-c listen_addresses=127.0.0.1 -p $PORT -c unix_socket_directories='$SOCKET'\"" >/dev/null \
    || { tail -n 20 "$DIR/log/server.log" >&2; exit 1; }
fi

if [[ -n "${PGPASSWORD:-}" ]]; then
  PASSWORD="$PGPASSWORD"
elif [[ -s "$DIR/password" ]]; then
  PASSWORD="$(cat "$DIR/password")"
else
  PASSWORD="$("$PYTHON" -c 'import secrets; print(secrets.token_hex(16))')"
fi
(umask 077 && printf '%s\n' "$PASSWORD" >"$DIR/password")

# The role and its database, through the server's own socket (peer authentication). The
# script goes to psql on stdin, so that the password never shows in a process list.
psql_quote() { printf '%s' "$1" | sed "s/[\\\\']/\\\\&/g"; }
{
  printf "\\set role '%s'\n\\set db '%s'\n\\set password '%s'\n" \
    "$(psql_quote "$ROLE")" "$(psql_quote "$DATABASE")" "$(psql_quote "$PASSWORD")"
  cat <<'SQL'
SELECT format('CREATE ROLE %I LOGIN', :'role')
 WHERE NOT EXISTS (SELECT FROM pg_roles WHERE rolname = :'role') \gexec
SELECT format('ALTER ROLE %I PASSWORD %L', :'role', :'password') \gexec
SELECT format('CREATE DATABASE %I OWNER %I', :'db', :'role')
 WHERE NOT EXISTS (SELECT FROM pg_database WHERE datname = :'db') \gexec
SQL
} | as_postgres "$BIN/psql -h '$SOCKET' -p $PORT -U postgres -d postgres -v ON_ERROR_STOP=1 -qtA -f -" >/dev/null

URL="postgresql://$ROLE@127.0.0.1:$PORT/$DATABASE"
ENCODED="$(printf '%s' "$PASSWORD" | "$PYTHON" -c 'import sys, urllib.parse; print(urllib.parse.quote(sys.stdin.read(), safe=""))')"
(umask 077 && printf 'postgresql://%s:%s@127.0.0.1:%s/%s\n' "$ROLE" "$ENCODED" "$PORT" "$DATABASE" >"$DIR/url")
(umask 077 && printf '127.0.0.1:%s:%s:%s:%s\n' "$PORT" "$DATABASE" "$ROLE" "$PASSWORD" >"$DIR/pgpass")
PGPASSFILE="$DIR/pgpass" "$BIN/psql" -h 127.0.0.1 -p "$PORT" -U "$ROLE" -d "$DATABASE" -qtAc 'SELECT 1' >/dev/null \
  || { log "cannot log in as $ROLE"; exit 1; }
log "ready: $URL (password in $DIR/pgpass; URL with password in $DIR/url)"
if [[ "$mode" == --export ]]; then
  printf 'export RS_EXPERIENCE_PG_URL=%q\n' "$(cat "$DIR/url")"
else
  echo "RS_EXPERIENCE_PG_URL=$URL"
  echo "PGPASSFILE=$DIR/pgpass"
fi
