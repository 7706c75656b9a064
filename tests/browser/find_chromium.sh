# Sourced by the browser tests: sets `browser` to $CHROMIUM or the first
# Chromium on PATH, or ends the test as skipped (exit 77) when there is none.
browser=${CHROMIUM:-}
if [ -z "$browser" ]; then
  for name in chromium chromium-browser google-chrome; do
    if command -v "$name" >/dev/null 2>&1; then browser=$(command -v "$name"); break; fi
  done
fi
if [ -z "$browser" ]; then echo "SKIP: no chromium found (apt-get install chromium)"; exit 77; fi
