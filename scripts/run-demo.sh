#!/bin/bash
# Installs what is needed, builds, and opens the workstation on the built-in demo anatomy.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset default
cmake --build --preset default
# VTK in Debian is X11/GLX only: use the xcb platform, also on Wayland desktops (STACK.md).
export QT_QPA_PLATFORM=xcb
if [ -z "${DISPLAY:-}" ]; then
  echo "No X display: starting the workstation on a virtual one (xvfb-run)." >&2
  exec xvfb-run -a -s "-screen 0 1600x1000x24" build/bin/fivrs "$@"
fi
exec build/bin/fivrs "$@"
