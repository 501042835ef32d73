#!/usr/bin/env bash
# Opens a PRISM model and its properties in the real PRISM GUI (xprism) on a private Xvfb display,
# as a user cross-checking an export would, and tells whether the GUI parsed both.
#
# Usage: scripts/prism-gui-check.sh [--xprism PATH] [--type MDP|SMG] [--states N]
#                                   [--screenshot FILE.png] MODEL.prism PROPS
#
# Verdict, read off the GUI's own window (robust to fonts and themes, not pixel-exact):
#   model      the Model tab's tree shows the green "parsed" tick (not the red cross) and,
#              by OCR, "Type: <type>" (MDP by default; SMG for a PRISM-games model);
#   properties the Properties tab's header names the properties file, and no property row is
#              highlighted as invalid (PRISM paints those red);
#   built      with --states N: *Model > Build model* finishes and *Built Model* says, by OCR,
#              "States: N" (PRISM counts the reachable states);
#   no dialog  no other top-level window (an error dialog) is visible.
# Exit codes: 0 both parsed, 1 the GUI refused the model or a property, 77 the check cannot run
# here (no xprism, no Xvfb/xdotool/ImageMagick/tesseract, or no display server could start).
# xprism is --xprism, else TRADEOFF_XPRISM, else bin/xprism beside TRADEOFF_PRISM (or beside
# TRADEOFF_PRISM_GAMES for --type SMG), else xprism on PATH. The display is private (-nolisten
# tcp, a number Xvfb picks), and Xvfb and the GUI are stopped on exit, or after 300 s by themselves.
set -uo pipefail

xprism="${TRADEOFF_XPRISM:-}"
type=MDP
screenshot=""
states=""
while [ $# -gt 0 ]; do
  case "$1" in
    --xprism) xprism="$2"; shift 2 ;;
    --type) type="$2"; shift 2 ;;
    --screenshot) screenshot="$2"; shift 2 ;;
    --states) states="$2"; shift 2 ;;
    -h|--help) sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "prism-gui-check: unknown option $1" >&2; exit 2 ;;
    *) break ;;
  esac
done
if [ $# -ne 2 ]; then
  echo "usage: prism-gui-check.sh [--xprism PATH] [--type MDP|SMG] [--states N] [--screenshot FILE.png] MODEL.prism PROPS" >&2
  exit 2
fi
model="$(realpath -- "$1")" || exit 2
props="$(realpath -- "$2")" || exit 2
for f in "$model" "$props"; do
  [ -f "$f" ] || { echo "prism-gui-check: $f: no such file" >&2; exit 2; }
done

skip() { echo "prism-gui-check: skipped: $*" >&2; exit 77; }
if [ -z "$xprism" ]; then
  launcher="${TRADEOFF_PRISM:-}"
  [ "$type" = SMG ] && launcher="${TRADEOFF_PRISM_GAMES:-}"
  if [ -n "$launcher" ] && [ -x "$(dirname -- "$launcher")/xprism" ]; then
    xprism="$(dirname -- "$launcher")/xprism"
  else
    xprism="$(command -v xprism || true)"
  fi
fi
[ -n "$xprism" ] && [ -x "$xprism" ] ||
  skip "the PRISM GUI (xprism) was not found: set TRADEOFF_XPRISM, or TRADEOFF_PRISM to a bin/prism that has bin/xprism beside it"
for tool in Xvfb xdotool tesseract; do
  command -v "$tool" > /dev/null || skip "$tool is not installed (Debian: xvfb, xdotool, tesseract-ocr)"
done
# ImageMagick's own convert and import (a stand-in named convert can shadow the real one on PATH).
convert=/usr/bin/convert
import=/usr/bin/import
[ -x "$convert" ] && [ -x "$import" ] || skip "ImageMagick is not installed (Debian: imagemagick)"

work="$(mktemp -d "${TMPDIR:-/tmp}/prism-gui-check.XXXXXX")"
xvfb_pid=""
gui_pid=""
cleanup() {
  [ -n "$gui_pid" ] && kill -- "-$gui_pid" 2> /dev/null
  [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2> /dev/null
  wait 2> /dev/null
  rm -rf -- "$work"
}
trap cleanup EXIT
trap 'exit 1' INT TERM

# Xvfb picks a free display and writes its number to fd 3 once it accepts clients.
exec 3> "$work/display"
timeout 300 Xvfb -displayfd 3 -nolisten tcp -screen 0 1280x800x24 > "$work/xvfb.log" 2>&1 &
xvfb_pid=$!
exec 3>&-
for _ in $(seq 100); do
  [ -s "$work/display" ] && break
  kill -0 "$xvfb_pid" 2> /dev/null || break
  sleep 0.1
done
[ -s "$work/display" ] || skip "no display server could start (Xvfb: $(tr '\n' ' ' < "$work/xvfb.log"))"
export DISPLAY=":$(tr -d '[:space:]' < "$work/display")"

# The GUI keeps its settings under $HOME: a private one leaves the user's alone.
mkdir -p "$work/home"
# Both files side by side under their own names, so the GUI shows short names that OCR can read.
mkdir -p "$work/files"
cp -- "$model" "$work/files/" && cp -- "$props" "$work/files/" || exit 2
(cd "$work/files" && HOME="$work/home" exec setsid timeout 300 "$xprism" \
  "$(basename -- "$model")" "$(basename -- "$props")" > "$work/xprism.log" 2>&1) &
gui_pid=$!

fail() {
  echo "prism-gui-check: FAILED: $*" >&2
  [ -n "$screenshot" ] && cp -- "$work/screen.png" "$screenshot" 2> /dev/null
  if [ -s "$work/xprism.log" ]; then
    echo "prism-gui-check: xprism's output:" >&2
    sed 's/^/  /' "$work/xprism.log" >&2
  fi
  exit 1
}
shoot() { "$import" -window root "$work/screen.png" 2> /dev/null; }
# Pixels of a colour class in a region (WxH+X+Y) of the last screenshot.
count() {
  "$convert" "$work/screen.png" -crop "$1" +repage -depth 8 txt:- 2> /dev/null | awk -v c="$2" '
    NR > 1 { gsub(/[()]/, " "); split($2, v, ","); r = v[1]; g = v[2]; b = v[3]
      if (c == "green" && g > 120 && r < 100 && b < 100) n++
      if (c == "red" && r > 200 && g < 120 && b < 120) n++
      if (c == "pink" && r > 230 && g > 100 && g < 170 && b > 100 && b < 170) n++ }
    END { print n + 0 }'
}
ocr() {
  "$convert" "$work/screen.png" -crop "$1" +repage -resize 400% -colorspace Gray "$work/ocr.png" &&
    tesseract "$work/ocr.png" - 2> /dev/null | tr -s ' \n' ' '
}
# One line of digits, enlarged and binarised first (at 4x without it, OCR reads 8 as 3).
ocr_number() {
  "$convert" "$work/screen.png" -crop "$1" +repage -resize 600% -colorspace Gray -threshold 60% \
    "$work/ocr.png" && tesseract "$work/ocr.png" - --psm 7 2> /dev/null | tr -cd '0-9'
}

# The main window: visible, at its final size (during start-up it is mapped smaller).
locate() {
  window="$(xdotool search --onlyvisible --name '^PRISM' 2> /dev/null | head -1)"
  [ -n "$window" ] || return 1
  eval "$(xdotool getwindowgeometry --shell "$window")"
  [ "$WIDTH" -ge 800 ] && [ "$HEIGHT" -ge 600 ]
}
# The tab strip at the bottom of the main window: Model, Properties, Simulator, Log.
click_tab() {
  locate || return 1
  xdotool mousemove $((X + $1)) $((Y + HEIGHT - 31)) click 1
  sleep 1
}
model_tab=29
properties_tab=96

# Model tab: wait until the tree's root shows the parse verdict (a tick or a cross). The GUI may
# switch to the Properties tab by itself once it has loaded them, so the click is repeated.
verdict=""
for _ in $(seq 90); do
  if click_tab $model_tab; then
    shoot
    tree="18x18+$((X + 6))+$((Y + 89))"
    if [ "$(count "$tree" green)" -gt 10 ]; then verdict=parsed; break; fi
    if [ "$(count "$tree" red)" -gt 10 ]; then verdict=refused; break; fi
  fi
  sleep 1
done
[ -n "${window:-}" ] || { shoot; fail "the PRISM GUI did not open its window within 90 s"; }
tree_text="$(ocr "192x40+$((X + 8))+$((Y + 90))")"
[ -n "$screenshot" ] && cp -- "$work/screen.png" "$screenshot"
case "$verdict" in
  parsed) ;;
  refused) fail "the GUI did not parse $model (its model tree says: $tree_text)" ;;
  *) fail "the GUI showed no parse result for $model within 60 s (model tree: $tree_text)" ;;
esac
[[ "${tree_text// /}" == *"Type:$type"* ]] ||
  fail "the model tree does not say 'Type: $type' (it says: $tree_text)"
echo "prism-gui-check: model: parsed ($tree_text)"

# Properties tab: the list loaded from PROPS, with no row painted as invalid.
sleep 2  # let a late Properties load finish before looking at its tab
click_tab $properties_tab
shoot
header="$(ocr "1016x20+$((X + 0))+$((Y + 64))")"
# OCR reads a g as q and an l as I now and then: compare in a folded alphabet.
fold() { tr -d ' ' | tr 'A-Zq1|' 'a-zgll'; }
[[ "$(fold <<< "$header")" == *"$(fold <<< "propertieslist:$(basename -- "$props")")"* ]] ||
  fail "the GUI did not load $props (Properties tab header: $header)"
list="500x220+$((X + 10))+$((Y + 102))"
invalid="$(count "$list" pink)"
# The list shows about 11 rows: scroll it down with the mouse wheel (which selects nothing), 3
# notches (9 rows) at a time, and look again until it no longer moves, so that every property of a
# longer file is seen.
listed() { "$convert" "$work/screen.png" -crop "$list" +repage -depth 8 txt:- 2> /dev/null | md5sum; }
for _ in $(seq 50); do
  [ "$invalid" -lt 50 ] || break
  before="$(listed)"
  xdotool mousemove $((X + 250)) $((Y + 200)) click --repeat 3 --delay 100 5
  sleep 1
  shoot
  [ "$(listed)" != "$before" ] || break
  invalid="$(count "$list" pink)"
done
[ "$invalid" -lt 50 ] || fail "the GUI marks properties of $props as invalid (red rows in the list)"
echo "prism-gui-check: properties: loaded from $(basename -- "$props"), none marked invalid"

# Model > Build model (the menu's fifth entry), then the state count in the Built Model box.
if [ -n "$states" ]; then
  click_tab $model_tab
  xdotool mousemove $((X + 86)) $((Y + 10)) click 1
  sleep 1
  xdotool mousemove $((X + 124)) $((Y + 165)) click 1
  built=""
  for _ in $(seq 120); do
    sleep 1
    shoot
    status="$(ocr "1016x20+$((X + 0))+$((Y + 704))")"
    if [[ "${status// /}" == *"Buildingmodel...done"* ]]; then built=yes; break; fi
    [[ "${status,,}" == *error* ]] && fail "the GUI could not build the model: $status"
  done
  [ -n "$built" ] || fail "the GUI did not finish building the model within 120 s (status: $status)"
  got="$(ocr_number "140x24+$((X + 50))+$((Y + 608))")"  # "States: N"
  [ "$got" = "$states" ] || fail "the built model has ${got:-?} states by the GUI, expected $states"
  echo "prism-gui-check: built: $got states"
fi

# No error dialog (or any other window) beside the main one.
others="$(xdotool search --onlyvisible --name '.' 2> /dev/null | while read -r w; do
  name="$(xdotool getwindowname "$w" 2> /dev/null)"
  case "$name" in "PRISM"*|"Content window"|"FocusProxy"|"") ;; *) echo "$name" ;; esac
done | sort -u | tr '\n' ' ')"
[ -z "$others" ] || fail "the GUI opened another window: $others"
click_tab $model_tab
shoot
[ -n "$screenshot" ] && "$convert" "$work/screen.png" -crop "${WIDTH}x${HEIGHT}+${X}+${Y}" +repage "$screenshot"
echo "prism-gui-check: ok: $(basename -- "$model") and $(basename -- "$props") open in the PRISM GUI without error"
exit 0
