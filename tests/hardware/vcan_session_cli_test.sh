#!/bin/sh
# vcan: a whole therapy session over CAN between two processes at a 5 ms period (at 10 ms the AITSMC tuned for
# 1 kHz saturates and chatters: torque-saturation trips): `ulel drives simulate
# --sync-clock` on vcan0 and `ulel session run --backend canopen --sync-clock-drives` (lockstep with the drives'
# SYNC clock, so the VM's slowness changes nothing but the wall time). 1. A short session completes and is
# stored as backend 'canopen'. 2. A drive fault injected on the drives' clock (--fail) ends the next session
# faulted (exit 3) with the backend-health trip stored with its code. Skips (77) without AF_CAN.
# Usage: $0 path/to/ulel
set -u
ulel="$1"
out=$(mktemp -d)
db="$out/clinic.db"
sim=""
trap '[ -n "$sim" ] && kill "$sim" 2>/dev/null; rm -rf "$out"' EXIT
if ! "$ulel" hardware check --interface vcan0 --timeout-ms 50 >"$out/probe" 2>&1; then
  if grep -q "AF_CAN is not available\|no CAN interface" "$out/probe"; then
    echo "SKIP: $(cat "$out/probe")"
    exit 77
  fi
fi
# The VM is ~100x slower: generous SDO and lifecycle timeouts, and the period of the test. The drives carry
# the patient's arm (1.71 m, 74 kg): with an empty plant the observer reads the missing arm as a spasm.
cat >"$out/device.json" <<'JSON'
{"format": "ulel-device-config", "version": 1,
 "can": {"interface": "vcan0", "period_ms": 5, "timeouts_ms": {"sdo": 2000, "lifecycle": 20000}}}
JSON
"$ulel" patient add --db "$db" --id P-1 --name "Test Patient" --height 1.71 --mass 74 >/dev/null || exit 1
"$ulel" protocol add --db "$db" --id short --name short --joint elbow:30:60:8 --repetitions 1 >/dev/null || exit 1
"$ulel" protocol add --db "$db" --id long --name long --joint elbow:30:60:8 --repetitions 20 >/dev/null || exit 1
fail=0
# What the database holds (Python's sqlite3: the CI image has python3, not the sqlite3 shell).
q() {
  /usr/bin/python3 -c 'import sqlite3, sys
for row in sqlite3.connect(sys.argv[1]).execute(sys.argv[2]): print(" ".join(str(c) for c in row))' "$db" "$1"
}
drives() {
  "$ulel" drives simulate --interface vcan0 --nodes 1,2,3 --period-ms 5 --sync-clock --subject 1.71,74 --duration-s 600 "$@" \
    >"$out/sim" 2>&1 &
  sim=$!
}
session() {
  p="$1"
  shift
  "$ulel" session run --db "$db" --patient P-1 --protocol "$p" --backend canopen --device-config "$out/device.json" \
    --sync-clock-drives --json "$@" >"$out/run" 2>"$out/err"
}
stop_drives() {
  kill -TERM "$sim"
  wait "$sim"
  sim=""
}

drives
# The drives have just powered up (incremental encoders, unreferenced): refused as a usage error, nothing stored.
session short
rc=$?
[ $rc -eq 2 ] || { echo "FAIL: a session on unreferenced drives should exit 2, got $rc"; cat "$out/run" "$out/err"; fail=1; }
grep -q "is not referenced" "$out/err" || { echo "FAIL: no 'not referenced' message"; cat "$out/err"; fail=1; }
[ "$(q "SELECT COUNT(*) FROM sessions")" = "0" ] || { echo "FAIL: a refused session was stored"; fail=1; }
# The arm is at the reference pose (the drives' start pose, the device file's default): confirmed.
session short --confirm-reference-pose
rc=$?
[ $rc -eq 0 ] || { echo "FAIL: the session over CAN exited $rc"; cat "$out/run" "$out/err" "$out/sim"; fail=1; }
grep -q '"status": "completed"' "$out/run" || { echo "FAIL: not completed"; cat "$out/run"; fail=1; }
stop_drives
grep -q "node 2: operational, switch on disabled, brake engaged" "$out/sim" ||
  { echo "FAIL: the drives were not left disabled with the brakes on"; cat "$out/sim"; fail=1; }
stored=$(q "SELECT backend, status FROM sessions ORDER BY id")
[ "$stored" = "canopen completed" ] || { echo "FAIL: stored sessions: $stored"; fail=1; }

# A drive fault 20 s into the drives' clock (start-up runs on the wall clock, then one period per SYNC).
drives --fail 20:fault:2
session long --confirm-reference-pose
rc=$?
[ $rc -eq 3 ] || { echo "FAIL: a faulted session should exit 3, got $rc"; cat "$out/run" "$out/err"; fail=1; }
grep -q '"status": "faulted"' "$out/run" || { echo "FAIL: not faulted"; cat "$out/run" "$out/err"; fail=1; }
trip=$(q "SELECT code, 'joint', joint FROM session_events WHERE kind = 'safety_trip' AND session_id = 2")
echo "$trip" | grep -q "^safety.backend_health joint 1" || { echo "FAIL: stored trips: $trip"; fail=1; }
status=$(q "SELECT backend, status FROM sessions WHERE id = 2")
[ "$status" = "canopen faulted" ] || { echo "FAIL: the faulted session is stored as: $status"; fail=1; }
stop_drives
grep -q "injected fault on node 2" "$out/sim" || { echo "FAIL: the fault was not injected"; cat "$out/sim"; fail=1; }
cat "$out/run" "$out/err"
exit $fail
