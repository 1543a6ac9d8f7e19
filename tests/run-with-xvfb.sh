#!/bin/bash
# Runs one command under its own Xvfb server with Mesa's llvmpipe, so GUI and render tests see the
# same screen and renderer everywhere. -displayfd lets Xvfb pick a free display without races
# between tests that ctest runs in parallel. -noreset: a test that opens and closes a probe
# connection must not make the server reset under the next connection.
set -u
dir=$(mktemp -d /tmp/fivrs-xvfb.XXXXXX)
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp -noreset 3>"$dir/display" 2>"$dir/log" &
xpid=$!
for _ in $(seq 200); do [ -s "$dir/display" ] && break; sleep 0.05; done
if [ ! -s "$dir/display" ]; then echo "error: Xvfb did not start: $(tail -3 "$dir/log")" >&2; kill $xpid 2>/dev/null; exit 1; fi
export DISPLAY=":$(head -1 "$dir/display")"
export QT_QPA_PLATFORM=xcb LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe
# Under the asan preset: llvmpipe's JIT-compiled shader code allocates from code LeakSanitizer
# cannot attribute ("<unknown module>"), so no suppression can name it. GL tests keep ASan and
# UBSan but not leak checking; the headless tests (all the parsers and models) keep it too.
if [ -n "${ASAN_OPTIONS:-}" ]; then export ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0"; fi
"$@"; rc=$?
kill $xpid 2>/dev/null; wait $xpid 2>/dev/null; rm -rf "$dir"
exit $rc
