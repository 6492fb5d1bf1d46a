#!/usr/bin/env bash
# Redraws the README's figures into docs/figures/ (after a build): the commands the README quotes.
# Plans run with the problems' own time limits, so on a loaded machine ARA* may stop at a larger
# epsilon; read the printed path durations before updating the text that quotes them.
#   tools/figures.sh [BUILD_DIR]
set -euo pipefail
build=${1:-build}
cd "$(dirname "$0")/.."
bin="$build/bin/hyposcope"
[[ -x "$bin" ]] || { echo "figures: $bin not built; run make" >&2; exit 1; }
out=docs/figures
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
field=datasets/field221/field221-d06_c09.json

echo "figures: GEGRH search space on field221-d06_c09 (2 maps)"
"$bin" plan "$field" --mode gegrh --hypotheses 2 --trace "$tmp/gegrh.hpstrace"
"$bin" render "$tmp/gegrh.hpstrace" --last --panels primary,secondary -o "$out/search_space_gegrh.png"

echo "figures: SH, VEH and GEGRH paths on field221-d06_c09 (2 maps)"
"$bin" figure "$field" --modes sh,veh,gegrh --hypotheses 2 -o "$out/paths_sh_veh_gegrh.png"
for m in sh veh gegrh; do "$bin" plan "$field" --mode "$m" --hypotheses 2 | grep -E "^(status|duration|epsilon)" | sed "s/^/  $m: /"; done

echo "figures: the goal-edge worlds"
"$bin" figure datasets/examples/goal_edge/goal_edge.json --modes sh,veh,gegrh -o "$out/goal_edge.png"
"$bin" figure datasets/examples/goal_edge_routes/goal_edge_routes.json --modes sh,veh,geh -o "$out/goal_edge_routes.png"
echo "figures: successive plans of closed-loop drive 7 of datasets/drives/demo_field.json, SH and GEGRH"
"$bin" drive datasets/drives/demo_field.json --index 7 --mode sh --hypotheses 3 --quiet --figure "$out/drive_plans.svg" \
  --figure-cycles 1,2,3 --figure-modes gegrh | grep -E "^(outcome|consistency)" || true
echo "figures: written to $out/ (look at them before committing)"
