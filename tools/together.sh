#!/usr/bin/env bash
# Independent steps of `make test`, run at the same time so that one fills the core that another
# leaves idle (pip, ruff and mypy, the fuzzer, Sphinx, the slowest notebook's tail).  Each
# argument is a lane: a shell command of one or more tools/step.sh calls joined by &&.  The
# first lane prints as it runs; the output of each other lane is held back and printed whole
# when the first has ended, so that each step reads as if it had run alone (its name, time,
# pass or fail).  The failed steps, with the commands that rerun them, are repeated at the end.
#
#   tools/together.sh 'tools/step.sh 2/10 venv "make venv" make venv && tools/step.sh 3/10 ...' \
#                     'tools/step.sh 4/10 firmware "make -C firmware test" make -C firmware test'
set -uo pipefail
dir=$(mktemp -d)
pids=()
trap 'kill "${pids[@]}" 2>/dev/null; rm -rf "$dir"' EXIT
for lane in "$@"; do
    log="$dir/${#pids[@]}"
    if [ "${#pids[@]}" -eq 0 ]; then
        (set -o pipefail; bash -c "$lane" 2>&1 | tee "$log") &
    else
        bash -c "$lane" >"$log" 2>&1 &
    fi
    pids+=($!)
done
status=0
failed=()
for i in "${!pids[@]}"; do
    wait "${pids[$i]}"
    lane_status=$?
    [ "$i" -eq 0 ] || cat "$dir/$i"
    if [ "$lane_status" -ne 0 ]; then
        failed+=("$i")
        [ "$status" -ne 0 ] || status=$lane_status
    fi
done
for i in "${failed[@]}"; do
    grep -E '^==> (FAILED at step|rerun this step)' "$dir/$i" >&2
done
pids=()
exit "$status"
