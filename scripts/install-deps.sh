#!/usr/bin/env bash
# Installs every Debian 12 package glint needs to build, test and benchmark.
# Idempotent: when everything is already installed it returns in well under a second.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config clang-format
  libglm-dev libtinygltf-dev libopenimageio-dev openimageio-tools
  libopencolorio-dev opencolorio-tools libtbb-dev libcli11-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  # PNG output with libpng directly (src/io/png_file.h): no OIIO load for a PNG
  libpng-dev
  # batch: SHA-256 of a job's inputs for the up-to-date check (OpenSSL), the JSON report
  libssl-dev nlohmann-json3-dev
  # glint serve: the HTTP server
  libcpp-httplib-dev
  # the shard test runs a batch as 3 GNU parallel processes
  parallel
  # the farm test starts a one-node Slurm (scripts/slurm-local.sh)
  slurm-wlm munge
  # glref, the independent OpenGL reference renderer the conformance tests compare against
  libosmesa6-dev
  # fonts for labelled contact sheets
  fonts-dejavu-core
  # libFuzzer targets (tests/fuzz, scripts/fuzz.sh): clang 14 and its fuzzer/sanitizer runtimes
  clang-14 libclang-rt-14-dev
  # for the browser test (glint serve in headless Chromium, driven by Selenium)
  chromium chromium-driver python3-selenium
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing packages: ${missing[*]}; run this script as root" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends "${missing[@]}"
