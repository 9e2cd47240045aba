#!/usr/bin/env bash
# Renders OUTDIR/report.html in headless Chromium and saves a full-length screenshot, to look at the report
# the way a reader's browser shows it, then says whether the page fits the window's width (the report must
# never scroll sideways as a whole; a table may scroll inside its own box, and the line names those that do).
# Usage: scripts/screenshot_report.sh OUTDIR [SHOT.png] [WIDTHxHEIGHT]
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
flags=(--headless --no-sandbox --disable-gpu --disable-background-networking --disable-component-update
  --disable-sync --no-first-run --user-data-dir="$profile" --window-size="${size/x/,}")
"$browser" "${flags[@]}" --hide-scrollbars --screenshot="$(realpath -m "$shot")" "file://$html" 2>/dev/null
echo "$shot"

# The widths, measured by a script in a copy of the report (the report itself has none), read back from the
# DOM Chromium dumps. Scrollbars are shown here, as a reader's browser would.
measure='<script>
var r = ["page " + document.documentElement.scrollWidth + " px wide in a " + document.documentElement.clientWidth +
         " px window"];
document.querySelectorAll(".tablebox").forEach(function (b) {
  var t = b.firstElementChild, name = t.id || (t.caption ? t.caption.textContent : t.className);
  if (b.scrollWidth > b.clientWidth)
    r.push("table " + name + " scrolls in its box (" + b.scrollWidth + " px in " + b.clientWidth + ")");
});
document.body.setAttribute("data-widths", r.join("; "));
</script></body>'
sed "s#</body>#$(printf '%s' "$measure" | tr '\n' ' ' | sed 's/[#&]/\\&/g')#" "$html" >"$profile/measure.html"
"$browser" "${flags[@]}" --dump-dom "file://$profile/measure.html" 2>/dev/null |
  grep -o 'data-widths="[^"]*"' | sed 's/^data-widths="//; s/"$//'
