#!/usr/bin/env bash
# Installs the Debian 12 packages furuta needs, if any is missing.
#   build:      compiler, CMake, GiNaC, Eigen, SUNDIALS, fmt, yaml-cpp, CLI11, nlohmann-json, IPOPT
#   tests:      GoogleTest; firmware tests: arm-none-eabi GCC + newlib, QEMU;
#               the sanitized build and the fuzzers: Clang and its runtimes (libclang_rt
#               asan/ubsan/fuzzer: libclang-rt-14-dev)
#   plots:      gnuplot;  benchmarks: Google Benchmark, valgrind, SymPy (baseline)
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libginac-dev libeigen3-dev libsundials-dev libfmt-dev libyaml-cpp-dev libcli11-dev
  nlohmann-json3-dev coinor-libipopt-dev libgtest-dev libbenchmark-dev
  clang libclang-rt-14-dev
  gnuplot-nox
  gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm
  valgrind python3-sympy
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "installing: ${missing[*]}"
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
if ! $sudo apt-get install -y --no-install-recommends "${missing[@]}"; then
  $sudo apt-get update
  $sudo apt-get install -y --no-install-recommends "${missing[@]}"
fi
