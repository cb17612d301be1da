#!/bin/sh
# The 3D viewer in a real browser: `varm simulate scenarios/panda_reach.yaml
# --html` (under a name that is markup) loaded in headless Chromium (WebGL on SwiftShader). Passes when
# nothing is logged to the console, nothing is thrown, and the page says after
# its first frame (<body data-*>, written by src/io/write/viewer3d.cpp's script) that
# it put one mesh per collision primitive in the scene and that the arm's
# colour covers part of the canvas (read back with readPixels); and, not
# paused, that it plays.
#   sh viewer_in_chromium.sh VARM SOURCE_DIR WORK_DIR
# Without chromium: exit 77 (ctest's SKIP_RETURN_CODE), or fail when
# VARM_REQUIRE_BROWSER is set (CI).
set -u
varm=$1 src=$2 work=$3
fail() { echo "FAIL: $*"; exit 1; }

browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then
  [ -n "${VARM_REQUIRE_BROWSER:-}" ] && fail "chromium not found and VARM_REQUIRE_BROWSER is set (apt-get install chromium)"
  echo "SKIP: chromium not found (apt-get install chromium)"
  exit 77
fi

rm -rf "$work" && mkdir -p "$work" || fail "cannot make $work"
# panda_reach under a name that is markup (issue 26: "<!--<script>" in the
# embedded JSON blanked the page): the page must work all the same.
sed -e 's|^name: panda_reach|name: "<!--<script> </script>\&"|' -e "s|\.\./robots/panda.urdf|$src/robots/panda.urdf|" \
  "$src/scenarios/panda_reach.yaml" >"$work/panda_reach.yaml" || fail "cannot write $work/panda_reach.yaml"
grep -q '^name: "<!--<script>' "$work/panda_reach.yaml" || fail "the name was not replaced"
"$varm" simulate "$work/panda_reach.yaml" --json "$work/panda.json" --html "$work/panda.html" 2>"$work/varm.log"
rc=$?
[ $rc -le 1 ] || { cat "$work/varm.log"; fail "varm simulate exited $rc"; }
[ -s "$work/panda.html" ] || fail "no HTML written"

# Paused at t = 1 s. --virtual-time-budget: the DOM is dumped once the page
# has run that long in virtual time (its first frames included).
timeout 180 "$browser" --headless=new --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader \
  --user-data-dir="$work/profile" --no-first-run --disable-gpu-sandbox --window-size=800,500 \
  --enable-logging=stderr --v=0 --virtual-time-budget=8000 \
  --dump-dom "file://$work/panda.html#t=1" >"$work/dom.html" 2>"$work/chromium.log"
rc=$?
[ $rc -eq 0 ] || { tail -20 "$work/chromium.log"; fail "chromium exited $rc"; }

# Console messages (console.log/warn/error) are logged as ...:CONSOLE(...)...
if grep -E ':CONSOLE[(:]|Uncaught' "$work/chromium.log"; then fail "the page logged to the console (above)"; fi

body=$(grep -o '<body[^>]*>' "$work/dom.html" | head -n 1)
echo "$body"
attr() { echo "$body" | sed -n "s/.* data-$1=\"\([^\"]*\)\".*/\1/p"; }
[ -z "$(attr errors)" ] || fail "errors in the page: $(attr errors), the last: $(attr last-error)"
[ "$(attr ready)" = 1 ] || fail "the page did not report its first frame (no data-ready)"
meshes=$(attr arm-meshes) primitives=$(attr primitives) pixels=$(attr pixels) arm=$(attr arm-pixels)
drawn=$(attr drawn-pixels) obstacles=$(attr obstacles)
[ -n "$meshes" ] && [ -n "$primitives" ] && [ -n "$pixels" ] && [ -n "$arm" ] && [ -n "$drawn" ] \
  || fail "missing data-* attributes"
[ "$primitives" -gt 0 ] || fail "no collision primitives"
[ "$meshes" -eq "$primitives" ] || fail "$meshes arm meshes for $primitives primitives"
[ "$obstacles" -eq 2 ] || fail "$obstacles obstacles drawn, panda_reach has 2"
# The arm's orange on at least 1% of the canvas, and something drawn on 10%
# (the ground's square, the obstacles, the arm).
[ $((arm * 100)) -ge "$pixels" ] || fail "arm colour on $arm of $pixels pixels (< 1%)"
[ $((drawn * 10)) -ge "$pixels" ] || fail "only $drawn of $pixels pixels differ from the background"
[ "$(attr frame)" -gt 0 ] || fail "paused at t = 1 s but showing frame $(attr frame)"

# Without #t= it plays from the start: after 3 s of virtual time, past frame 0.
timeout 180 "$browser" --headless=new --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader \
  --user-data-dir="$work/profile" --no-first-run --disable-gpu-sandbox --window-size=800,500 \
  --enable-logging=stderr --v=0 --virtual-time-budget=3000 \
  --dump-dom "file://$work/panda.html" >"$work/dom-playing.html" 2>"$work/chromium-playing.log"
rc=$?
[ $rc -eq 0 ] || { tail -20 "$work/chromium-playing.log"; fail "chromium exited $rc (playing)"; }
if grep -E ':CONSOLE[(:]|Uncaught' "$work/chromium-playing.log"; then fail "the page logged to the console (playing)"; fi
body=$(grep -o '<body[^>]*>' "$work/dom-playing.html" | head -n 1)
echo "$body"
[ -z "$(attr errors)" ] || fail "errors in the playing page: $(attr last-error)"
playing=$(attr frame)
[ -n "$playing" ] && [ "$playing" -gt 0 ] || fail "playing, but still at frame ${playing:-?}"
echo "OK: $meshes arm meshes = primitives; arm colour on $arm of $pixels pixels, $drawn drawn; playing reached frame $playing"
