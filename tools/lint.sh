#!/usr/bin/env bash
# The linters the repository configures, failing on any finding:
#   ruff check and ruff format --check (pyproject.toml) over the Python code, the
#   extension-less node, script and test executables included, and
#   clang-format --dry-run --Werror (.clang-format) over the C++ perception core.
# Run after tools/setup.sh, which installs ruff into .venv and clang-format.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
RUFF="$ROOT/.venv/bin/ruff"

# Executables without .py that ruff would not find by itself: those with a python shebang.
scripts=()
while IFS= read -r -d '' file; do
  head -n 1 "$file" | grep -q '^#!.*python' && scripts+=("$file")
done < <(git ls-files -z -- '*/nodes/*' '*/scripts/*' 'tests/*' ':!*.*')

status=0
echo "== ruff check (. and ${#scripts[@]} scripts)"
"$RUFF" check --no-cache . "${scripts[@]}" || status=1
echo "== ruff format --check"
"$RUFF" format --check --no-cache . "${scripts[@]}" || status=1
echo "== clang-format --dry-run --Werror"
mapfile -t sources < <(git ls-files -- '*.cpp' '*.hpp' '*.h')
clang-format --dry-run --Werror "${sources[@]}" || status=1
((status == 0)) && echo "lint: clean"
exit $status
