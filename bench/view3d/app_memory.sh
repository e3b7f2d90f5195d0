#!/usr/bin/env bash
# The desktop app's memory on an inspection: opens it under Xvfb, waits until the window's
# screenshot is saved (every step done, the 3D surfaces built), and prints the peak of the
# process's anonymous resident memory (RssAnon, sampled every second) and its wall time.
#   bench/view3d/app_memory.sh SHAFTWATCH INSPECTION_DIR [LIMIT_MIB]
# The app is stopped, and the run reported as over, once it passes LIMIT_MIB (default 21000),
# so that a measurement cannot take the machine down.
set -euo pipefail
exe="$(realpath "$1")"
dir="$2"
limit="${3:-21000}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
xvfb-run -a -s "-screen 0 1600x1000x24" "$exe" --inspection "$dir" \
  --screenshot "$work/shot.png" >"$work/log" 2>&1 &
start=$SECONDS
peak=0
over=""
sleep 1
while :; do
  pid="$(pgrep -f -x "$exe --inspection $dir --screenshot $work/shot.png" | head -1 || true)"
  [[ -z "$pid" ]] && break
  rss="$(awk '/^RssAnon/ {print int($2 / 1024)}' "/proc/$pid/status" 2>/dev/null || echo 0)"
  ((rss > peak)) && peak=$rss
  if ((rss > limit)); then
    kill "$pid"
    over=" (stopped: over ${limit} MiB)"
  fi
  sleep 1
done
wait || true
echo "peak RssAnon ${peak} MiB, $((SECONDS - start)) s${over}"
[[ -z "$over" && -s "$work/shot.png" ]] || { cat "$work/log" >&2; exit 1; }
