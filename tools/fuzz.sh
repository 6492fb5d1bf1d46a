#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, clang-14, ASan + UBSan) in their own build folder and runs
# each one after the other for a bounded time, then prints per target: executions, exec/s,
# coverage, corpus size and whether it found anything. docs/fuzzing.md describes the targets.
#
#   tools/fuzz.sh                         every target for 20 s (make fuzz)
#   tools/fuzz.sh --seconds 3600 --runs 10000000 --corpus /work/scratch/fuzz-corpus TARGET...
#
# Options: --seconds S (per target), --runs N (stop a target after N executions), --corpus DIR
# (the generated corpora, one folder per target, and the logs; default BUILD/corpus), --timeout S
# (an input running longer is a finding; default 25, wall clock, so generous on a busy machine),
# --build DIR (default build-fuzz). Seeds are the shipped files, read in place through symlinks
# under BUILD/seeds.
# Exit status 1 when a target found a crash, a leak, a timeout or an out-of-memory input.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
build="$root/build-fuzz"
seconds=20
runs=0
timeout=25
corpus=""
targets=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --seconds) seconds=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --corpus) corpus=$2; shift 2 ;;
    --timeout) timeout=$2; shift 2 ;;
    --build) build=$2; shift 2 ;;
    -h|--help) awk 'NR > 1 && !/^#/ {exit} NR > 1 {sub(/^# ?/, ""); print}' "$0"; exit 0 ;;
    -*) echo "fuzz: unknown option $1 (see --help)" >&2; exit 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done
all=(trace_file trace_follow ros_map_yaml map_image movingai_map movingai_scen problem dataset_index
     bench_results bench_journal server_requests)
[[ ${#targets[@]} -gt 0 ]] || targets=("${all[@]}")
build=$(mkdir -p "$build" && cd "$build" && pwd)
corpus=${corpus:-$build/corpus}
logs="$corpus/logs"
shared_maps=$(cd "$root/.." && pwd)/shared/maps

# ---- build
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  CC=clang-14 CXX=clang++-14 cmake -S "$root" -B "$build" -DHYPOSCOPE_BUILD_FUZZ=ON \
    -DHYPOSCOPE_BUILD_TESTS=OFF -DHYPOSCOPE_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g" >/dev/null
fi
nice -n 10 cmake --build "$build" -j2 --target fuzzers

# ---- seeds: symlinks to the shipped files; the few no file provides written once by a real run
generated="$build/seeds-generated"
if [[ ! -f "$generated/trace/short.hpstrace" ]]; then
  ASAN_OPTIONS=detect_leaks=0 "$build/fuzz/fuzz_write_seeds" "$generated"
fi
link_seeds() {  # link_seeds TARGET FILE...
  local dir="$build/seeds/$1"; shift
  rm -rf "$dir"; mkdir -p "$dir"
  local f
  for f in "$@"; do
    [[ -f "$f" ]] && ln -sf "$f" "$dir/$(echo "${f#"$root"/}" | tr '/' '_')"
  done
  return 0
}
shopt -s nullglob
link_seeds trace_file "$root"/tests/data/traces/*.hpstrace "$generated"/trace/*.hpstrace
link_seeds trace_follow "$root"/tests/data/traces/*.hpstrace "$generated"/trace/*.hpstrace
link_seeds ros_map_yaml "$root"/tests/data/ros_yaml/*.yaml "$root"/datasets/demo/maps/*.yaml \
  "$root"/datasets/examples/*/*.yaml "$shared_maps"/ros/*/*.yaml
link_seeds map_image "$root"/tests/data/ros_yaml/*.pgm "$root"/datasets/demo/maps/*.png "$shared_maps"/ros/*/*.pgm \
  "$shared_maps"/ros/*/*.png
link_seeds movingai_map "$shared_maps"/movingai/*/*.map
link_seeds movingai_scen "$shared_maps"/movingai/*/*.scen
link_seeds problem "$root"/datasets/*/*-*.json "$root"/datasets/*/*/*-*.json
link_seeds dataset_index "$root"/datasets/*/index.json "$root"/datasets/*/*/index.json
link_seeds bench_results "$generated"/bench/results.json
link_seeds bench_journal "$generated"/journal/*.jsonl
# Server requests: one file per line of fuzz/server_requests.seeds (tab: the body follows), and an
# upload of the short trace.
mkdir -p "$build/seeds/server_requests"
rm -f "$build/seeds/server_requests"/*
n=0
while IFS= read -r line; do
  [[ -z "$line" || "$line" == \#* ]] && continue
  n=$((n + 1))
  printf '%s\n%s' "${line%%$'\t'*}" "$( [[ "$line" == *$'\t'* ]] && printf '%s' "${line#*$'\t'}")" \
    > "$build/seeds/server_requests/request_$n"
done < "$root/fuzz/server_requests.seeds"
{ printf 'POST /api/v1/traces?name=up\n'; cat "$generated/trace/short.hpstrace"; } > "$build/seeds/server_requests/upload"

# ---- run, one target at a time
max_len() {  # the largest input each target is given (bytes)
  case "$1" in
    trace_file|trace_follow|server_requests|map_image|movingai_map) echo 65536 ;;
    *) echo 16384 ;;
  esac
}
dict_of() {
  case "$1" in
    ros_map_yaml) echo ros_map_yaml ;;
    movingai_map|movingai_scen) echo movingai ;;
    problem|dataset_index) echo problem ;;
    bench_results|bench_journal) echo bench ;;
    server_requests) echo server_requests ;;
  esac
}
found=0
mkdir -p "$corpus"  # a fresh build folder has none yet
report="$corpus/fuzz-report.txt"
printf '%-16s %12s %8s %9s %7s %7s %16s  %s\n' target executions seconds exec/s cov ft "corpus files/B" result > "$report"
for t in "${targets[@]}"; do
  bin="$build/fuzz/fuzz_$t"
  [[ -x "$bin" ]] || { echo "fuzz: no target $t (known: ${all[*]})" >&2; exit 2; }
  mkdir -p "$corpus/$t" "$build/artifacts/$t" "$logs/$t"
  args=(-max_total_time="$seconds" -rss_limit_mb=2048 -timeout="$timeout" -max_len="$(max_len "$t")" -print_final_stats=1
        -jobs=1 -workers=1 -artifact_prefix="$build/artifacts/$t/")
  [[ "$runs" -gt 0 ]] && args+=(-runs="$runs")
  d=$(dict_of "$t")
  [[ -n "$d" ]] && args+=(-dict="$root/fuzz/dict/$d.dict")
  echo "fuzz: $t for at most ${seconds} s$([[ "$runs" -gt 0 ]] && echo " or $runs executions")"
  started=$(date +%s)
  status=0
  # -jobs=1: one worker process, its output in fuzz-0.log of the working folder.
  (cd "$logs/$t" && rm -f fuzz-0.log && nice -n 19 "$bin" "${args[@]}" "$corpus/$t" "$build/seeds/$t" \
     >/dev/null 2>&1) || status=$?
  elapsed=$(( $(date +%s) - started ))
  log="$logs/$t/fuzz-0.log"
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | tail -1 | awk '{print $2}' || true)
  rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | tail -1 | awk '{print $2}' || true)
  cov=$(grep -o ' cov: [0-9]*' "$log" | tail -1 | awk '{print $2}' || true)
  ft=$(grep -o ' ft: [0-9]*' "$log" | tail -1 | awk '{print $2}' || true)
  files=$(find "$corpus/$t" -type f | wc -l)
  bytes=$(find "$corpus/$t" -type f -printf '%s\n' | awk '{s += $1} END {print s + 0}')
  result=ok
  # slow-unit-* inputs are noted, not findings: the clock is wall time, and on a busy machine a
  # pause of the process looks like a slow input (rerun it to see).
  artifact=$(grep -o "Test unit written to [^ ]*" "$log" | grep -v "/slow-unit-" | tail -1 | sed 's/Test unit written to //' || true)
  slow=$(grep -o "Test unit written to [^ ]*/slow-unit-[^ ]*" "$log" | tail -1 | sed 's/Test unit written to //' || true)
  [[ -f "$log" ]] || { echo "fuzz: $t wrote no log" >&2; status=1; }
  if [[ $status -ne 0 || -n "$artifact" ]]; then
    found=1
    result="FOUND $(grep -m1 -o 'ERROR: [A-Za-z]*: [^ ]*\|ERROR: libFuzzer: [a-z-]*' "$log" || echo "exit $status") ${artifact}"
  elif [[ -n "$slow" ]]; then
    result="ok (slowest input $(grep -o 'Slowest unit: [0-9]* s' "$log" | tail -1 | awk '{print $3}') s: $slow)"
  fi
  printf '%-16s %12s %8s %9s %7s %7s %16s  %s\n' "$t" "${execs:-?}" "$elapsed" "${rate:-?}" "${cov:-?}" "${ft:-?}" \
    "$files/$bytes" "$result" | tee -a "$report"
done
echo
cat "$report"
echo "fuzz: corpora in $corpus, logs in $logs, report in $report, findings in $build/artifacts"
exit $found
