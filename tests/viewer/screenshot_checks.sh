# Checks shared by the viewer tests (sourced, not run).

# place_window WIN: at (0, 0), 1280x1024, the layout the viewer tests click
# in. No window manager under Xvfb places it; a window sized before it is
# fully mapped keeps its first size (seen once in CI: every click then
# missed), so the size is asked for again until the window has it.
place_window() {
  for attempt in 1 2 3 4 5 6 7 8 9 10; do
    xdotool windowmove "$1" 0 0 windowsize "$1" 1280 1024
    sleep 1
    xdotool getwindowgeometry "$1" | grep -q 'Geometry: 1280x1024' && return 0
  done
  echo "FAIL: the window never took 1280x1024: $(xdotool getwindowgeometry "$1" | tr '\n' ' ')"
  exit 1
}

# expect_clean_log LOG WHAT: the program's output holds no load error. GTK's
# own assertions under Xvfb (Gtk-CRITICAL about scrollbars) are not load
# errors; anything about classes, exceptions or errors is.
expect_clean_log() {
  echo "--- $2 output"
  cat "$1"
  echo "---"
  if grep -v -e 'Gtk-CRITICAL' -e 'Gtk-WARNING' "$1" |
       grep -i -E 'not registered|exception|error|unknown class|cannot|failed'; then
    echo "FAIL: $2 reported a problem"
    exit 1
  fi
}

# expect_not_blank PNG MIN_COLOURS MIN_STDDEV
expect_not_blank() {
  local w h colours stddev
  read -r w h colours stddev < <(identify -format '%w %h %k %[fx:standard_deviation]\n' "$1")
  echo "$1: ${w}x${h}, $colours colours, std-dev $stddev"
  if [ "$colours" -lt "$2" ] || awk "BEGIN{exit !($stddev < $3)}"; then
    echo "FAIL: $1 looks blank"
    exit 1
  fi
}

# expect_colour PNG COLOUR NAME MIN_FRACTION: at least that fraction of the
# screenshot is within 12 % of COLOUR (an ImageMagick colour, e.g.
# "rgb(255,150,0)"), the colour the program draws NAME in.
expect_colour() {
  local f
  f=$(convert "$1" -fuzz 12% -fill black +opaque "$2" -fill white -opaque "$2" \
        -colorspace gray -format '%[fx:mean]' info:)
  echo "$3 ($2): $f of the screenshot"
  awk "BEGIN{exit !($f > $4)}" || { echo "FAIL: $3 not drawn in $1"; exit 1; }
}

# require_tools TOOL...: every tool on PATH.
require_tools() {
  local tool
  for tool in "$@"; do
    command -v "$tool" >/dev/null || {
      echo "FAIL: $tool not found (bash packaging/install-deps.sh installs it)"; exit 1; }
  done
}
