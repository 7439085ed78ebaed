#!/usr/bin/env bash
# Build the book (warnings are errors), retrying when a notebook execution hangs.
#
# On these machines nbclient (inside myst-nb) sometimes waits forever for a kernel that has
# already gone idle (seen in about one build in three, on a different notebook each time,
# with ipykernel 6 and 7 alike; py-spy shows the client waiting on its event loop and the
# kernel idle). A hang shows up as a cell timeout (the execution timeout in _config.yml is
# short for that reason). Such a build is retried; any other failure is final.
set -uo pipefail
cd "$(dirname "$0")/.."
attempts=3
for attempt in $(seq 1 $attempts); do
  rm -rf _build/html _build/jupyter_execute _build/.doctrees
  mkdir -p _build/reports
  log="$(mktemp)"
  .venv/bin/jupyter-book build . -W -n --keep-going --builder html 2>&1 | tee "$log"
  status=${PIPESTATUS[0]}
  if [[ $status -eq 0 ]]; then
    rm -f "$log"
    exit 0
  fi
  if grep -q -E "CellTimeoutError|DeadKernelError|Kernel didn't respond|ZMQError" "$log" && [[ $attempt -lt $attempts ]]; then
    echo "build_book: a notebook execution hung (attempt $attempt of $attempts); retrying" >&2
    rm -f "$log"
    pkill -f "ipykernel_launcher.*$(pwd)" 2>/dev/null || true
    continue
  fi
  rm -f "$log"
  exit "$status"
done
