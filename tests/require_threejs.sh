# Sourced by the three.js CI tests: exits 77 (ctest: skipped) unless node and the npm packages of
# tools/js (three, installed by scripts/setup.sh) are there. Needs JS = the tools/js directory.
if [ ! -d "$JS/node_modules/three" ]; then
  echo "SKIPPED: $JS/node_modules is missing; run 'npm ci' in tools/js (scripts/setup.sh does)"
  exit 77
fi
command -v node >/dev/null || { echo "SKIPPED: node is not installed"; exit 77; }
