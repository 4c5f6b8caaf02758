#!/usr/bin/env bash
# README command 1 (the main job): installs what is missing (Debian bookworm, as root), builds
# the plugin and the phantom tool if needed, generates the sample phantom data/pores-phantom.mhd
# if absent and shows it through FisheyeSliceFilter: an XZ slice with the lens on a pore.
#   - with a DISPLAY: opens the ParaView GUI with the plugin loaded and the scene built;
#   - without one (or with FISHEYE_HEADLESS=1): renders the same scene with pvpython under Xvfb
#     to data/fisheye-lens.png (and data/fisheye-lens-off.png, the same view with LensEnabled 0)
#     and prints the PNGs' paths.
# Build directory: $FISHEYE_BUILD_DIR (default "build", relative to the repository).
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${FISHEYE_BUILD_DIR:-build}"
case "$build" in /*) ;; *) build="$repo/$build" ;; esac

log() { echo "run-fisheye: $*" >&2; }

bash "$repo/scripts/setup-deps.sh" >&2

# Configure only a tree that has never been configured: a tree the tests configured keeps its
# BUILD_TESTING=ON. Then build just what the main job needs (incremental, seconds when built).
if [ ! -f "$build/CMakeCache.txt" ]; then
  log "configuring $build"
  cmake -S "$repo" -B "$build" -DBUILD_SHARED_LIBS=ON >&2
fi
log "building FisheyeLens and fisheye-phantom in $build"
cmake --build "$build" --target FisheyeLens fisheye-phantom -j"$(nproc)" >&2

# lib/paraview-X.Y/: the ParaView version the tree was built against (5.11 bookworm, 5.13 trixie).
plugin_dir="$(ls -d "$build"/lib/paraview-*/plugins/FisheyeLens 2>/dev/null | head -n 1 || true)"
plugin="$plugin_dir/FisheyeLens.so"
phantom_tool="$build/bin/fisheye-phantom"
for f in "$plugin" "$phantom_tool"; do
  [ -f "$f" ] || { log "build did not produce $f"; exit 1; }
done

data_dir="$repo/data"
data="$data_dir/pores-phantom.mhd"
if [ ! -f "$data" ] || [ ! -f "${data%.mhd}.raw" ] || [ ! -f "${data%.mhd}.pores.csv" ]; then
  mkdir -p "$data_dir"
  log "generating $data (800 x 75 x 800, spacing 10.5)"
  "$phantom_tool" "$data" --size 800 75 800 --spacing 10.5 >&2
fi

export PYTHONPATH="$repo/scripts${PYTHONPATH:+:$PYTHONPATH}"

if [ -n "${DISPLAY:-}" ] && [ "${FISHEYE_HEADLESS:-0}" != "1" ]; then
  log "opening ParaView (plugin from $plugin_dir)"
  export PV_PLUGIN_PATH="$plugin_dir${PV_PLUGIN_PATH:+:$PV_PLUGIN_PATH}"
  FISHEYE_PLUGIN="$plugin" FISHEYE_DATA="$data" \
    exec paraview --script="$repo/scripts/fisheye_gui.py"
fi

log "no display: rendering with pvpython under Xvfb"
render() {
  timeout 600 xvfb-run -a -s "-screen 0 1280x1024x24" \
    pvpython --dr "$repo/scripts/fisheye_scene.py" --plugin "$plugin" --data "$data" \
    --size 1200 1000 "$@"
}
render --png "$data_dir/fisheye-lens.png"
render --png "$data_dir/fisheye-lens-off.png" --no-lens
