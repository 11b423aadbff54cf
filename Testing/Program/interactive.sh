#!/bin/sh
# rap-illusion --interactive driven through the X server, as a user would
# drive it (xdotool's XTEST events; TestRapInteractiveView drives the class
# itself): the window opens with the first picture, 'w' writes it, a drag
# with the left button orbits, 'w' then writes the new view's picture (it
# differs, and both are 480x300 PNGs); 'c' enters curve mode and 'v' saves
# the curves (the crest lines) as view-curves.vtp, two clicks on the surface
# and 'f' edit them (a crest line clicked away, or a curve drawn) and 'v'
# saves different curves; 'q' quits with status 0, and rap-illusion
# --field curves:view-curves.vtp makes a picture from the saved curves.
#
# Usage: interactive.sh RAP_ILLUSION WORK_DIR   (needs DISPLAY and xdotool)
exe=$1
dir=$2
fail() {
  echo "interactive.sh: $*" >&2
  [ -f "$dir/log.txt" ] && cat "$dir/log.txt" >&2
  kill "$pid" 2>/dev/null
  exit 1
}
mkdir -p "$dir" && cd "$dir" || exit 1
rm -f view.png first.png log.txt view-curves.vtp first-curves.vtp fromcurves.png
"$exe" --interactive --size 480x300 -o view.png > log.txt 2>&1 &
pid=$!
i=0
until grep -q "first picture" log.txt; do
  i=$((i + 1))
  [ $i -gt 240 ] && fail "no first picture after 120 s"
  kill -0 "$pid" 2>/dev/null || fail "rap-illusion ended before its first picture"
  sleep 0.5
done
wid=$(xdotool search --name '^rap-illusion$' | head -1)
[ -n "$wid" ] || fail "no window named rap-illusion"
eval "$(xdotool getwindowgeometry --shell "$wid")"
cx=$((X + 240))
cy=$((Y + 150))
# Keys go to the window under the pointer (no window manager).
xdotool mousemove "$cx" "$cy"

# Press 'w' until the picture on screen is written (and differs from $1, if given).
save() {
  i=0
  while :; do
    xdotool key w
    sleep 1
    if [ -f view.png ] && ! { [ -n "$1" ] && cmp -s view.png "$1"; }; then
      return 0
    fi
    i=$((i + 1))
    [ $i -gt 60 ] && fail "'w' wrote no new picture in 60 s"
  done
}
save ""
mv view.png first.png
xdotool mousedown 1
for step in 1 2 3 4 5 6 7 8; do
  xdotool mousemove $((cx + 12 * step)) $((cy + 3 * step))
  sleep 0.1
done
xdotool mouseup 1
save first.png

# Press 'v' until the curves are written (and differ from $1, if given).
save_curves() {
  i=0
  while :; do
    xdotool key v
    sleep 1
    if [ -f view-curves.vtp ] && ! { [ -n "$1" ] && cmp -s view-curves.vtp "$1"; }; then
      return 0
    fi
    i=$((i + 1))
    [ $i -gt 60 ] && fail "'v' wrote no new curves in 60 s"
  done
}
xdotool key c
save_curves ""
mv view-curves.vtp first-curves.vtp
# The window's centre is the focal point's, on the surface; the second click
# near it, on the same piece of the flower (a point on another piece is
# refused: a curve stays on one).
xdotool mousemove "$cx" "$cy" click 1
sleep 1
xdotool mousemove $((cx + 12)) $((cy - 8)) click 1
sleep 1
xdotool key f
save_curves first-curves.vtp
xdotool key q
i=0
while kill -0 "$pid" 2>/dev/null; do
  i=$((i + 1))
  [ $i -gt 60 ] && fail "'q' did not end rap-illusion in 30 s"
  sleep 0.5
done
wait "$pid" || fail "rap-illusion exited with status $?"
# The PNG's width and height (IHDR, bytes 16 to 23).
for png in first.png view.png; do
  size=$(od -An -tu1 -j16 -N8 "$png" | tr -s ' ' | sed 's/^ //')
  [ "$size" = "0 0 1 224 0 0 1 44" ] || fail "$png is not 480x300 (IHDR: $size)"
done
"$exe" -q --field curves:view-curves.vtp --size 480x300 -o fromcurves.png > log.txt 2>&1 ||
  fail "rap-illusion --field curves:view-curves.vtp failed"
size=$(od -An -tu1 -j16 -N8 fromcurves.png | tr -s ' ' | sed 's/^ //')
[ "$size" = "0 0 1 224 0 0 1 44" ] || fail "fromcurves.png is not 480x300 (IHDR: $size)"
echo "interactive.sh: the window orbited, wrote both pictures and the edited curves, which the program read back"
