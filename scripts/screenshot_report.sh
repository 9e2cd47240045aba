#!/usr/bin/env bash
# Renders OUTDIR/report.html in headless Chromium and saves a full-length screenshot, to look at the report
# the way a reader's browser shows it. Usage: scripts/screenshot_report.sh OUTDIR [SHOT.png] [WIDTHxHEIGHT]
# Needs the Debian package chromium (apt-get install -y chromium).
set -euo pipefail
outdir=${1:?usage: $0 OUTDIR [SHOT.png] [WIDTHxHEIGHT]}
shot=${2:-$outdir/report_screenshot.png}
size=${3:-1400x4000}
html=$(realpath "$outdir/report.html")
[[ -f $html ]] || { echo "$0: $html not found (run vprbench report $outdir)" >&2; exit 1; }
browser=$(command -v chromium || command -v chromium-browser || true)
[[ -n $browser ]] || { echo "$0: chromium not found (apt-get install -y chromium)" >&2; exit 1; }
profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
# No network, no GPU, no first-run work: the report must render from the file alone.
"$browser" --headless --no-sandbox --disable-gpu --disable-background-networking --disable-component-update \
  --disable-sync --no-first-run --user-data-dir="$profile" --hide-scrollbars \
  --screenshot="$(realpath -m "$shot")" --window-size="${size/x/,}" "file://$html" 2>/dev/null
echo "$shot"
