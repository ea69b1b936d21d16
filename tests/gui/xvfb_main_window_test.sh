#!/bin/sh
# gui: `ulel gui` on a real X display (Xvfb through xvfb-run, the xcb platform: not offscreen). The main
# window must appear (mapped, titled, at a usable size) on a new database, where it shows the first-admin
# screen, and the station must write nothing to stderr (no Qt warning, no missing font or platform plug-in).
# Usage: $0 path/to/ulel
set -u
ulel="$1"
for tool in xvfb-run xwininfo xauth; do
  command -v "$tool" >/dev/null 2>&1 || { echo "FAIL: $tool is missing (.ci/packages has xvfb, xauth, x11-utils)"; exit 1; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -m 700 "$work/runtime"
# What a desktop session provides, and a home of its own (settings, the per-user database directory).
export XDG_RUNTIME_DIR="$work/runtime" HOME="$work/home"
mkdir -p "$HOME"
unset QT_QPA_PLATFORM

cat >"$work/inside.sh" <<'EOF'
#!/bin/sh
# Runs inside xvfb-run: DISPLAY is the Xvfb server's.
set -u
"$1" gui --db "$2/station.db" 2>"$2/stderr" >"$2/stdout" &
gui=$!
found=""
i=0
while [ $i -lt 120 ]; do
  if ! kill -0 "$gui" 2>/dev/null; then echo "FAIL: ulel gui exited before its window appeared"; break; fi
  if xwininfo -name "ULEL therapy station" >"$2/window" 2>/dev/null; then found=1; break; fi
  i=$((i + 1))
  sleep 0.5
done
# Let it settle (first paint, fonts) before reading its state and stderr.
[ -n "$found" ] && sleep 2 && xwininfo -name "ULEL therapy station" >"$2/window" 2>/dev/null
kill "$gui" 2>/dev/null
wait "$gui" 2>/dev/null
[ -n "$found" ]
EOF
chmod +x "$work/inside.sh"

xvfb-run -a -s "-screen 0 1280x800x24" "$work/inside.sh" "$ulel" "$work"
rc=$?
fail=0
if [ $rc -ne 0 ]; then
  echo "FAIL: the main window \"ULEL therapy station\" did not appear within 60 s"
  fail=1
else
  cat "$work/window"
  grep -q "Map State: IsViewable" "$work/window" || { echo "FAIL: the main window is not mapped (viewable)"; fail=1; }
  w=$(sed -n 's/^ *Width: \([0-9]*\)$/\1/p' "$work/window")
  h=$(sed -n 's/^ *Height: \([0-9]*\)$/\1/p' "$work/window")
  if [ -z "$w" ] || [ -z "$h" ] || [ "$w" -lt 800 ] || [ "$h" -lt 500 ]; then
    echo "FAIL: the main window is ${w:-?}x${h:-?} px, smaller than 800x500 on a 1280x800 screen"
    fail=1
  fi
fi
if [ -s "$work/stderr" ]; then
  echo "FAIL: ulel gui wrote to stderr:"
  cat "$work/stderr"
  fail=1
fi
[ -f "$work/station.db" ] || { echo "FAIL: the station did not create its database"; fail=1; }
[ $fail -eq 0 ] && echo "PASS: the main window appeared (${w}x${h} px) and stderr stayed empty"
exit $fail
