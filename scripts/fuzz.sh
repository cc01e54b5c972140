#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with clang-14 (preset `fuzz`, into build-fuzz)
# and runs each on its seed corpus; fails if any target finds a crash, a sanitizer report,
# a leak, an input slower than 10 s or an allocation above 2 GiB.
#
#   scripts/fuzz.sh                    # every target for 30 s (CI)
#   scripts/fuzz.sh --seconds 600 fuzz_stl
#   scripts/fuzz.sh --runs 1000000     # a fixed number of executions per target
#
# The seeds (tests/fuzz/corpus/<target without fuzz_>/) are read only; what a run learns goes
# to build-fuzz/corpus/<target>/ and is reused by the next run. A failing input is written to
# build-fuzz/artifacts/<target>/; it becomes a regression test in tests/ (docs/reliability.md).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

limit=(-max_total_time=30)
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) limit=(-max_total_time="$2"); shift 2 ;;
    --runs) limit=(-runs="$2"); shift 2 ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d'; exit 0 ;;
    -*) echo "fuzz.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_stl fuzz_truck_gust_case)

mkdir -p build-fuzz
cmake --preset fuzz > build-fuzz/configure.log 2>&1 || { cat build-fuzz/configure.log; exit 1; }
cmake --build --preset fuzz -j "${CROSSWIND_FUZZ_JOBS:-2}" --target "${targets[@]}"

export OMP_NUM_THREADS=1
failed=0
for t in "${targets[@]}"; do
  seeds="tests/fuzz/corpus/${t#fuzz_}"
  work="build-fuzz/corpus/$t"
  artifacts="build-fuzz/artifacts/$t"
  mkdir -p "$work" "$artifacts"
  echo "== $t (${limit[*]})"
  if ! build-fuzz/bin/"$t" "${limit[@]}" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
         -artifact_prefix="$artifacts/" "$work" "$seeds" > "build-fuzz/$t.log" 2>&1; then
    failed=1
    echo "$t FAILED; input in $artifacts/, log build-fuzz/$t.log:"
    tail -n 60 "build-fuzz/$t.log"
  else
    grep -E '^(Done|stat::)' "build-fuzz/$t.log" || true
    grep -E '^#[0-9]+.*(DONE|pulse|NEW)' "build-fuzz/$t.log" | tail -n 1 || true
  fi
done
exit "$failed"
