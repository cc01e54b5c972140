#!/usr/bin/env bash
# crosswind set-up: installs every dependency from Debian's packages, by package name.
# Idempotent: a second run installs nothing and rebuilds nothing.
#
#   scripts/setup.sh            # packages + Kokkos (Serial+OpenMP) into .deps/kokkos
#
# Kokkos: if the user points CMake at one (Kokkos_ROOT or CMAKE_PREFIX_PATH in the
# environment), that one is used and nothing is built. Otherwise Kokkos is built from
# packages/kokkos of Debian's `trilinos` source package into .deps/kokkos (git-ignored).
# If that fails, Debian's Serial-only binary package libtrilinos-kokkos-dev is installed.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
deps="$root/.deps"
prefix="$deps/kokkos"
log() { printf 'crosswind setup: %s\n' "$*"; }

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi

packages=(build-essential cmake dpkg-dev libeigen3-dev libfmt-dev libtomlplusplus-dev
          libgtest-dev libbenchmark-dev python3 python3-matplotlib)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  log "installing ${missing[*]}"
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# --- Kokkos -------------------------------------------------------------------------
# A Kokkos the user points at: Kokkos_ROOT, or an entry of CMAKE_PREFIX_PATH, that holds a
# KokkosConfig.cmake. (A CMAKE_PREFIX_PATH set for other packages does not count.)
for dir in ${Kokkos_ROOT:-} $(printf '%s' "${CMAKE_PREFIX_PATH:-}" | tr ':;' '  '); do
  if compgen -G "$dir/lib*/cmake/Kokkos/KokkosConfig.cmake" > /dev/null || [ -f "$dir/KokkosConfig.cmake" ]; then
    log "using the Kokkos in $dir"
    exit 0
  fi
done
if [ -f "$prefix/lib/cmake/Kokkos/KokkosConfig.cmake" ] || [ -f "$prefix/lib64/cmake/Kokkos/KokkosConfig.cmake" ]; then
  log "Kokkos already built in $prefix"
  exit 0
fi

build_kokkos_from_source() {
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
  local opts=(-o "Dir::Etc::SourceList=$apt_dir/sources.list"
              -o "Dir::Etc::SourceParts=$apt_dir/sources.list.d"
              -o "Dir::State::Lists=$apt_dir/lists"
              -o "Dir::Cache::Archives=$apt_dir/archives"
              -o "APT::Sandbox::User=root")
  if ! ls "$work"/trilinos_*.orig.tar.* >/dev/null 2>&1; then
    log "fetching Debian's trilinos source package (Kokkos lives in packages/kokkos)"
    apt-get "${opts[@]}" update -qq
    (cd "$work" && apt-get "${opts[@]}" source --download-only -qq trilinos)
  fi
  local tarball
  tarball=$(ls "$work"/trilinos_*.orig.tar.* | head -n 1)
  local src="$work/src"
  if [ ! -d "$src/packages/kokkos" ]; then
    rm -rf "$src" && mkdir -p "$src"
    tar -xf "$tarball" -C "$src" --strip-components=1 --wildcards '*/packages/kokkos/*'
  fi
  log "building Kokkos (Serial + OpenMP) into $prefix"
  cmake -S "$src/packages/kokkos" -B "$work/build" -DCMAKE_BUILD_TYPE=Release \
        -DCMAKE_INSTALL_PREFIX="$prefix" -DCMAKE_CXX_STANDARD=17 \
        -DKokkos_ENABLE_SERIAL=ON -DKokkos_ENABLE_OPENMP=ON \
        -DCMAKE_POSITION_INDEPENDENT_CODE=ON > "$work/configure.log"
  cmake --build "$work/build" -j "$(nproc)" > "$work/build.log"
  cmake --install "$work/build" > "$work/install.log"
}

if ( build_kokkos_from_source ); then
  rm -rf "$deps/trilinos-src/build" "$deps/trilinos-src/src"
  log "Kokkos built in $prefix"
else
  log "building Kokkos from source failed: falling back to Debian's Serial-only libtrilinos-kokkos-dev"
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends libtrilinos-kokkos-dev >/dev/null
fi
