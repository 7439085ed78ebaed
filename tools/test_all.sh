#!/usr/bin/env bash
# `make test`: every test of the project, in two lanes on this 2-core machine.
#
# Two Jupyter kernels at once stall these machines (TOOLCHAIN-NOTES), so everything that starts a kernel
# runs one step at a time under the notebook lock (/tmp/stiffkit-nb.lock), in the kernel lane; everything
# else runs beside it, in the other lane:
#
#   kernel lane  nbval (records the executed chapters) ─ book: execute the intro, stage ─ classroom test
#                (JupyterLab) ─ unit tests that start kernels ─ wheel: a report of every example
#   other lane   numba cache ─ unit (kernel-free) ─ wheel: build and install ─ [book staged] ─ book: HTML ─
#                extras ─ browser check of the source listings ─ [classroom test done] ─ browser check of the
#                other pages (no screenshots: `make browser-check` takes them); at nice 10: the kernel lane
#                is the critical path, this one has slack
#
# Each chapter is executed once for both the test and the book: nbval runs it (panels as precomputed
# players, STIFFKIT_PANELS=player) and tools/nbval_record.py writes the executed copy the book is built from
# (a chapter is recorded only when all its cells passed). `make book` executes with tools/execute_notebooks.py.
# Each step's output goes to _build/test-logs/<step>.log; a line per step is printed as it ends, and the
# log of every failed step is printed at the end. Exit status: 0 when every step passed.
# BLAS and numba use one thread each: two lanes on two cores (speed is measured in benchmarks/).
set -uo pipefail
cd "$(dirname "$0")/.."
LOCK="${STIFFKIT_NB_LOCK_FILE:-/tmp/stiffkit-nb.lock}"
LOGS=_build/test-logs
rm -rf "$LOGS"
mkdir -p "$LOGS"
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1 NUMBA_NUM_THREADS=1
MAKE_Q=(make --no-print-directory)
t_start=$SECONDS
# the machine's CPU time (all processes: the step CPU times miss what a step does not wait for, e.g. the
# Chromium and JupyterLab processes of the browser steps): busy and idle seconds, from /proc/stat
cpu_seconds() { awk -v hz="$(getconf CLK_TCK)" '/^cpu /{printf "%d %d\n", ($2+$3+$4+$7+$8+$9)/hz, ($5+$6)/hz}' /proc/stat; }
read -r busy0 idle0 < <(cpu_seconds)

# step NAME CMD...: run CMD with its output in the step's log; one summary line when it ends, with the wall
# time and the CPU time of the step's processes (user + system, of every process it waited for: on two cores
# the sum of the CPU times over both lanes, halved, is the least wall time make test can take)
step() {
  local name=$1 t=$SECONDS status
  shift
  python3 -c 'import resource, subprocess, sys
status = subprocess.call(sys.argv[2:])
u = resource.getrusage(resource.RUSAGE_CHILDREN)
open(sys.argv[1], "w").write(f"{u.ru_utime + u.ru_stime:.0f}")
sys.exit(status)' "$LOGS/.$name.cpu" "$@" >"$LOGS/$name.log" 2>&1
  status=$?
  printf '%-16s %5d s  cpu %4s s   %s   (%s)\n' "$name" $((SECONDS - t)) "$(cat "$LOGS/.$name.cpu" 2>/dev/null || echo ?)" \
    "$([[ $status == 0 ]] && echo ok || echo "FAILED, exit $status")" \
    "$(tail -n 1 "$LOGS/$name.log" | cut -c1-80)" | tee -a "$LOGS/summary"
  [[ $status == 0 ]] || echo "$name" >>"$LOGS/failed"
  return $status
}

WHEEL=(env STIFFKIT_WHEEL_CHECK=1 STIFFKIT_WHEEL_VENV_DIR=_build/wheel-venv STIFFKIT_NB_LOCK="$LOCK"
       .venv/bin/python -m pytest tests/test_wheel.py -q -s)
# wait_for NAME: until the other lane has marked NAME done (0) or failed (1)
wait_for() {
  while [[ ! -e "$LOGS/.$1" && ! -e "$LOGS/.$1-failed" ]]; do sleep 1; done
  [[ -e "$LOGS/.$1" ]]
}
mark() { if [[ $2 == 0 ]]; then touch "$LOGS/.$1"; else touch "$LOGS/.$1-failed"; fi; }

kernel_lane() {
  rm -rf _build/executed
  step nbval flock "$LOCK" "${MAKE_Q[@]}" nbval NBVAL_PANELS=player NBVAL_RECORD=_build/executed/notebooks
  if step book-execute tools/build_book.sh --execute-rest; then mark staged 0; else mark staged 1; fi
  step classroom-test env LAB_SHOTS=top "${MAKE_Q[@]}" lab-check
  mark classroom 0
  step unit-kernel flock "$LOCK" "${MAKE_Q[@]}" unit-kernel
  if wait_for wheel; then
    step wheel-reports "${WHEEL[@]}" -k report_of_every_example
  else
    echo "wheel not installed: its reports skipped" | tee -a "$LOGS/summary"
    echo "wheel-reports (not run)" >>"$LOGS/failed"
  fi
}

other_lane() {
  # the kernel lane is the critical path (nbval, then the classroom test): this lane, which has slack, runs
  # at a lower CPU priority (nice 10), so that where both lanes want a core the kernel lane gets it first
  renice -n 10 -p "$BASHPID" >/dev/null
  step numba-warm "${MAKE_Q[@]}" warm
  step unit "${MAKE_Q[@]}" unit-pure
  # the wheel check in two steps: build and install it now (no kernel), its reports later (under the lock)
  rm -rf _build/wheel-venv
  step wheel-install "${WHEEL[@]}" -k "not report_of_every_example"
  mark wheel $?
  # the browser check of the book's pages waits for the classroom test: JupyterLab, its kernel and Chromium
  # are the step most slowed by a second heavy lane (165 s alone, 292 s beside the whole browser check);
  # beside it run the HTML build and the check of the source listings (_modules/), one page at a time
  if wait_for staged && step book-html tools/build_book.sh --html && step book-extras tools/lab/after_book.sh; then
    step browser-listings "${MAKE_Q[@]}" browser-check BROWSER_SHOTS=no BROWSER_ARGS="--only ^_modules/ --jobs 1"
    wait_for classroom
    step browser-check "${MAKE_Q[@]}" browser-check BROWSER_SHOTS=no BROWSER_ARGS="--skip ^_modules/"
  else
    echo "book not built: browser check skipped" | tee -a "$LOGS/summary"
    echo "browser-check (not run)" >>"$LOGS/failed"
  fi
}

echo "make test: two lanes (kernels one at a time under $LOCK); logs in $LOGS/"
kernel_lane &
k=$!
other_lane &
o=$!
wait $k $o

echo
read -r busy1 idle1 < <(cpu_seconds)
echo "make test: $(( (SECONDS - t_start) / 60 )) min $(( (SECONDS - t_start) % 60 )) s;" \
  "machine CPU busy $((busy1 - busy0)) s, idle $((idle1 - idle0)) s (two cores);" \
  "CPU of the steps' own processes $(awk '{s += $1} END {print s + 0}' "$LOGS"/.*.cpu 2>/dev/null) s" | tee -a "$LOGS/summary"
if [[ -s "$LOGS/failed" ]]; then
  while read -r name; do
    [[ -f "$LOGS/$name.log" ]] || continue
    echo
    echo "===== $name (last 80 lines of $LOGS/$name.log)"
    tail -n 80 "$LOGS/$name.log"
  done <"$LOGS/failed"
  echo
  echo "make test: FAILED: $(tr '\n' ' ' <"$LOGS/failed")"
  exit 1
fi
echo "make test: all steps passed"
