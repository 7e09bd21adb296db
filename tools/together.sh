#!/usr/bin/env bash
# Independent steps of `make test` that leave a core idle (pip, ruff and mypy, the fuzzer), run
# at the same time: each argument is a lane, a shell command of one or more tools/step.sh calls
# joined by &&.  A lane's output is held back and printed whole when it ends, in the order
# given, so that each step reads as if it had run alone (its name, time, pass or fail); the
# failed steps and the commands that rerun them are repeated at the end.
#
#   tools/together.sh 'tools/step.sh 2/10 venv "make venv" make venv && tools/step.sh 3/10 ...' \
#                     'tools/step.sh 4/10 firmware "make -C firmware test" make -C firmware test'
set -uo pipefail
dir=$(mktemp -d)
pids=()
trap 'kill "${pids[@]}" 2>/dev/null; rm -rf "$dir"' EXIT
for lane in "$@"; do
    bash -c "$lane" >"$dir/${#pids[@]}" 2>&1 &
    pids+=($!)
done
status=0
failed=()
for i in "${!pids[@]}"; do
    wait "${pids[$i]}"
    lane_status=$?
    cat "$dir/$i"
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
