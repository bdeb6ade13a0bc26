#!/usr/bin/env bash
# Remakes the two viewing images of docs/viewing.md from the smoke profile's reference run:
#   docs/gallery/movie_frame.png  one frame of `snakemake movies` (workflow/scripts/movie.py)
#   docs/gallery/paraview.png     ParaView 5.11 with that snapshot's run.xdmf open (GUI, under Xvfb)
# Needs ffmpeg, paraview, python3-paraview, xvfb (./install.sh --tests). Usage: tools/gallery.sh [TIME]
# TIME: seconds after the start of shear (default 9.03, a snapshot of the smoke reference run).
set -euo pipefail
cd "$(dirname "$0")/.."
t=${1:-9.03}
smk() { /usr/bin/snakemake "$@" --cores 2 --configfile config/smoke.yaml; }   # targets before --configfile

# the reference run and its sidecars (the simulation is ~20 s of one core)
smk results/movies/reference.mp4 >/dev/null
rid=$(smk -n --forcerun movie results/movies/reference.mp4 | grep -oE "results/runs/[0-9a-f]{12}/run.h5" | head -1 | cut -d/ -f3)
smk "results/runs/$rid/run.xdmf" >/dev/null
run="results/runs/$rid/run.h5"
echo "gallery: reference run $rid, t = $t s after shear start" >&2

MPLBACKEND=Agg /usr/bin/python3 workflow/scripts/movie.py "$run" /tmp/gallery-frame.mp4 --chains --start "$t" \
    --max-frames 1 --title "reference (run $rid), smoke cell" --frame-png docs/gallery/movie_frame.png
rm -f /tmp/gallery-frame.mp4

# ParaView's own window: a private settings dir (no welcome dialog), a private X server
tmp=$(mktemp -d)
mkdir -p "$tmp/ParaView"
printf '[General]\nGeneralSettings.ShowWelcomeDialog=0\n' > "$tmp/ParaView/ParaView5.11.0.ini"
Xvfb -displayfd 3 -screen 0 1280x800x24 -nolisten tcp 3>"$tmp/display" >/dev/null 2>&1 &
xvfb=$!
trap 'kill $pv $xvfb 2>/dev/null || true; rm -rf "$tmp"' EXIT
pv=
for _ in $(seq 20); do [ -s "$tmp/display" ] && break; sleep 0.5; done
display=":$(cat "$tmp/display")"
DISPLAY=$display XDG_CONFIG_HOME=$tmp SHEARCELL_XDMF="$PWD/results/runs/$rid/run.xdmf" SHEARCELL_TIME=$t \
    paraview -geometry 1280x800+0+0 --script=workflow/scripts/paraview_disks.py >"$tmp/paraview.log" 2>&1 &
pv=$!
# wait until the disks are drawn: the render view's pixels stop changing
prev=
for _ in $(seq 120); do
  sleep 2
  ffmpeg -v error -y -draw_mouse 0 -f x11grab -video_size 1280x800 -i "$display" -frames:v 1 "$tmp/shot.png"
  sum=$(md5sum < "$tmp/shot.png")
  [ "$(stat -c %s "$tmp/shot.png")" -gt 50000 ] && [ "$sum" = "$prev" ] && break
  prev=$sum
done
/usr/bin/python3 - "$tmp/shot.png" docs/gallery/paraview.png <<'EOF'
import sys
from PIL import Image
Image.open(sys.argv[1]).convert("RGB").quantize(256, dither=Image.Dither.NONE).save(sys.argv[2], optimize=True)
EOF
ls -l docs/gallery/movie_frame.png docs/gallery/paraview.png >&2
