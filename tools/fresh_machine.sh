#!/usr/bin/env bash
# The fresh-machine check: the README's two commands on a Debian 12 with nothing installed.
#   1. builds a minimal Debian 12 root file system (mmdebstrap --variant=minbase) from the
#      Debian mirror this machine reaches;
#   2. puts a clean clone of this repository's HEAD (committed work only) in it;
#   3. gives the chroot what a new machine of this kind has around it and nothing more: the
#      kernel file systems, the name resolver, the host names (a ROS node must reach its own
#      host name), the local CA certificates, and the machine's pip configuration with the
#      local package folders it names (read-only);
#   4. runs `tools/reproduce.sh --quick`, then `tools/test.sh`, in the chroot as root;
#   5. ends with one line: both passed, or which failed and why. Exits 1 if either failed.
# Logs go to the work folder (default /var/tmp/rs_fresh_machine, made anew each run).
#
#   tools/fresh_machine.sh [--dir DIR] [--keep]
#
# --keep leaves the root file system for a look afterwards (chroot DIR/rootfs).
# Environment: FRESH_MIRROR (http://deb.debian.org/debian), FRESH_SECURITY_MIRROR
# (http://deb.debian.org/debian-security).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
DIR=/var/tmp/rs_fresh_machine
keep=0
while (($#)); do
  case "$1" in
    --dir) DIR="${2:?--dir needs a folder}"; shift 2 ;;
    --keep) keep=1; shift ;;
    *) echo "usage: $0 [--dir DIR] [--keep]" >&2; exit 2 ;;
  esac
done
MIRROR="${FRESH_MIRROR:-http://deb.debian.org/debian}"
SECURITY="${FRESH_SECURITY_MIRROR:-http://deb.debian.org/debian-security}"
FS="$DIR/rootfs"
log() { printf '[fresh] %s\n' "$*"; }
verdict() { printf 'fresh machine: %s\n' "$*"; }

[[ $EUID -eq 0 ]] || { verdict "not run: needs root (mmdebstrap, chroot, mounts)"; exit 2; }
if ! command -v mmdebstrap >/dev/null; then
  log "installing mmdebstrap"
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends mmdebstrap \
    >/dev/null || { verdict "not run: mmdebstrap could not be installed"; exit 2; }
fi

mounts=()
cleanup() {
  local i
  for ((i = ${#mounts[@]} - 1; i >= 0; i--)); do
    umount -R "${mounts[$i]}" 2>/dev/null || umount -l "${mounts[$i]}" 2>/dev/null || true
  done
  if ((keep == 0)) && [[ -d "$FS" ]]; then rm -rf --one-file-system "$FS"; fi
}
trap cleanup EXIT
bind() { # bind SOURCE [ro]: the same path inside the chroot
  mkdir -p "$FS$1"
  mount --rbind "$1" "$FS$1"
  mount --make-rslave "$FS$1"
  mounts+=("$FS$1")
  if [[ "${2:-}" == ro ]]; then mount -o remount,bind,ro "$FS$1"; fi
}

[[ -d "$FS" ]] && rm -rf --one-file-system "$FS"
mkdir -p "$DIR"
log "building a minimal Debian 12 root file system in $FS"
start=$SECONDS
mmdebstrap --variant=minbase --mode=root bookworm "$FS" \
  "deb $MIRROR bookworm main" "deb $MIRROR bookworm-updates main" \
  "deb $SECURITY bookworm-security main" >"$DIR/mmdebstrap.log" 2>&1 \
  || { verdict "not run: mmdebstrap failed ($DIR/mmdebstrap.log)"; exit 2; }
base_packages=$(chroot "$FS" dpkg-query -W -f='${Status}\n' | grep -c "install ok installed")
log "root file system made in $((SECONDS - start)) s ($base_packages packages)"

log "cloning $(git -C "$ROOT" rev-parse --short HEAD) into /root/rs_stack"
git clone --quiet --no-hardlinks "$ROOT" "$FS/root/rs_stack"

# What surrounds a new machine: kernel file systems, resolver, host names, trust, pip.
for fs in /proc /sys /dev; do bind "$fs"; done
cp /etc/resolv.conf /etc/hosts /etc/hostname "$FS/etc/"
if compgen -G "/usr/local/share/ca-certificates/*.crt" >/dev/null; then
  mkdir -p "$FS/usr/local/share/ca-certificates"
  cp /usr/local/share/ca-certificates/*.crt "$FS/usr/local/share/ca-certificates/"
fi
pip_env=()
for name in $(compgen -e | grep '^PIP_' || true); do pip_env+=("$name=${!name}"); done
pip_files=(/etc/pip.conf /etc/xdg/pip/pip.conf "$HOME/.config/pip/pip.conf" "$HOME/.pip/pip.conf")
for file in "${pip_files[@]}"; do
  [[ -f "$file" ]] || continue
  mkdir -p "$FS$(dirname "$file")"
  cp "$file" "$FS$file"
done
# The absolute paths the pip configuration names: folders bound read-only, files copied.
# The CA bundle is left to the chroot's own ca-certificates package (trust copied above).
mapfile -t named < <(
  { cat "${pip_files[@]}" 2>/dev/null; printf '%s\n' "${pip_env[@]}"; } \
    | grep -oE '(file://)?/[^ "'\'']+' | sed 's|^file://||' | sort -u
)
for path in "${named[@]}"; do
  case "$path" in
    /etc/ssl/*) continue ;;
    # A local index's pages link to files beside it: the index's whole folder.
    */simple | */simple/) path="$(dirname "$path")" ;;
  esac
  if [[ -d "$path" ]]; then
    bind "$path" ro
  elif [[ -f "$path" ]]; then
    mkdir -p "$FS$(dirname "$path")"
    cp "$path" "$FS$path"
  fi
done

run_in() { # run_in LOG COMMAND...: as root in the chroot, a new login's environment
  chroot "$FS" /usr/bin/env -i HOME=/root LANG=C.UTF-8 TERM=dumb \
    PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin "${pip_env[@]}" \
    /bin/bash -c 'cd /root/rs_stack && "$@"' bash "${@:2}" </dev/null >"$1" 2>&1
}

results=()
failed=()
for command in "tools/reproduce.sh --quick" "tools/test.sh"; do
  name="${command%% *}"
  name="$(basename "$name" .sh)"
  log "running $command (log: $DIR/$name.log)"
  start=$SECONDS
  code=0
  # shellcheck disable=SC2086
  run_in "$DIR/$name.log" bash $command || code=$?
  took=$((SECONDS - start))
  if ((code == 0)); then
    results+=("$command ${took} s")
  else
    why="$(grep -E 'error:|FAILED|failed|Error' "$DIR/$name.log" | tail -n 1 | cut -c1-200)"
    failed+=("$command (exit $code after ${took} s: ${why:-see $DIR/$name.log})")
  fi
  log "$command: exit $code in ${took} s"
done

packages=$(chroot "$FS" dpkg-query -W -f='${Status}\n' | grep -c "install ok installed")
closing="$(grep -E '^tests: ' "$DIR/test.log" | tail -n 1 || true)"
summary="$((packages - base_packages)) Debian packages installed; ${closing:-no closing line}"
if ((${#failed[@]})); then
  verdict "FAILED: ${failed[*]}; ${results[*]:+passed: ${results[*]}; }$summary"
  exit 1
fi
verdict "both passed (${results[0]}, ${results[1]}; $summary)"
