#!/usr/bin/env bash
# The simavr harness in its deterministic stdin/stdout mode: the same input must give the same
# replies, byte for byte, on every run; and the control tick must keep its 800 us period.  Then
# the tick's assembly against its C++ reference, bit for bit, on the simulated MCU.
set -euo pipefail
build=${1:-build}
harness=${2:-$build/mbot_sim}
input=$(printf 'G0;\n?;\nG3 a15 b30 c0 d90 e0 f60;\nG3 a15 b30 c0 d120 e0 f60;\nG6 a1 b1;\nG5;\n?;\n')
run() { printf '%s' "$input" | "$harness" --report "$build/smoke-$1.json" "$build/mbot.elf"; }
first=$(run 1)
second=$(run 2)
[[ "$first" == "$second" ]] || { echo "sim smoke: output differs between two runs"; exit 1; }
replies=$(tr -d '\r' <<<"$first" | grep -c -E '^(ok|error:[0-9]+ .*)$')
[[ "$replies" == 7 ]] || { echo "sim smoke: expected 7 terminal replies, got $replies"; echo "$first"; exit 1; }
grep -q '^error:9 joint limit' <<<"$first" || { echo "sim smoke: the ready pose of §2.7 was not rejected"; exit 1; }
python3 - "$build/smoke-1.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
p = r["probe"]
assert p["ticks"] > 100, p
period_us = p["period_cycles"]["mean"] / r["f_cpu"] * 1e6
worst_us = p["high_cycles"]["max"] / r["f_cpu"] * 1e6
assert abs(period_us - 800) < 1, period_us
assert worst_us < 800, worst_us
print(f"sim smoke: 2 identical runs, 7 replies; control tick period {period_us:.2f} us, "
      f"tick mean {p['high_cycles']['mean'] / r['f_cpu'] * 1e6:.1f} us, worst {worst_us:.1f} us")
PY
check=$("$harness" --quiet-ms 3000 --max-ms 20000 "$build/avr_joint_check.elf" </dev/null | tr -d '\r')
echo "$check" | head -1
grep -q '^ok$' <<<"$check" || { echo "the joint step's assembly differs from its C++ reference"; exit 1; }
