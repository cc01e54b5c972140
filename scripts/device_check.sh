#!/usr/bin/env bash
# The GPU check of the `cuda` preset's build, for a machine with an NVIDIA GPU that reaches
# no package registry: it runs from a bundle made beside the build, never builds anything.
#
#   scripts/device_check.sh bundle [DIR]     # on the build machine, after `cmake --build
#                                            #   --preset cuda` (and, for the CPU reference,
#                                            #   the host build in build/): stripped
#                                            #   executables + the CPU's smoke run into DIR
#                                            #   (default build-cuda/device, about 40 MiB)
#   scripts/device_check.sh run [DIR] [OUT]  # on the GPU machine, from the repository root:
#                                            #   writes OUT/device_check.md (default $OUT or
#                                            #   out/device_check), the benchmark JSON and logs
#
# `run` takes about 6 minutes on one H100 and stops each part at its own time limit:
#   - the GPU and its driver (nvidia-smi);
#   - the verification tests that launch kernels: Taylor-Green temporal and spatial order,
#     the coarse lid-driven cavity against Ghia et al., the multigrid convergence, the IBM
#     cylinder's drag at Re 40 and 100;
#   - the truck gust smoke run (coupled and one-way LES), compared with the CPU's run of the
#     same case by scripts/compare_runs.py (its tolerance and why: the script's header);
#   - bench_flow: the copy bandwidth (triad), four streaming kernels at 128^3, the full LES step at 128^3 and 256^3 in
#     double and float; bench_truck_gust on the default and the `paper` grids;
#   - scripts/device_report.py turns the benchmark JSON into the tables of the results
#     file (ns/cell/step, bytes/s, fraction of the triad; the paper preset's 20 s projected
#     from its measured step).
# Kokkos is linked statically; the shared libraries the executables load (Debian's CUDA
# runtime, fmt, toml++, the C++ runtime) travel in the bundle's lib/, so the GPU machine
# needs only its driver. Exit status: 0 when every part passed.
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
mode=${1:-}
tests=(test_les_verification test_lid_driven_cavity_coarse test_multigrid_convergence test_ibm_cylinder)
tools=(truck_gust bench_flow bench_truck_gust)

case "$mode" in
bundle)
  set -e
  dir=${2:-$root/build-cuda/device}
  rm -rf "$dir" && mkdir -p "$dir/bin"
  for exe in "${tests[@]}" "${tools[@]}"; do
    src="$root/build-cuda/bin/$exe"
    [ -x "$src" ] || { echo "device_check: $src is missing: build the cuda preset first" >&2; exit 2; }
    strip -o "$dir/bin/$exe" "$src"
  done
  # The shared libraries they load beyond the C library's own (Debian's CUDA runtime 11.8,
  # which a newer driver runs; fmt, toml++, the C++ runtime of the build): the GPU machine
  # may have other versions or none.
  mkdir -p "$dir/lib"
  for exe in "$dir"/bin/*; do
    ldd "$exe" | awk '$2 == "=>" && $3 ~ /^\// {print $3}'
  done | sort -u | grep -Ev '/(libc|libm|libdl|libpthread|librt|ld-linux[^/]*)\.so' | while read -r lib; do
    cp -L "$lib" "$dir/lib/"
  done
  # (Benchmark names end in /manual_time: the filters match a trailing '/', not '$'.)
  # The CPU reference of the smoke run, from the host build when there is one.
  if [ -x "$root/build/bin/truck_gust" ]; then
    "$root/build/bin/truck_gust" --preset smoke --variants coupled,one-way --quiet --out "$dir/cpu_smoke" > /dev/null
  else
    echo "device_check: no host build in build/bin: the bundle has no CPU reference of the smoke run" >&2
  fi
  du -sh "$dir"
  ;;
run)
  dir=${2:-$root/build-cuda/device}
  out=${3:-${OUT:-$root/out/device_check}}
  mkdir -p "$out"
  report="$out/device_check.md"
  [ -d "$dir/bin" ] || { echo "device_check: no bundle in $dir (run 'device_check.sh bundle' first)" >&2; exit 2; }
  export LD_LIBRARY_PATH="$dir/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
  failed=0
  {
    echo "# Device check"
    echo
    echo "Run $(date -u +%Y-%m-%dT%H:%M:%SZ) from the bundle in $dir."
    echo
    echo '```'
    nvidia-smi --query-gpu=name,memory.total,driver_version,clocks.max.sm,clocks.max.mem --format=csv 2>&1 || true
    echo '```'
    echo
    echo "## Verification tests"
    echo
    echo "| test | result | time [s] |"
    echo "|---|---|---|"
  } > "$report"
  for t in "${tests[@]}"; do
    start=$(date +%s)
    timeout 150 "$dir/bin/$t" > "$out/$t.log" 2>&1
    rc=$?
    seconds=$(( $(date +%s) - start ))
    summary=$(grep -E '^\[  (PASSED|FAILED)  \]' "$out/$t.log" | tr '\n' ' ')
    [ "$rc" = 0 ] || failed=1
    echo "| $t | rc $rc ${summary:-no summary (see $t.log)} | $seconds |" >> "$report"
  done

  {
    echo
    echo "## Truck gust smoke run against the CPU"
    echo
  } >> "$report"
  start=$(date +%s)
  timeout 150 "$dir/bin/truck_gust" --preset smoke --variants coupled,one-way --quiet --out "$out/gpu_smoke" \
    > "$out/truck_gust_smoke.log" 2>&1
  rc=$?
  echo "truck_gust --preset smoke --variants coupled,one-way: rc $rc, $(( $(date +%s) - start )) s" >> "$report"
  echo >> "$report"
  [ "$rc" = 0 ] || failed=1
  if [ "$rc" = 0 ] && [ -d "$dir/cpu_smoke" ]; then
    python3 "$root/scripts/compare_runs.py" "$dir/cpu_smoke" "$out/gpu_smoke" >> "$report" 2>&1 || failed=1
  else
    echo "(not compared: no CPU reference in the bundle, or the run failed)" >> "$report"
  fi

  timeout 180 "$dir/bin/bench_flow" \
    --benchmark_filter='BM_StreamTriad|BM_(ViscousTerm|Divergence|GradientCorrection|ConvectiveTerm<KK3>)/128/|BM_LesStep<Central2, NoModel(, float)?>/(128|256)/2/' \
    --benchmark_format=json --benchmark_out="$out/bench_flow.json" > "$out/bench_flow.log" 2>&1 || failed=1
  timeout 150 "$dir/bin/bench_truck_gust" --benchmark_filter='BM_TruckGustLesStep/(0|2)/6/' \
    --benchmark_format=json --benchmark_out="$out/bench_truck_gust.json" > "$out/bench_truck_gust.log" 2>&1 || failed=1
  python3 "$root/scripts/device_report.py" "$out/bench_flow.json" "$out/bench_truck_gust.json" >> "$report" 2>&1 ||
    failed=1
  echo >> "$report"
  [ "$failed" = 0 ] && echo "All parts passed." >> "$report" || echo "A part FAILED (see above and the logs)." >> "$report"
  cat "$report"
  exit "$failed"
  ;;
*)
  sed -n '2,/^set -uo/p' "$0" | sed '$d'
  [ "$mode" = "-h" ] || [ "$mode" = "--help" ] && exit 0
  exit 2
  ;;
esac
