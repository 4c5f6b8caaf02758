#!/usr/bin/env bash
# README command 2: installs what is missing (Debian bookworm, as root), configures and builds
# FisheyeLens with its tests, and runs the whole ctest suite under Xvfb (the rendering test needs
# an X display). Exits with ctest's status; ctest's summary line is the last line printed.
# Build directory: $FISHEYE_BUILD_DIR (default "build", relative to the repository).
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${FISHEYE_BUILD_DIR:-build}"
case "$build" in /*) ;; *) build="$repo/$build" ;; esac

bash "$repo/scripts/setup-deps.sh"

# Configure when the tree is new or was configured without the tests; otherwise the build step
# re-runs CMake by itself if a CMakeLists changed, so an up-to-date tree costs seconds.
if ! grep -qs '^BUILD_TESTING:BOOL=ON$' "$build/CMakeCache.txt"; then
  cmake -S "$repo" -B "$build" -DBUILD_SHARED_LIBS=ON -DBUILD_TESTING=ON
fi
cmake --build "$build" -j"$(nproc)"

# One X server for the whole run. xvfb-run -a picks a free display number starting at -n; a
# random start keeps concurrent runs on one machine from racing for the same number. -noreset:
# by default Xvfb resets when its last client disconnects, and a test connecting during that
# reset fails with "bad X server connection" (seen between consecutive rendering tests).
log="$build/Testing/Temporary/fisheye-test.log"
mkdir -p "$(dirname "$log")"
set +e
(cd "$build" && xvfb-run -a -n $((100 + RANDOM % 800)) -s "-screen 0 1280x1024x24 -noreset" \
  ctest --output-on-failure) 2>&1 | tee "$log"
status=${PIPESTATUS[0]}
set -e

summary="$(grep -E '^[0-9]+% tests passed, [0-9]+ tests? failed out of [0-9]+' "$log" | tail -n 1 || true)"
if [ -z "$summary" ]; then
  echo "test.sh: ctest did not report a summary (exit status $status)"
  [ "$status" -ne 0 ] || status=1
  exit "$status"
fi
echo
echo "$summary"
exit "$status"
