#!/usr/bin/env bash
# One step of `make test`: print which step runs, run it and time it (wall clock, and the CPU
# time of its processes: on a shared machine the first depends on the load, the second less);
# on a failure, name the step and the one command that reruns it.
#
#   tools/step.sh NUMBER NAME RERUN COMMAND...     e.g. tools/step.sh 5/10 "unit tests" ".venv/bin/python -m pytest -n 2 tests" .venv/bin/python -m pytest -n 2 tests
set -uo pipefail
number=$1 name=$2 rerun=$3
shift 3
# The user and system time of the waited-for children into $children [s]: `times` runs here, in
# this shell (in a subshell it would see none); its second line reads e.g. "1m2.500s 0m3.125s".
children_cpu() {
    local file
    file=$(mktemp)
    times >"$file"
    children=$(awk 'NR == 2 { split($1, u, /[ms]/); split($2, s, /[ms]/);
                              printf "%.3f", 60 * u[1] + u[2] + 60 * s[1] + s[2] }' "$file")
    rm -f "$file"
}
# A lane's shell (`bash -c "step && step"`) runs its last step in its own process, whose
# children's time then already holds the steps before: count only what this step adds.
children_cpu
cpu_before=$children
start=$SECONDS
printf '\n==> [%s] %s\n' "$number" "$name"
"$@"
status=$?
children_cpu
cpu=$(awk -v a="$children" -v b="$cpu_before" 'BEGIN { printf "%d", a - b + 0.5 }')
if [ "$status" -ne 0 ]; then
    printf '\n==> FAILED at step [%s] %s (exit status %d, after %d s, CPU %s s)\n' \
        "$number" "$name" "$status" "$((SECONDS - start))" "$cpu" >&2
    printf '==> rerun this step with: %s\n' "$rerun" >&2
    exit "$status"
fi
printf '==> [%s] %s: passed in %d s (CPU %s s)\n' "$number" "$name" "$((SECONDS - start))" "$cpu"
