#!/usr/bin/env bash
# Build the book: execute every notebook in its own process, then build the HTML from the executed copies.
#
# 1. tools/execute_notebooks.py runs each notebook of _toc.yml in a separate process with its own kernel
#    (cwd: the notebook's folder), a per-cell and a per-notebook timeout and one retry of a notebook that
#    stalls, and writes the executed copies to _build/executed/; then it stages the book source in
#    _build/src/ (_config.yml, _toc.yml, book/, the executed notebooks, links to web-assets/ and
#    _build/reports/).
#    Why: on these machines nbclient sometimes waits for a kernel that has already replied and gone idle
#    (seen in about one build of all notebooks in three, a different notebook each time): its wait on the
#    kernel's socket is not woken. The executor polls in 0.5 s slices, which finds such a reply; a stall
#    that remains costs one notebook retry, not a rebuild.
# 2. jupyter-book builds _build/src with execute_notebooks: off (warnings are errors), output in _build/html.
#
# The execute step runs under the notebook lock (/tmp/stiffkit-nb.lock): two kernels at once stall this 2-core
# machine, and two builds in one tree would delete each other's _build/src. The script takes the lock
# itself (do not wrap it in the same flock: it would wait for itself); STIFFKIT_NB_LOCK=none skips it.
# usage: tools/build_book.sh [--execute | --execute-rest | --html]   (default: --execute, then --html)
#   make test runs the steps apart, so that the HTML step, which starts no kernel, runs outside the lock
#   beside the next kernel step; and it executes the chapters only once, under nbval, which records each
#   executed chapter in _build/executed/notebooks/ (tools/nbval_record.py): --execute-rest then executes
#   only the other notebook pages (the intro) and stages the book from both.
set -euo pipefail
mode=all
case "${1:-}" in
  --execute) mode=execute ;;
  --execute-rest) mode=rest ;;
  --html) mode=html ;;
  "") ;;
  *) echo "build_book: unknown option $1 (use --execute, --execute-rest, --html or nothing)" >&2; exit 2 ;;
esac
self="$(cd "$(dirname "$0")" && pwd)/$(basename "$0")"
cd "$(dirname "$self")/.."
lock="${STIFFKIT_NB_LOCK:-/tmp/stiffkit-nb.lock}"
if [[ "$mode" != html && "$lock" != none && -z "${STIFFKIT_NB_LOCK_HELD:-}" ]]; then
  flock -n "$lock" true || echo "build_book: waiting for the notebook lock $lock" >&2
  exec env STIFFKIT_NB_LOCK_HELD=1 flock "$lock" "$self" "$@"
fi
start=$SECONDS executed=
report() {
  local status=$?
  [[ -n "$executed" ]] && echo "build_book: notebooks executed in $((executed - start)) s, HTML built in" \
    "$((SECONDS - executed)) s, total $((SECONDS - start)) s (exit $status)"
}
trap report EXIT
if [[ "$mode" == all || "$mode" == execute ]]; then
  rm -rf _build/html _build/jupyter_execute _build/.doctrees _build/src _build/executed
  mkdir -p _build/reports
  .venv/bin/python tools/execute_notebooks.py --out _build/executed --stage _build/src
elif [[ "$mode" == rest ]]; then
  rm -rf _build/html _build/jupyter_execute _build/.doctrees _build/src
  mkdir -p _build/reports
  .venv/bin/python tools/execute_notebooks.py --out _build/executed --stage _build/src --recorded notebooks
fi
executed=$SECONDS
[[ "$mode" == execute || "$mode" == rest ]] && exit 0
[[ -d _build/src ]] || { echo "build_book: _build/src is missing: run tools/build_book.sh --execute first" >&2; exit 1; }
rm -rf _build/html _build/.doctrees
.venv/bin/jupyter-book build _build/src --path-output . -W -n --keep-going --builder html
