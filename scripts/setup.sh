#!/usr/bin/env bash
# crosswind set-up: installs every dependency from Debian's packages, by package name.
# Idempotent: a second run installs nothing and rebuilds nothing.
#
#   scripts/setup.sh              # packages + Kokkos (Serial+OpenMP) into .deps/kokkos
#                                 #   and a Serial-only Kokkos into .deps/kokkos-serial
#   scripts/setup.sh --sanitize   # the same, but the Serial-only Kokkos is built even when
#                                 #   the user names a Kokkos, and failing to build it fails
#   scripts/setup.sh --cuda       # also the GPU build's toolchain: CUDA 11.8 and g++-11 from
#                                 #   Debian's non-free and main, and Kokkos 3.4 with CUDA
#                                 #   (+ Serial) for sm_90 (Hopper: H100, H200) into
#                                 #   .deps/kokkos-cuda, for the `cuda` CMake preset
#
# Kokkos: if the user points CMake at one (Kokkos_ROOT or CMAKE_PREFIX_PATH in the
# environment), that one is used and nothing is built. Otherwise Kokkos is built from
# packages/kokkos of Debian's `trilinos` source package into .deps/kokkos (git-ignored).
# If that fails, Debian's Serial-only binary package libtrilinos-kokkos-dev is installed.
#
# The Serial-only Kokkos in .deps/kokkos-serial is what the `sanitize` CMake preset builds
# against (CMakePresets.json): with no OpenMP threads, AddressSanitizer and
# UndefinedBehaviorSanitizer see one thread whose reports name the line that did it.
#
# --cuda: Debian 12's nvidia-cuda-toolkit (11.8) is in the non-free component, reached
# through a private deb822 source list derived from the machine's own (the system's apt
# configuration is read, never changed). CUDA 11.8 takes g++ <= 11, hence g++-11 as the
# host compiler of the GPU build. Kokkos 3.4 has no Hopper option and aborts at start-up
# when its kernels were compiled for another compute-capability major than the device's,
# so the Kokkos library is compiled for sm_90 (NVCC_APPEND_FLAGS: nvcc keeps the last
# -arch) and its installed CMake targets are rewritten to hand consumers -arch=sm_90
# instead of the Ampere option's sm_80 (CROSSWIND_CUDA_ARCH=sm_80 builds for an A100).
# The CUDA 13 of /usr/local/cuda, where a machine has one, cannot build Kokkos 3.4: it is
# kept out of PATH here and by the preset.
set -euo pipefail

sanitize=0
cuda=0
for arg in "$@"; do
  case "$arg" in
    --sanitize) sanitize=1 ;;
    --cuda) cuda=1 ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d'; exit 0 ;;
    *) printf 'crosswind setup: unknown option %s (see --help)\n' "$arg" >&2; exit 2 ;;
  esac
done

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
deps="$root/.deps"
prefix="$deps/kokkos"
serial_prefix="$deps/kokkos-serial"
log() { printf 'crosswind setup: %s\n' "$*"; }

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi

# clang-14 and libclang-rt-14-dev: the libFuzzer targets (scripts/fuzz.sh).
packages=(build-essential cmake dpkg-dev libeigen3-dev libfmt-dev libtomlplusplus-dev
          libgtest-dev libbenchmark-dev python3 python3-matplotlib clang-14 libclang-rt-14-dev)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  log "installing ${missing[*]}"
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# The apt options that make apt read the source lists and keep its lists and downloads in
# the folder $1 (sources.list, sources.list.d/), into the caller's array `opts`.
private_apt_options() {
  opts=(-o "Dir::Etc::SourceList=$1/sources.list"
        -o "Dir::Etc::SourceParts=$1/sources.list.d"
        -o "Dir::State::Lists=$1/lists"
        -o "Dir::Cache::Archives=$1/archives"
        -o "APT::Sandbox::User=root")
}

# --- CUDA 11.8 and g++-11 (--cuda) ---------------------------------------------------
install_cuda_toolkit() {
  local cuda_packages=(nvidia-cuda-toolkit g++-11) need=()
  for p in "${cuda_packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || need+=("$p")
  done
  [ ${#need[@]} -eq 0 ] && return 0
  local apt_dir="$deps/apt-non-free"
  mkdir -p "$apt_dir/lists/partial" "$apt_dir/sources.list.d" "$apt_dir/archives/partial"
  : > "$apt_dir/sources.list"
  # Debian's own entries, with contrib and non-free beside main; no third-party source.
  if [ -f /etc/apt/sources.list ]; then
    sed -n 's/^[[:space:]]*\(deb[[:space:]].*debian.*[[:space:]]main\)[[:space:]]*$/\1 contrib non-free/p' \
      /etc/apt/sources.list >> "$apt_dir/sources.list"
  fi
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] && grep -q '^URIs:.*debian' "$f" &&
      sed 's/^Components:.*/Components: main contrib non-free/' "$f" > "$apt_dir/sources.list.d/$(basename "$f")"
  done
  local opts
  private_apt_options "$apt_dir"
  log "installing ${need[*]} from Debian's main and non-free (about 7 GB)"
  "${sudo_cmd[@]}" apt-get "${opts[@]}" update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get "${opts[@]}" install -y -qq --no-install-recommends \
    "${need[@]}" >/dev/null
  rm -rf "$apt_dir/archives"
}

# --- Kokkos -------------------------------------------------------------------------
has_kokkos() {
  compgen -G "$1/lib*/cmake/Kokkos/KokkosConfig.cmake" > /dev/null || [ -f "$1/KokkosConfig.cmake" ]
}

# A Kokkos the user points at: Kokkos_ROOT, or an entry of CMAKE_PREFIX_PATH, that holds a
# KokkosConfig.cmake. (A CMAKE_PREFIX_PATH set for other packages does not count.)
need_main=1
user_kokkos=0
for dir in ${Kokkos_ROOT:-} $(printf '%s' "${CMAKE_PREFIX_PATH:-}" | tr ':;' '  '); do
  if has_kokkos "$dir"; then
    log "using the Kokkos in $dir"
    need_main=0
    user_kokkos=1
    break
  fi
done
if [ "$need_main" = 1 ] && has_kokkos "$prefix"; then
  log "Kokkos already built in $prefix"
  need_main=0
fi
# The Serial-only one goes with the one built here; beside a user's Kokkos only on request,
# since that user was promised that nothing is built.
need_serial=0
if ! has_kokkos "$serial_prefix"; then
  if [ "$sanitize" = 1 ] || [ "$user_kokkos" = 0 ]; then need_serial=1; fi
elif [ "$sanitize" = 1 ]; then
  log "Serial-only Kokkos already built in $serial_prefix"
fi
need_cuda=0
cuda_prefix="$deps/kokkos-cuda"
cuda_arch=${CROSSWIND_CUDA_ARCH:-sm_90}
if [ "$cuda" = 1 ]; then
  install_cuda_toolkit
  if has_kokkos "$cuda_prefix"; then log "CUDA Kokkos already built in $cuda_prefix"; else need_cuda=1; fi
fi
[ "$need_main" = 0 ] && [ "$need_serial" = 0 ] && [ "$need_cuda" = 0 ] && exit 0

# (The steps below chain with && or return: set -e does not act inside an `if ( ... )`.)
# Fetches and extracts packages/kokkos of Debian's trilinos source into $deps/trilinos-src/src.
fetch_kokkos_source() {
  local work="$deps/trilinos-src"
  local apt_dir="$work/apt"
  mkdir -p "$apt_dir/lists/partial" "$apt_dir/sources.list.d" "$apt_dir/archives/partial"
  # A private deb-src list derived from the machine's own apt sources; the system's
  # apt configuration is read, never changed.
  : > "$apt_dir/sources.list"
  if [ -f /etc/apt/sources.list ]; then
    sed -n 's/^[[:space:]]*deb[[:space:]]/deb-src /p' /etc/apt/sources.list >> "$apt_dir/sources.list"
  fi
  for f in /etc/apt/sources.list.d/*.list; do
    [ -f "$f" ] && sed -n 's/^[[:space:]]*deb[[:space:]]/deb-src /p' "$f" >> "$apt_dir/sources.list"
  done
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] && sed 's/^Types:.*/Types: deb-src/' "$f" > "$apt_dir/sources.list.d/$(basename "$f")"
  done
  local opts
  private_apt_options "$apt_dir"
  if ! ls "$work"/trilinos_*.orig.tar.* >/dev/null 2>&1; then
    log "fetching Debian's trilinos source package (Kokkos lives in packages/kokkos)"
    apt-get "${opts[@]}" update -qq || return 1
    (cd "$work" && apt-get "${opts[@]}" source --download-only -qq trilinos) || return 1
  fi
  local tarball
  tarball=$(ls "$work"/trilinos_*.orig.tar.* | head -n 1) && [ -n "$tarball" ] || return 1
  local src="$work/src"
  if [ ! -d "$src/packages/kokkos" ]; then
    rm -rf "$src" && mkdir -p "$src" &&
      tar -xf "$tarball" -C "$src" --strip-components=1 --wildcards '*/packages/kokkos/*' || { rm -rf "$src"; return 1; }
  fi
}

# build_kokkos <install prefix> <build folder name> <CMake options...>
build_kokkos() {
  local into=$1 name=$2
  shift 2
  local work="$deps/trilinos-src"
  cmake -S "$work/src/packages/kokkos" -B "$work/$name" -DCMAKE_BUILD_TYPE=Release \
        -DCMAKE_INSTALL_PREFIX="$into" -DCMAKE_CXX_STANDARD=17 \
        -DCMAKE_POSITION_INDEPENDENT_CODE=ON "$@" > "$work/$name-configure.log" &&
    cmake --build "$work/$name" -j "$(nproc)" > "$work/$name-build.log" 2>&1 &&
    cmake --install "$work/$name" > "$work/$name-install.log"
}

mkdir -p "$deps/trilinos-src"
fetched=0
if ( fetch_kokkos_source ); then fetched=1; fi

if [ "$need_main" = 1 ]; then
  log "building Kokkos (Serial + OpenMP) into $prefix"
  if [ "$fetched" = 1 ] && ( build_kokkos "$prefix" build -DKokkos_ENABLE_SERIAL=ON -DKokkos_ENABLE_OPENMP=ON ); then
    log "Kokkos built in $prefix"
  else
    rm -rf "$prefix"
    log "building Kokkos from source failed: falling back to Debian's Serial-only libtrilinos-kokkos-dev"
    DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends libtrilinos-kokkos-dev >/dev/null
  fi
fi

serial_failed=0
if [ "$need_serial" = 1 ]; then
  log "building Kokkos (Serial only, for the sanitize preset) into $serial_prefix"
  if [ "$fetched" = 1 ] && ( build_kokkos "$serial_prefix" build-serial -DKokkos_ENABLE_SERIAL=ON -DKokkos_ENABLE_OPENMP=OFF ); then
    log "Serial-only Kokkos built in $serial_prefix"
  else
    rm -rf "$serial_prefix"
    serial_failed=1
    log "building the Serial-only Kokkos failed (logs in $deps/trilinos-src); the sanitize preset needs it"
  fi
fi

cuda_failed=0
if [ "$need_cuda" = 1 ]; then
  log "building Kokkos (CUDA for $cuda_arch + Serial) into $cuda_prefix"
  wrapper="$deps/trilinos-src/src/packages/kokkos/bin/nvcc_wrapper"
  # Debian's nvcc in /usr/bin comes first; the host compiler is g++-11 (CUDA 11.8 takes <= 11).
  if [ "$fetched" = 1 ] &&
     ( export PATH="/usr/bin:$(printf '%s' "$PATH" | tr ':' '\n' | grep -v '^/usr/local/cuda' | paste -sd:)" \
              NVCC_WRAPPER_DEFAULT_COMPILER=g++-11 NVCC_APPEND_FLAGS="-arch=$cuda_arch" &&
       build_kokkos "$cuda_prefix" build-cuda -DCMAKE_CXX_COMPILER="$wrapper" -DCUDA_ROOT=/usr \
         -DKokkos_ENABLE_CUDA=ON -DKokkos_ENABLE_CUDA_LAMBDA=ON -DKokkos_ENABLE_SERIAL=ON \
         -DKokkos_ARCH_AMPERE80=ON ); then
    # The installed targets give consumers the Ampere option's -arch=sm_80; the library's
    # kernels are $cuda_arch, and Kokkos 3.4 refuses a device whose major differs.
    sed -i "s/-arch=sm_80/-arch=$cuda_arch/g" "$cuda_prefix"/lib*/cmake/Kokkos/KokkosTargets.cmake
    sed -i "s/^default_arch=\"sm_35\"/default_arch=\"$cuda_arch\"/" "$cuda_prefix/bin/nvcc_wrapper"
    log "CUDA Kokkos built in $cuda_prefix"
  else
    rm -rf "$cuda_prefix"
    cuda_failed=1
    log "building the CUDA Kokkos failed (logs in $deps/trilinos-src/build-cuda-*.log)"
  fi
fi

# The source and the builds are large; the tarball stays so that a rerun needs no network.
rm -rf "$deps/trilinos-src/build" "$deps/trilinos-src/build-serial" "$deps/trilinos-src/build-cuda" "$deps/trilinos-src/src"
if [ "$serial_failed" = 1 ] && [ "$sanitize" = 1 ]; then exit 1; fi
if [ "$cuda_failed" = 1 ]; then exit 1; fi
exit 0
