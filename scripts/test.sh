#!/usr/bin/env bash
# Quick start, command 2 (and what CI runs): install dependencies, check formatting, build
# and run the whole test suite twice: a Release build, then an AddressSanitizer +
# UndefinedBehaviorSanitizer build (without the farm and browser tests), then each libFuzzer
# target for about a minute. The build includes glref, the OpenGL reference renderer, when
# ../shared is present, so the conformance tests run instead of reporting "skipped".
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
jobs=$(nproc)

# ctest in DIR with ARGS; when a test fails, the failures are run again one at a time with
# their whole output last, so that the end of the log (all a CI summary may keep) shows why,
# and whether a failure repeats.
run_ctest() {
  local dir=$1
  shift
  if ! ctest --test-dir "$dir" --output-on-failure -j"$jobs" "$@"; then
    echo "== the failed tests of $dir again, one at a time:"
    ctest --test-dir "$dir" --rerun-failed --output-on-failure "$@" || true
    return 1
  fi
}

echo "== clang-format"
files=$(git ls-files '*.cpp' '*.h' 2>/dev/null || find src include tests bench -name '*.cpp' -o -name '*.h')
clang-format --dry-run -Werror $files

echo "== Release build and tests"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$jobs"
run_ctest build

echo "== ASan + UBSan build and tests"
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGLINT_SANITIZE=ON >/dev/null
cmake --build build-asan -j"$jobs"
# intercept_tls_get_addr=0: g++ 12's LeakSanitizer misreads the dynamic TLS blocks of a
# dlopen'ed library under Debian 12's glibc (the OIIO module: "DTLS 8 at 0x34a9-0x2c000045ab",
# then "Tracer caught signal 11" and exit 1 after a clean run). Leaks are still detected;
# pointers held only in a dlopen'ed library's thread_local storage are not scanned.
export ASAN_OPTIONS=detect_leaks=1:intercept_tls_get_addr=0 UBSAN_OPTIONS=print_stacktrace=1
run_ctest build-asan -LE 'slow|conformance|farm|browser'
unset ASAN_OPTIONS UBSAN_OPTIONS

echo "== libFuzzer targets, about a minute each (tests/fuzz)"
bash scripts/fuzz.sh 60
