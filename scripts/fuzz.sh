#!/bin/bash
# Builds the libFuzzer targets with clang (CMake preset `fuzz`, build-fuzz/) and runs each for a
# bounded time on corpora seeded from ../shared/data; exits 1 if any target crashes (ASan, UBSan,
# a trap, a timeout or an out-of-memory), leaving the reproducer in the work folder it prints.
#   scripts/fuzz.sh                      60 s per target
#   FIVRS_FUZZ_SECONDS=30 scripts/fuzz.sh
# Environment: FIVRS_FUZZ_SECONDS (per target, default 60), FIVRS_SHARED_DATA_DIR (default
# ../shared/data beside the repository), FIVRS_FUZZ_WORK (work folder, default a fresh temp dir,
# removed when nothing crashed), FIVRS_FUZZ_CMAKE_ARGS (extra configure arguments).
# Reproduce a crash: build-fuzz/tests/<target> <work>/artifacts/<target>/crash-...
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
seconds="${FIVRS_FUZZ_SECONDS:-60}"
data="${FIVRS_SHARED_DATA_DIR:-$root/../shared/data}"
targets=(fuzz_nrrd_header fuzz_segnrrd_metadata fuzz_adf_yaml fuzz_dicom_header)
max_len=16384

command -v clang++ >/dev/null || { echo "error: clang++ not found; install clang (apt-get install clang)" >&2; exit 2; }
[ -d "$data" ] || { echo "error: shared data folder '$data' not found; set FIVRS_SHARED_DATA_DIR" >&2; exit 2; }

# shellcheck disable=SC2086
cmake --preset fuzz ${FIVRS_FUZZ_CMAKE_ARGS:-} >/dev/null
cmake --build build-fuzz --target "${targets[@]}"

work="${FIVRS_FUZZ_WORK:-$(mktemp -d /tmp/fivrs-fuzz.XXXXXX)}"
mkdir -p "$work"
for t in "${targets[@]}"; do mkdir -p "$work/corpus/$t" "$work/artifacts/$t"; done

# The header of a NRRD file: everything up to and including the blank line (a detached .nhdr
# may have none: then the whole file), at most max_len bytes.
nrrd_header() {
  local off
  off="$(grep -a -b -m1 -x '' "$1" | cut -d: -f1 || true)"
  if [ -n "$off" ]; then head -c "$((off + 1))" "$1"; else head -c "$max_len" "$1"; fi | head -c "$max_len"
}
n=0
for f in "$data"/nrrd-encodings/*.nrrd "$data"/nrrd-encodings/*.nhdr "$data"/slicer-segmentation/*.nrrd; do
  [ -f "$f" ] || continue
  n=$((n + 1))
  nrrd_header "$f" >"$work/corpus/fuzz_nrrd_header/seed$n"
  cp "$work/corpus/fuzz_nrrd_header/seed$n" "$work/corpus/fuzz_segnrrd_metadata/seed$n"
done
# The segment fields alone: the segnrrd target puts bytes without the NRRD magic after its own
# small header, so these exercise the table parsing at once.
for f in "$data"/slicer-segmentation/*.seg.nrrd; do
  [ -f "$f" ] || continue
  nrrd_header "$f" | grep -a ':=' | head -c "$max_len" >"$work/corpus/fuzz_segnrrd_metadata/fields-$(basename "$f")" || true
done
find "$data" \( -name '*.yaml' -o -name '*.yml' \) -size -16k -exec cp {} "$work/corpus/fuzz_adf_yaml/" \;
# DICOM headers: the first max_len bytes of the shared files (every transfer syntax, a slice of
# the MR series); the pixel data they cut short is part of what the header pass must handle.
for f in "$data"/dicom-transfer-syntaxes/*.dcm "$data"/dicom-mr-series/brain_001.dcm; do
  [ -f "$f" ] && head -c "$max_len" "$f" >"$work/corpus/fuzz_dicom_header/$(basename "$f")"
done
# Inputs that once crashed a target (tests/fuzz/regressions/<target>/) run first, every time.
for t in "${targets[@]}"; do
  [ -d "tests/fuzz/regressions/$t" ] && cp tests/fuzz/regressions/"$t"/* "$work/corpus/$t/" 2>/dev/null || true
done

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
# Dictionaries (tests/fuzz/*.dict) for the targets whose parsers are uninstrumented (yaml-cpp) or
# keyed by long field names.
declare -A dict=([fuzz_segnrrd_metadata]=tests/fuzz/segnrrd.dict [fuzz_adf_yaml]=tests/fuzz/adf_yaml.dict)
# DCMTK cannot leave values on disk in a deflated data set: it allocates what an element's length
# declares (up to 4 GB, untouched beyond the bytes present) before finding the stream short. One
# allocation up to that is tolerated for the DICOM target; memory in use stays under -rss_limit_mb.
declare -A malloc_limit=([fuzz_dicom_header]=4200)
failed=()
for t in "${targets[@]}"; do
  echo "== $t: ${seconds}s, seeds: $(ls "$work/corpus/$t" | wc -l)"
  extra=()
  [ -n "${dict[$t]:-}" ] && extra+=("-dict=$root/${dict[$t]}")
  [ -n "${malloc_limit[$t]:-}" ] && extra+=("-malloc_limit_mb=${malloc_limit[$t]}")
  if build-fuzz/tests/"$t" -max_total_time="$seconds" -rss_limit_mb=2048 -max_len="$max_len" -timeout=25 \
       -print_final_stats=1 -artifact_prefix="$work/artifacts/$t/" "${extra[@]}" "$work/corpus/$t" >"$work/$t.log" 2>&1; then
    grep -E '^(#[0-9]+.*DONE|Done [0-9]+ runs|stat::number_of_executed_units|stat::peak_rss_mb)' "$work/$t.log" | tail -3 || true
  else
    failed+=("$t")
    echo "CRASH in $t: see $work/$t.log; reproducer(s):"
    ls "$work/artifacts/$t/" | sed "s|^|  $work/artifacts/$t/|"
    grep -E 'ERROR: |runtime error|SUMMARY' "$work/$t.log" | head -5 || true
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzzing FAILED: ${failed[*]} (work folder kept: $work)" >&2
  exit 1
fi
echo "fuzzing passed: ${targets[*]} ran ${seconds}s each without a crash"
[ -n "${FIVRS_FUZZ_WORK:-}" ] || rm -rf "$work"
