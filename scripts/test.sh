#!/bin/bash
# Installs what is needed, checks the includes against ARCHITECTURE.md's dependency table, builds,
# and runs the whole test suite (ctest), then the tests below the views under AddressSanitizer +
# UndefinedBehaviorSanitizer, then the threaded modules' tests under ThreadSanitizer; with
# FIVRS_FUZZ=1 also the import parsers' libFuzzer targets for a bounded time (FIVRS_FUZZ_SECONDS
# per target: their clang build and runs take 2 minutes that CI's 45 cannot spare). .ci/run runs
# exactly this.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
# The layers first: an #include that crosses ARCHITECTURE.md's dependency table fails in seconds.
python3 scripts/check-dependencies.py
jobs=$(nproc)
cmake --preset default
cmake --build --preset default -j "$jobs"
ctest --preset default -j "$jobs"
# AddressSanitizer + UBSan on the modules below the views (parsers, networking, store, editor,
# simulation, engine, devices, recording, plugins: what reads users' files and servers' bytes);
# FIVRS_ASAN_ALL=1 adds the VTK views, docks and sessions (about 12 more minutes on 2 cores,
# which CI's 45-minute budget cannot hold).
asan=asan
if [ "${FIVRS_ASAN_ALL:-0}" = 1 ]; then asan=asan-all; fi
if [ "${FIVRS_SKIP_ASAN:-0}" != 1 ]; then
  cmake --preset asan
  cmake --build --preset "$asan" -j "$jobs"
  ctest --preset "$asan" -j "$jobs"
fi
# ThreadSanitizer on the threaded modules' tests (simulation, engine, devices, recording).
if [ "${FIVRS_SKIP_TSAN:-0}" != 1 ]; then
  cmake --preset tsan
  cmake --build --preset tsan -j "$jobs"
  ctest --preset tsan -j "$jobs"
fi
if [ "${FIVRS_FUZZ:-0}" = 1 ]; then
  FIVRS_FUZZ_SECONDS="${FIVRS_FUZZ_SECONDS:-10}" bash scripts/fuzz.sh
fi
