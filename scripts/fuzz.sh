#!/usr/bin/env bash
# Builds the libFuzzer harnesses (fuzz/, clang-14, ASan + UBSan) into their own
# build directory and runs every fuzz target for SECONDS each; prints a table of
# executions, crashes and executions per second. See --help.
set -euo pipefail
cd "$(dirname "$0")/.."

usage() {
  cat <<'EOF'
Usage: scripts/fuzz.sh [--no-build] [SECONDS] [TARGET...]

Installs what is missing (scripts/setup.sh --packages-only clang-14
libclang-rt-14-dev), configures the instrumented tree that
scripts/test.sh --sanitize also uses (build-sanitize/: FPX_FUZZ=ON, clang-14;
every fpx library compiled with -fsanitize=fuzzer-no-link,address,undefined)
if needed and builds the harnesses, then runs
each libFuzzer target for SECONDS (default 60; 0 = no time limit) with
-rss_limit_mb=2048 -timeout=10, and prints one row per target: executions,
crashes (crashes, timeouts, out-of-memory and leaks) and executions per second.
Exits 1 when any target crashed. With TARGET names only those run.
--no-build runs the harnesses as built (no configure, no build step): for a
second fuzz.sh beside a first one, or beside a build of other targets, in the
same tree (two builds must never run in one tree at once).

Each target feeds one reader (fuzz/<target>_fuzz.cpp). Its seed corpus is
assembled into the build directory from the assets, fuzz/seeds/, the committed
regression inputs (tests/data/fuzz_regressions/) and the shared data in
FPX_DATA_DIR (default ../shared/data); the corpus grows there from run to run.

Environment:
  FPX_FUZZ_RUNS=N        also stop a target after N executions (-runs=N); with
                         SECONDS=0 every target runs exactly N executions
  FPX_FUZZ_MAX_LEN=N     longest input libFuzzer makes (-max_len=N; default: the
                         longest seed). 4096 keeps ros_map fast: longer inputs are
                         mostly YAML that yaml-cpp's scanner takes tens of ms on
  FPX_FUZZ_BUILD_DIR=D   the instrumented build directory (default build-sanitize)
  FPX_DATA_DIR=D         the shared real data (maps, TSPLIB, trajectories)
  FPX_JOBS=N             build jobs (default: the CPUs)

Output in the build directory:
  fuzz/fuzz_<target>             the harness executables
  fuzz-corpus/<target>/          the corpus (seeds, then what the fuzzer found)
  fuzz-artifacts/<target>/       crash-*, timeout-*, oom-*, leak-* inputs
  fuzz-logs/<target>.log         libFuzzer's output of the last run

A crash input is replayed with  build-sanitize/fuzz/fuzz_<target> FILE  and, once
fixed, becomes a regression test: copy it to tests/data/fuzz_regressions/<target>/.
EOF
}

TARGETS=(ros_map image houseexpo dxf geojson plan_json environment planner_preset fidelity
         mesh_ply mesh_obj tum kitti euroc tsplib tsplib_tour sweep_manifest)
SECONDS_PER_TARGET=60
selected=()
build=1
for arg in "$@"; do
  case "$arg" in
    -h | --help) usage; exit 0 ;;
    --no-build) build=0 ;;
    '' | *[!0-9]*)
      if [[ " ${TARGETS[*]} " == *" $arg "* ]]; then
        selected+=("$arg")
      else
        echo "fpx fuzz: unknown target or option '$arg' (targets: ${TARGETS[*]})" >&2
        exit 2
      fi ;;
    *) SECONDS_PER_TARGET=$arg ;;
  esac
done
[ ${#selected[@]} -gt 0 ] || selected=("${TARGETS[@]}")

source scripts/sanitize-env.sh
BUILD_DIR=${FPX_FUZZ_BUILD_DIR:-$FPX_SANITIZE_BUILD_DIR}
DATA_DIR=${FPX_DATA_DIR:-$(cd .. && pwd)/shared/data}
JOBS=${FPX_JOBS:-$(nproc)}
MAX_SEED_BYTES=65536

# --- build ------------------------------------------------------------------
build_harnesses() {
  ./scripts/setup.sh --packages-only "${FPX_SANITIZE_PACKAGES[@]}"
  if [ ! -f "$BUILD_DIR/build.ninja" ]; then
    # shellcheck disable=SC2086  # the arguments are split on purpose
    cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release $FPX_SANITIZE_CMAKE_ARGS \
      > "$BUILD_DIR.configure.log" 2>&1 || { cat "$BUILD_DIR.configure.log"; exit 1; }
    rm -f "$BUILD_DIR.configure.log"
  fi
  cmake --build "$BUILD_DIR" -j "$JOBS" --target $(printf 'fuzz_%s ' "${selected[@]}")
}
[ $build -eq 0 ] || build_harnesses
for target in "${selected[@]}"; do
  [ -x "$BUILD_DIR/fuzz/fuzz_$target" ] ||
    { echo "fpx fuzz: $BUILD_DIR/fuzz/fuzz_$target is not built" >&2; exit 2; }
done

# --- seed corpora -----------------------------------------------------------
# Copies FILE into the corpus DIR under a name made from its path (no size cap
# for the committed seeds; shared data above MAX_SEED_BYTES is skipped).
add_seed() {
  local dir=$1 file=$2
  [ -f "$file" ] || return 0
  [ "$(stat -c %s "$file")" -le $MAX_SEED_BYTES ] || return 0
  cp -n "$file" "$dir/seed-$(echo "$file" | tr '/' '_')" 2>/dev/null || true
}

# map_server seeds: the YAML with `image: image`, the line FPX_IMAGE, the image.
add_ros_seed() {
  local dir=$1 yaml=$2 image
  image=$(sed -n 's/^image:[[:space:]]*"\{0,1\}\([^"]*\)"\{0,1\}[[:space:]]*$/\1/p' "$yaml" | head -1)
  [ -n "$image" ] || return 0
  [[ "$image" == /* ]] || image="$(dirname "$yaml")/$image"
  [ -f "$image" ] && [ "$(stat -c %s "$image")" -le $MAX_SEED_BYTES ] || return 0
  { sed 's/^image:.*/image: image/' "$yaml"; printf '\nFPX_IMAGE\n'; cat "$image"; } \
    > "$dir/seed-$(echo "$yaml" | tr '/' '_')"
}

# Shared data files of a target (what the readers meet in practice).
shared_seeds() {
  local d=$DATA_DIR
  [ -d "$d" ] || return 0
  case "$1" in
    image) find "$d/maps" -type f \( -name '*.png' -o -name '*.pgm' -o -name '*.bmp' \) ;;
    houseexpo) find "$d/maps/houseexpo" -name '*.json' ;;
    geojson) find "$d/maps" -name '*.geojson' ;;
    mesh_ply) find "$d/maps" -name '*.ply' ;;
    tsplib) find "$d/tsplib" -name '*.tsp' ;;
  esac 2>/dev/null || true
}

# Repository files of a target.
asset_seeds() {
  case "$1" in
    image) find assets/plans -name '*.png' ;;
    dxf) find assets/plans -name '*.dxf' ;;
    geojson) find assets/plans -name '*.geojson' ;;
    environment) find assets/environments -name '*.yaml' ;;
    planner_preset) find assets/planners -name '*.yaml' ;;
  esac
}

assemble_corpus() {
  local target=$1 dir=$BUILD_DIR/fuzz-corpus/$1 f
  mkdir -p "$dir"
  for f in fuzz/seeds/"$target"/* tests/data/fuzz_regressions/"$target"/*; do
    [ -f "$f" ] && cp -n "$f" "$dir/seed-$(echo "$f" | tr '/' '_')"
  done
  while read -r f; do add_seed "$dir" "$f"; done < <(asset_seeds "$target"; shared_seeds "$target")
  case "$target" in
    ros_map)
      while read -r f; do add_ros_seed "$dir" "$f"; done \
        < <(find assets/plans "$DATA_DIR/maps" -name '*.yaml' 2>/dev/null) ;;
    tum)  # the first poses of the TUM RGB-D trajectories
      for f in "$DATA_DIR"/trajectories/*.txt; do
        [ -f "$f" ] && head -n 200 "$f" > "$dir/seed-$(basename "$f")"
      done ;;
  esac
  return 0
}

dictionary() {
  case "$1" in
    dxf) echo fuzz/dict/dxf.dict ;;
    houseexpo | geojson | plan_json | sweep_manifest) echo fuzz/dict/json.dict ;;
    ros_map | environment | planner_preset | fidelity) echo fuzz/dict/yaml.dict ;;
    mesh_ply | mesh_obj | tum | kitti | euroc | tsplib | tsplib_tour) echo fuzz/dict/text.dict ;;
  esac
}

# --- run --------------------------------------------------------------------
# Inputs libFuzzer saved as failures (slow-unit-* files are only slow, not failures).
count_artifacts() {
  find "$1" -type f \( -name 'crash-*' -o -name 'timeout-*' -o -name 'oom-*' -o -name 'leak-*' \) |
    wc -l
}

# The harnesses write each input to a scratch file: in memory (/dev/shm) when
# there is one, else in the build directory (a disk write per input is 7x slower).
scratch=$PWD/$BUILD_DIR/fuzz-tmp
[ -d /dev/shm ] && [ -w /dev/shm ] && scratch=/dev/shm/fpx-fuzz-$$
mkdir -p "$BUILD_DIR/fuzz-logs" "$scratch"
trap 'rm -rf "/dev/shm/fpx-fuzz-$$"' EXIT
export TMPDIR=$scratch
# ASan fills fresh allocations with 0xbe only to make uninitialized reads stand
# out (it does not detect them); off for speed. Its error checks stay on.
export ASAN_OPTIONS=${ASAN_OPTIONS:-max_malloc_fill_size=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-$FPX_UBSAN_OPTIONS}
runs_flag=()
[ -n "${FPX_FUZZ_RUNS:-}" ] && runs_flag=("-runs=$FPX_FUZZ_RUNS")
[ -n "${FPX_FUZZ_MAX_LEN:-}" ] && runs_flag+=("-max_len=$FPX_FUZZ_MAX_LEN")

rows=()
failed=0
for target in "${selected[@]}"; do
  assemble_corpus "$target"
  artifacts=$BUILD_DIR/fuzz-artifacts/$target
  mkdir -p "$artifacts"
  before=$(count_artifacts "$artifacts")
  dict=$(dictionary "$target")
  log=$BUILD_DIR/fuzz-logs/$target.log
  echo "fpx fuzz: $target (${SECONDS_PER_TARGET} s${FPX_FUZZ_RUNS:+, at most $FPX_FUZZ_RUNS runs})" >&2
  status=0
  "$BUILD_DIR/fuzz/fuzz_$target" -max_total_time="$SECONDS_PER_TARGET" "${runs_flag[@]}" \
    -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 ${dict:+-dict=$dict} \
    -artifact_prefix="$artifacts/" "$BUILD_DIR/fuzz-corpus/$target" > "$log" 2>&1 || status=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  crashes=$(($(count_artifacts "$artifacts") - before))
  if [ "$status" -ne 0 ] && [ "$crashes" -eq 0 ]; then crashes=1; fi  # e.g. a startup failure
  [ "$crashes" -eq 0 ] || { failed=1; echo "fpx fuzz: $target crashed, see $log" >&2; }
  rows+=("$(printf '%-16s %12s %8s %8s' "$target" "${execs:-?}" "$crashes" "${rate:-?}")")
done

printf '%-16s %12s %8s %8s\n' target executions crashes exec/s
printf '%s\n' "${rows[@]}"
exit $failed
