#!/usr/bin/env bash
# The whole ctest suite with the project built under AddressSanitizer + UndefinedBehaviorSanitizer.
#
#   scripts/test-sanitizers.sh [BUILD_DIR [CTEST_ARGS...]]
#
# BUILD_DIR: default build-sanitize, relative to the repository. CTEST_ARGS go to ctest (say
# -R Filters to run a part; the default is the whole suite).
#
# Installs what is missing (scripts/setup-deps.sh), configures BUILD_DIR with
# -fsanitize=address,undefined (RelWithDebInfo; FISHEYE_SANITIZE_BUILD_TYPE=Debug for -O0 traces),
# builds, and runs ctest under xvfb-run as scripts/test.sh does. Debian's ParaView executables
# (pvpython, pvbatch, paraview, pvserver, smTestDriver, and the ranks mpiexec starts) are not
# instrumented, but they load the instrumented plugin: the sanitizer runtimes are preloaded into
# every process the suite starts (LD_PRELOAD; Open MPI's mpiexec passes its environment to the
# ranks it starts on this machine). The X server is started outside that environment.
#
# Every ASan report goes to a file in BUILD_DIR/Testing/Temporary/sanitizers/ (a report in a
# process whose output a test does not show, a pvserver's or a GUI's, is kept too). UBSan reports
# go to the process' stderr (GCC's libubsan ignores log_path when libasan is loaded: its
# __sanitizer_set_report_path call binds to libasan's); a UBSan finding stops the process, and the
# tests' output (Testing/Temporary/LastTest.log) and the logs the tests write (the GUI tests'
# paraview.log) are searched for them afterwards (Plugin.ClientServer.Python checks its pvserver's
# output itself, UBSan's "runtime error:" included, up to the client's Disconnect()).
# The reports are printed after ctest's output.
# Exit status: ctest's; 1 if ctest passed but a process left a report. ctest's summary line is the
# last line printed.
set -euo pipefail

# The head of an ASan report: the error, the command, the first stack (12 frames), the summary.
asan_digest() {
  awk '/ERROR: (Address|Leak)Sanitizer|^SUMMARY:|^Command:/ { print; next }
       /^    #[0-9]/ { if (!done && frames < 12) { print; frames++ } next }
       frames > 0 { done = 1 }' "$1"
}

# Each UBSan finding in a log once: "runtime error" line and its first stack frames, named by the
# ctest test it was in (LastTest.log) or by the log's path.
ubsan_findings() {
  awk -v logname="$1" '
    /^[0-9]+\/[0-9]+ Test: / { test = $3; cur = ""; next }
    match($0, /[^ "]*:[0-9]+:[0-9]+: runtime error: [^"]*/) {
      cur = (test != "" ? "test " test : logname) "\n" substr($0, RSTART, RLENGTH)
      if (!(cur in seen)) { seen[cur] = 1; order[++n] = cur }
      next
    }
    cur != "" && /^ *#[0-9]+ / {
      if (!(cur in done) && nframes[cur] < 12) { frames[cur] = frames[cur] $0 "\n"; nframes[cur]++ }
      next
    }
    cur != "" { if (nframes[cur] > 0) done[cur] = 1; cur = "" }
    END {
      for (i = 1; i <= n; i++) {
        split(order[i], part, "\n")
        printf "---- UBSan in %s\n%s\n%s", part[1], part[2], frames[order[i]]
      }
    }' "$1"
}

# The whole script is one function, read before it runs: editing or checking out another version
# of this file during a run (it takes a while) does not change what the running copy does.
main() {
  repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
  build="${1:-build-sanitize}"
  [ $# -eq 0 ] || shift
  case "$build" in /*) ;; *) build="$repo/$build" ;; esac
  build_type="${FISHEYE_SANITIZE_BUILD_TYPE:-RelWithDebInfo}"

  # A tree configured without the sanitizers (scripts/test.sh's "build") is left alone: configuring
  # it here would turn it into a sanitizer build and rebuild all of it.
  if [ -f "$build/CMakeCache.txt" ] &&
     ! grep -q '^CMAKE_CXX_FLAGS:STRING=.*-fsanitize=address,undefined' \
       "$build/CMakeCache.txt"; then
    echo "test-sanitizers: $build was configured without -fsanitize=address,undefined;" \
      "give another build directory (default: build-sanitize)" >&2
    return 1
  fi

  bash "$repo/scripts/setup-deps.sh"

  local build_start build_time
  build_start=$(date +%s)

  sanitize="-fsanitize=address,undefined"
  # Always configure: the same cache values again cost seconds and rebuild nothing, and a tree first
  # configured otherwise gets the sanitizer flags (the build step then rebuilds everything).
  cmake -S "$repo" -B "$build" \
    -DCMAKE_BUILD_TYPE="$build_type" \
    -DBUILD_SHARED_LIBS=ON -DBUILD_TESTING=ON \
    -DCMAKE_C_FLAGS="$sanitize -fno-omit-frame-pointer" \
    -DCMAKE_CXX_FLAGS="$sanitize -fno-omit-frame-pointer" \
    -DCMAKE_EXE_LINKER_FLAGS="$sanitize" \
    -DCMAKE_SHARED_LINKER_FLAGS="$sanitize" \
    -DCMAKE_MODULE_LINKER_FLAGS="$sanitize"
  cmake --build "$build" -j"$(nproc)"
  build_time=$(( $(date +%s) - build_start ))

  # The runtimes GCC links the instrumented code with; libasan first (ASan refuses to start
  # otherwise), then libubsan (the plugin's dependency, loaded up front rather than by dlopen).
  asan_lib="$(gcc -print-file-name=libasan.so)"
  ubsan_lib="$(gcc -print-file-name=libubsan.so)"
  for lib in "$asan_lib" "$ubsan_lib"; do
    if [ ! -e "$lib" ]; then
      echo "test-sanitizers: $lib not found (gcc's sanitizer runtimes: libasan8, libubsan1)" >&2
      exit 1
    fi
  done

  reports="$build/Testing/Temporary/sanitizers"
  rm -rf "$reports"
  mkdir -p "$reports"
  suppressions="$repo/scripts/sanitizers"

  # Leak checking for the project's own programs (the C++ tests, fisheye-phantom, the benchmarks:
  # instrumented, and leak-free), not for ParaView's, Qt's and Python's, which leave their
  # singletons to the OS at exit: ASan reads BUILD_DIR/Testing/Temporary/sanitizer-options/<exe>
  # (include_if_exists, %b: the executable's name), written here for each program in BUILD_DIR/bin.
  local per_exe="$build/Testing/Temporary/sanitizer-options" exe
  rm -rf "$per_exe"
  mkdir -p "$per_exe"
  for exe in "$build"/bin/*; do
    if [ -f "$exe" ] && [ -x "$exe" ]; then
      echo "detect_leaks=1" >"$per_exe/$(basename "$exe")"
    fi
  done

  # ASan (see the README, "Sanitizers", for why each option):
  #   detect_leaks=0            but 1 for the project's programs (above)
  #   log_path, log_exe_name    one file per reporting process: asan.<exe>.<pid>
  #   print_cmdline=1           the report names the command (which test's process it was)
  #   check_initialization_order, strict_init_order   static initialisation order of our globals
  #   detect_stack_use_after_return=1   pointers to a returned function's locals
  #   suppressions              third-party findings only, each line says why
  # ASan stops at the first error (its errors are not recoverable: halt_on_error is implied).
  asan_options="detect_leaks=0:log_path=$reports/asan:log_exe_name=1:print_cmdline=1"
  asan_options+=":check_initialization_order=1:strict_init_order=1"
  asan_options+=":detect_stack_use_after_return=1"
  asan_options+=":suppressions=$suppressions/asan.supp"
  asan_options+=":include_if_exists=$per_exe/%b"
  # UBSan: a finding stops the process (by default UBSan prints and carries on: the test passes).
  ubsan_options="print_stacktrace=1:halt_on_error=1:report_error_type=1"
  ubsan_options+=":suppressions=$suppressions/ubsan.supp"

  # One X server for the whole run, outside the preloaded environment (see scripts/test.sh for -n
  # and -noreset). The environment is set inside xvfb-run so that it reaches ctest and its tests.
  log="$build/Testing/Temporary/fisheye-test-sanitizers.log"
  mkdir -p "$(dirname "$log")"
  local suite_start
  suite_start=$(date +%s)
  touch "$reports/.start"
  set +e
  (cd "$build" && xvfb-run -a -n $((100 + RANDOM % 800)) -s "-screen 0 1280x1024x24 -noreset" \
    env LD_PRELOAD="$asan_lib $ubsan_lib" ASAN_OPTIONS="$asan_options" \
        UBSAN_OPTIONS="$ubsan_options" \
    ctest --output-on-failure "$@") 2>&1 | tee "$log"
  status=${PIPESTATUS[0]}
  set -e
  local suite_time=$(( $(date +%s) - suite_start ))

  summary="$(grep -E '^[0-9]+% tests passed, [0-9]+ tests? failed out of [0-9]+' "$log" \
    | tail -n 1 || true)"

  # ASan's reports: one file per process. UBSan's: in the tests' output and in the logs the tests
  # wrote during this run, gathered into ubsan.txt (each finding once, with the test it was in).
  shopt -s nullglob
  local asan_reports=("$reports"/asan.*)
  shopt -u nullglob
  local ubsan="$reports/ubsan.txt"
  find "$build" -name '*.log' -newer "$reports/.start" ! -path "$log" -type f \
      -exec grep -l -a -E ': runtime error: ' {} + 2>/dev/null \
    | while IFS= read -r f; do ubsan_findings "$f"; done >"$ubsan" || true
  local ubsan_count
  ubsan_count=$(grep -c '^---- UBSan' "$ubsan" || true)
  [ "$ubsan_count" -gt 0 ] || rm -f "$ubsan"

  echo
  local count=$(( ${#asan_reports[@]} + ubsan_count ))
  if [ "$count" -eq 0 ]; then
    echo "test-sanitizers: no sanitizer reports; build $build_time s, suite $suite_time s"
  else
    local f shown=0
    for f in "${asan_reports[@]}"; do
      if [ "$shown" -lt 10 ]; then
        echo "---- ASan: $f"
        asan_digest "$f"
      else
        echo "---- ASan: $f (not shown)"
      fi
      shown=$((shown + 1))
    done
    [ "$ubsan_count" -eq 0 ] || cat "$ubsan"
    echo "test-sanitizers: ${#asan_reports[@]} ASan and $ubsan_count UBSan report(s) (above;" \
      "all in $reports); build $build_time s, suite $suite_time s"
    [ "$status" -ne 0 ] || status=1
  fi

  if [ -z "$summary" ]; then
    echo "test-sanitizers: ctest did not report a summary (exit status $status)"
    [ "$status" -ne 0 ] || status=1
    return "$status"
  fi
  echo "$summary"
  return "$status"
}

# On one line: bash reads the rest of the file only after main returns, and by then it may differ.
main "$@"; exit
