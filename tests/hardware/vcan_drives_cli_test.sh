#!/bin/sh
# vcan: `ulel drives simulate` as a separate process on vcan0, then `ulel hardware check` against it:
# three drives with their identity, CiA 402 state, limit switches and "not referenced"; `ulel hardware
# reference --confirm-pose` references them and a check then reads "referenced"; a check with a node that is
# absent reports it and exits 1. Skips (77) where the kernel has no AF_CAN. Usage: $0 path/to/ulel
set -u
ulel="$1"
out=$(mktemp -d)
sim=""
trap '[ -n "$sim" ] && kill "$sim" 2>/dev/null; rm -rf "$out"' EXIT
if ! "$ulel" hardware check --interface vcan0 --timeout-ms 50 >"$out/probe" 2>&1; then
  if grep -q "AF_CAN is not available\|no CAN interface" "$out/probe"; then
    echo "SKIP: $(cat "$out/probe")"
    exit 77
  fi
fi
"$ulel" drives simulate --interface vcan0 --nodes 1,2,3 --period-ms 10 --duration-s 120 >"$out/sim" 2>&1 &
sim=$!
# Wait (generously: the VM is ~100x slower) until the drives answer.
i=0
until "$ulel" hardware check --interface vcan0 --period-ms 10 --timeout-ms 2000 >"$out/check" 2>&1; do
  i=$((i + 1))
  [ $i -ge 20 ] && { echo "FAIL: the simulated drives never answered"; cat "$out/check" "$out/sim"; exit 1; }
  sleep 1
done
cat "$out/check"
fail=0
expect() { grep -q -- "$1" "$out/check" || { echo "FAIL: expected '$1'"; fail=1; }; }
expect "3 of 3 drives found"
expect "node 2: EPOS4 (simulated)"
expect "device type 0x00020192 (CiA 402 drive)"
expect "vendor 0x000000FB"
expect "serial 0x00005103"
expect "CiA 402 state: switch on disabled (statusword 0x0250)"
expect "limit switches: negative released, positive released"
expect "NMT state: pre-operational"
expect "position: not referenced"
# 745 worst-case bits per 10 ms cycle (SYNC + 3 x 8-byte TPDO + 3 x 4-byte RPDO) = 7.45 %, plus four
# heartbeats (65 bits) every 20 ms = 1.3 %.
expect "bus load at 10 ms, 1000000 bit/s: 8.8 % worst case (745 bits per cycle)"
# The referencing step: refused without the operator's confirmation; with it, every drive is referenced and a
# second check reads it back from the drives (they stay referenced while powered).
cat >"$out/device.json" <<'JSON'
{"format": "ulel-device-config", "version": 1,
 "can": {"interface": "vcan0", "period_ms": 10, "timeouts_ms": {"sdo": 2000, "lifecycle": 20000}}}
JSON
"$ulel" hardware reference --db "$out/ulel.db" --device-config "$out/device.json" >"$out/ref" 2>&1
rc=$?
[ $rc -eq 2 ] || { echo "FAIL: reference without --confirm-pose should exit 2, got $rc"; cat "$out/ref"; fail=1; }
"$ulel" hardware reference --db "$out/ulel.db" --device-config "$out/device.json" --confirm-pose >"$out/ref" 2>&1 ||
  { echo "FAIL: hardware reference --confirm-pose"; cat "$out/ref" "$out/sim"; fail=1; }
cat "$out/ref"
grep -q "node 2 (elbow): referenced at 57.3°" "$out/ref" || { echo "FAIL: elbow not referenced"; fail=1; }
"$ulel" hardware check --interface vcan0 --period-ms 10 --timeout-ms 2000 >"$out/check" 2>&1
expect "position: referenced"
"$ulel" hardware check --interface vcan0 --nodes 1,2,9 --period-ms 10 --timeout-ms 500 >"$out/missing" 2>&1
rc=$?
[ $rc -eq 1 ] || { echo "FAIL: a missing node should exit 1, got $rc"; fail=1; }
grep -q "node 9: not found" "$out/missing" || { echo "FAIL: node 9 not reported missing"; cat "$out/missing"; fail=1; }
kill -TERM "$sim"
wait "$sim"
grep -q "^stopped:" "$out/sim" || { echo "FAIL: the simulator did not stop cleanly"; fail=1; }
cat "$out/sim"
exit $fail
