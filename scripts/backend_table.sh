#!/usr/bin/env bash
# Issue 2's table alone (the back end against the raw per-frame baseline on every shared mocap
# clip, default noise, no height), written into README.md between the backend-table markers (or
# printed with --print). The loop is scripts/grounding_table.sh's; this runs its default-noise part.
# Usage: bash scripts/backend_table.sh [--print]   (env: VNECT, DATA, JOBS as grounding_table.sh)
exec bash "$(dirname "$0")/grounding_table.sh" --only-default "$@"
