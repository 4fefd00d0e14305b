#!/usr/bin/env bash
# Installs every Debian package Sextic builds, tests or plots with. Idempotent: apt-get runs only
# when a package is missing, so a second call costs a dpkg query.
set -euo pipefail

packages=(
  build-essential cmake pkg-config ccache
  libeigen3-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev catch2
  libnlopt-cxx-dev libnlopt-dev coinor-libipopt-dev libfcl-dev libccd-dev libpagmo-dev liburdfdom-dev libtinyxml-dev libtinyxml2-dev
  libbenchmark-dev valgrind python3 python3-matplotlib python3-numpy
  python3-dev pybind11-dev python3-scipy python3-pandas python3-pytest
  liborocos-kdl-dev libkdl-parser-dev
  libompl-dev ompl-demos
  clang libclang-rt-14-dev
  chromium
  parallel munge slurmctld slurmd slurm-client
)
# node and npm for web/ (the pages' bundler and browser tests): Debian's, unless a node with npm
# is installed already (e.g. from NodeSource, whose nodejs package conflicts with Debian's npm).
if ! command -v npm > /dev/null; then packages+=(nodejs npm); fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The npm packages of web/, from its package-lock.json (once; offline afterwards).
# Building and running sextic needs none of it, so a failure (no network) only warns.
"$(dirname "$0")/web-setup.sh" || echo "install-deps: warning: npm ci in web/ failed; the browser tests (ctest -L browser) need it" >&2
