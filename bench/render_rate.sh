#!/usr/bin/env bash
# Frames per second of `auvdive render` on the main job's run directory
# (everything included: drawing, read-back, x264 encoding, PNG frames when
# asked), at 1280x720 and 640x360, with and without PNG frames; the median
# of REPEAT renders of each (default 3), interleaved so that a change in
# the machine's load hits every configuration alike.
#
#   bench/render_rate.sh [RUN_DIR] [REPEAT] [SECONDS]
#
# RUN_DIR defaults to renders/main (scripts/main-job); SECONDS (default 20)
# renders only the first seconds of the run, from a copy of its files.
set -euo pipefail
cd "$(dirname "$0")/.."
run_dir="${1:-renders/main}"
repeat="${2:-3}"
seconds="${3:-20}"
bin=./build/auvdive
[ -f "$run_dir/trajectory.csv" ] || { echo "no $run_dir/trajectory.csv: run scripts/main-job first" >&2; exit 2; }

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cp "$run_dir/scenario.yaml" "$work/"
# the header and the rows up to SECONDS
awk -F, -v end="$seconds" 'NR == 1 || $1 + 0 < end' "$run_dir/trajectory.csv" > "$work/trajectory.csv"
sed -i "s/^duration: .*/duration: $seconds/" "$work/scenario.yaml"

declare -A rates
# the last: the view, frames and preset of the render before the profile view
configs=("1280x720 video" "1280x720 video+png" "640x360 video" "640x360 video+png"
  "1280x720 side+png+veryfast")
for ((i = 0; i < repeat; i++)); do
  for c in "${configs[@]}"; do
    size="${c%% *}"
    extra=()
    [[ "$c" == *png* ]] && extra+=(--frames)
    [[ "$c" == *side* ]] && extra+=(--camera side --preset veryfast)
    line="$("$bin" render "$work" --size "$size" "${extra[@]}" | grep '^rendered')"
    rate="$(sed -E 's/.*\(([0-9.]+) frames\/s\).*/\1/' <<<"$line")"
    rates["$c"]+="$rate "
  done
done
printf '%-28s %-28s %s\n' "configuration" "frames/s of each render" "median"
for c in "${configs[@]}"; do
  median="$(tr ' ' '\n' <<<"${rates[$c]}" | grep . | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}')"
  printf '%-28s %-28s %s\n' "$c" "${rates[$c]}" "$median"
done
