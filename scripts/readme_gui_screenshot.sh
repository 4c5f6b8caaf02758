#!/usr/bin/env bash
# Makes the README's screenshot of the ParaView GUI with the lens (docs/fisheye-lens-gui.png):
# plays scripts/readme_gui_screenshot.xml in paraview with the plugin under Xvfb, grabs the
# screen, crops it to the main window.
#   bash scripts/readme_gui_screenshot.sh [BUILD_DIR] [OUT.png]
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$repo/build}"
out="${2:-$repo/docs/fisheye-lens-gui.png}"
# lib/paraview-X.Y/: the ParaView version the tree was built against (5.11 bookworm, 5.13 trixie).
plugin_dir="$(ls -d "$build"/lib/paraview-*/plugins/FisheyeLens 2>/dev/null | head -n 1 || true)"
[ -f "$plugin_dir/FisheyeLens.so" ] || { echo "no plugin in $plugin_dir (build first)"; exit 1; }

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$build/bin/fisheye-phantom" "$work/phantom-small.mhd" --size 200 30 200 --spacing 10.5 > /dev/null

cat > "$work/grab.sh" <<'GRAB'
#!/usr/bin/env bash
# Inside xvfb-run: paraview plays the script and stays open; grab the screen once it is done.
set -u
plugin_dir="$1"; work="$2"; script="$3"
paraview --dr --plugin-search-paths="$plugin_dir" --plugins=FisheyeLens \
  --data-directory="$work" --test-directory="$work" --test-script="$script" > "$work/paraview.log" 2>&1 &
pid=$!
for _ in $(seq 1 90); do
  grep -q "is finished" "$work/paraview.log" && break
  sleep 1
done
sleep 2
/usr/bin/python3 -c "import sys; from PIL import ImageGrab; ImageGrab.grab().save(sys.argv[1])" "$work/screen.png"
kill "$pid"
wait "$pid" 2> /dev/null || true
GRAB

timeout 180 xvfb-run -a -s "-screen 0 1440x900x24" \
  bash "$work/grab.sh" "$plugin_dir" "$work" "$repo/scripts/readme_gui_screenshot.xml"
grep -q "Success = *true" "$work/paraview.log" || { echo "the GUI script failed:"; cat "$work/paraview.log"; exit 1; }

# The main window is what is not the black root window.
/usr/bin/python3 - "$work/screen.png" "$out" <<'CROP'
import sys
from PIL import Image
screen = Image.open(sys.argv[1]).convert("RGB")
box = screen.convert("L").point(lambda v: 255 if v > 8 else 0).getbbox()
screen.crop(box).save(sys.argv[2], optimize=True)
print("wrote %s (%d x %d)" % (sys.argv[2], box[2] - box[0], box[3] - box[1]))
CROP
