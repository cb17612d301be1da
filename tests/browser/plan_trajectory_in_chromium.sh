#!/bin/sh
# The animations of a timed trajectory (`varm plan --trajectory T --html H`)
# in a real browser: the planar canvas (fig6a) and the 3D viewer (a Panda
# bench3d scene), loaded in headless Chromium. Passes when nothing is logged to
# the console and the page plays at the trajectory's time t, not a waypoint
# per frame: opened at "#t=1" it shows the last sample at or before t = 1 s
# (<body data-time>, written by the pages' scripts in src/io/write/), and,
# playing, after 2 s of virtual time it shows a time t between 0 and 2 s.
#   sh plan_trajectory_in_chromium.sh VARM SOURCE_DIR WORK_DIR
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

# fig6a with limits; the Panda scene with the MoveIt joint_limits.yaml.
{ cat "$src/scenarios/fig6a.yaml"; echo "limits: {velocity: [1, 1.5, 2, 2, 2], acceleration: [3, 4, 5, 6, 6]}"; } \
  >"$work/planar.yaml" || fail "cannot write $work/planar.yaml"
{ sed -e "s|\.\./\.\./robots/panda.urdf|$src/robots/panda.urdf|" "$src/scenarios/bench3d/panda-box-00.yaml";
  echo "limits: {file: $src/robots/panda_joint_limits.yaml}"; } >"$work/panda.yaml" || fail "cannot write $work/panda.yaml"

# page NAME FRAGMENT BUDGET_MS: loads NAME.html#FRAGMENT, prints its <body> tag.
page() {
  timeout 180 "$browser" --headless=new --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader \
    --user-data-dir="$work/profile" --no-first-run --disable-gpu-sandbox --window-size=800,500 \
    --enable-logging=stderr --v=0 --virtual-time-budget="$3" \
    --dump-dom "file://$work/$1.html$2" >"$work/dom.html" 2>"$work/chromium.log"
  rc=$?
  [ $rc -eq 0 ] || { tail -20 "$work/chromium.log"; fail "chromium exited $rc on $1.html$2"; }
  if grep -E ':CONSOLE[(:]|Uncaught' "$work/chromium.log"; then fail "$1.html$2 logged to the console (above)"; fi
  grep -o '<body[^>]*>' "$work/dom.html" | head -n 1
}
attr() { echo "$body" | sed -n "s/.* data-$1=\"\([^\"]*\)\".*/\1/p"; }
# awk's test of a condition on numbers: `check 'x > 0' x=...`.
check() { awk -v "$2" "BEGIN { exit !($1) }"; }

for arm in planar panda; do
  planner=local
  [ $arm = panda ] && planner=hybrid
  "$varm" plan "$work/$arm.yaml" --planner $planner --trajectory "$work/$arm.json" --html "$work/$arm.html" \
    --json "$work/$arm-plan.json" \
    2>"$work/varm.log"
  rc=$?
  [ $rc -eq 0 ] || { cat "$work/varm.log"; fail "varm plan $arm exited $rc"; }
  duration=$(sed -n 's/^ "duration": \([0-9.e+-]*\),$/\1/p' "$work/$arm.json")
  [ -n "$duration" ] || fail "no duration in $work/$arm.json"
  check 'd > 1' "d=$duration" || fail "$arm: a trajectory of $duration s (the checks below need more than 1 s)"

  body=$(page $arm "#t=1" 4000)
  echo "$arm, paused at t = 1: $body"
  [ -z "$(attr errors)" ] || fail "$arm: errors in the page: $(attr last-error)"
  t=$(attr time)
  [ -n "$t" ] || fail "$arm: no data-time: the page does not play the trajectory's times"
  check 't <= 1 && t > 0.9' "t=$t" || fail "$arm: paused at t = 1 s but showing t = $t s"

  body=$(page $arm "" 2000)
  echo "$arm, playing: $body"
  t=$(attr time)
  [ -n "$t" ] || fail "$arm: no data-time while playing"
  check 't > 0 && t <= 2.05' "t=$t" || fail "$arm: after 2 s of virtual time at t = $t s (real time: in (0, 2])"
done
echo "OK: both animations play at the trajectory's time"
