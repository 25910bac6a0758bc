#!/bin/sh
# run_with_xvfb.sh [-s WIDTHxHEIGHTxDEPTH] [-f FRAMEBUFFER_DIR] command [args...]
#
# Runs a command against a private Xvfb server and stops the server afterwards; the command's
# exit code is returned. Debian's ParaView renders through X11 only (pvbatch
# --force-offscreen-rendering still opens an X display), so rendering tests need a server.
# -f: Xvfb keeps its screen in FRAMEBUFFER_DIR/Xvfb_screen0 (XWD format, updated as the screen
# changes): a picture of whole windows, which ParaView's own screenshots (views only) cannot take.
#
# Why not `xvfb-run -a`: it picks the display number by looking for a free lock file and then
# starts Xvfb, which races with other xvfb-run calls on the same machine (parallel ctest, other
# builds); the loser talks to the winner's server without its cookie ("bad X server connection.
# DISPLAY=:99"). Xvfb -displayfd lets the server choose a free number itself, atomically, and
# report it once it accepts connections.
set -u
screen="1280x1024x24"
framebuffer=""
while [ $# -ge 2 ]; do
  case "$1" in
    -s) screen="$2"; shift 2 ;;
    -f) framebuffer="$2"; shift 2 ;;
    *) break ;;
  esac
done
if [ $# -eq 0 ]; then
  echo "usage: $0 [-s WxHxD] [-f FRAMEBUFFER_DIR] command [args...]" >&2
  exit 2
fi
if ! command -v Xvfb >/dev/null 2>&1; then
  echo "run_with_xvfb.sh: Xvfb not found (Debian package xvfb)" >&2
  exit 2
fi

tmp=$(mktemp -d "${TMPDIR:-/tmp}/dig-xvfb.XXXXXX")
if [ -n "$framebuffer" ]; then
  mkdir -p "$framebuffer" || exit 2
  Xvfb -displayfd 3 -screen 0 "$screen" -nolisten tcp -noreset -fbdir "$framebuffer" \
    3>"$tmp/display" 2>"$tmp/xvfb.log" &
else
  Xvfb -displayfd 3 -screen 0 "$screen" -nolisten tcp -noreset 3>"$tmp/display" \
    2>"$tmp/xvfb.log" &
fi
xvfb=$!
cleanup() {
  kill "$xvfb" 2>/dev/null
  wait "$xvfb" 2>/dev/null
  rm -rf "$tmp"
}
trap 'cleanup; exit 143' TERM
trap 'cleanup; exit 130' INT
trap 'cleanup; exit 129' HUP

# Xvfb writes the display number (and a newline) once it is ready.
tries=0
while ! grep -q '^[0-9][0-9]*$' "$tmp/display" 2>/dev/null; do
  if ! kill -0 "$xvfb" 2>/dev/null || [ $tries -ge 300 ]; then
    echo "run_with_xvfb.sh: Xvfb did not start:" >&2
    cat "$tmp/xvfb.log" >&2
    cleanup
    exit 2
  fi
  tries=$((tries + 1))
  sleep 0.1
done
DISPLAY=":$(head -n 1 "$tmp/display")"
export DISPLAY
unset XAUTHORITY

"$@" &
child=$!
# Forward a termination (ctest's timeout) to the command before stopping the server.
trap 'kill "$child" 2>/dev/null; wait "$child" 2>/dev/null; cleanup; exit 143' TERM
trap 'kill "$child" 2>/dev/null; wait "$child" 2>/dev/null; cleanup; exit 130' INT
wait "$child"
rc=$?
cleanup
exit $rc
