#!/usr/bin/env bash
# One step of `make test`: print which step runs, run it and time it; on a failure, name the
# step and the one command that reruns it.
#
#   tools/step.sh NUMBER NAME RERUN COMMAND...     e.g. tools/step.sh 5/10 "unit tests" ".venv/bin/python -m pytest -n 2 tests" .venv/bin/python -m pytest -n 2 tests
set -uo pipefail
number=$1 name=$2 rerun=$3
shift 3
start=$SECONDS
printf '\n==> [%s] %s\n' "$number" "$name"
"$@"
status=$?
if [ "$status" -ne 0 ]; then
    printf '\n==> FAILED at step [%s] %s (exit status %d, after %d s)\n' \
        "$number" "$name" "$status" "$((SECONDS - start))" >&2
    printf '==> rerun this step with: %s\n' "$rerun" >&2
    exit "$status"
fi
printf '==> [%s] %s: passed in %d s\n' "$number" "$name" "$((SECONDS - start))"
