#!/usr/bin/env bash
# Runs a command with an X display: headless-gl needs one. Uses the caller's DISPLAY when there is
# one, else wraps the command in a virtual framebuffer (xvfb-run -a picks a free display number).
set -euo pipefail
if [ -n "${DISPLAY:-}" ]; then
  exec "$@"
fi
if ! command -v xvfb-run >/dev/null 2>&1; then
  echo "No X display and no xvfb-run. Install the system packages first: bash scripts/setup.sh" >&2
  exit 1
fi
exec xvfb-run -a -s "-screen 0 1280x1024x24" "$@"
