#!/usr/bin/env bash
# Runs each libFuzzer harness built by the fuzz preset for a bounded time (docs/fuzzing.md).
#   tests/fuzz/run.sh [NAME...]      all harnesses of build/fuzz/fuzzers.tsv, or the ones named
# Environment: FUZZ_SECONDS (30 per harness), FUZZ_BUILD (build/fuzz), FUZZ_RSS_MB (2048),
# FUZZ_TIMEOUT_S (10: one input slower than this is a finding), FUZZ_KEEP=1 keeps the work folder.
# Each harness runs on a fresh copy of its seeds (tests/fuzz/corpus/NAME plus the data/ and tests/
# files its CMake line names), so the checked-in corpus never changes. Exit status 1 when any harness
# found a crash, a leak, a sanitizer report, a timeout or an out-of-memory; the reproducer's path is
# printed (replay it with `build/fuzz/tests/fuzz/NAME PATH`).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${FUZZ_BUILD:-$root/build/fuzz}"
seconds="${FUZZ_SECONDS:-30}"
rss_mb="${FUZZ_RSS_MB:-2048}"
timeout_s="${FUZZ_TIMEOUT_S:-10}"
manifest="$build/fuzzers.tsv"
[[ -f "$manifest" ]] || { echo "run.sh: $manifest not found: cmake --preset fuzz && cmake --build --preset fuzz" >&2; exit 2; }
work="$build/fuzz-run"
rm -rf "$work"
mkdir -p "$work"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"

failed=()
ran=0
while IFS=$'\t' read -r name exe max_len dict seeds_line; do
  [[ -n "$name" ]] || continue
  if (($# > 0)); then
    wanted=0
    for w in "$@"; do [[ "$w" == "$name" ]] && wanted=1; done
    ((wanted)) || continue
  fi
  [[ -x "$exe" ]] || { echo "run.sh: $exe is not built" >&2; failed+=("$name (not built)"); continue; }
  corpus="$work/$name/corpus"
  artifacts="$work/$name/artifacts"
  mkdir -p "$corpus" "$artifacts"
  IFS=$'\t' read -r -a seeds <<<"$seeds_line"
  for seed in "${seeds[@]}"; do
    if [[ -d "$seed" ]]; then
      find "$seed" -maxdepth 1 -type f -size -1024k -exec cp -t "$corpus" {} +
    elif [[ -f "$seed" ]]; then
      cp "$seed" "$corpus/"
    fi
  done
  args=(-max_total_time="$seconds" -max_len="$max_len" -rss_limit_mb="$rss_mb" -timeout="$timeout_s"
        -artifact_prefix="$artifacts/" -print_final_stats=1)
  [[ "$dict" != "-" ]] && args+=(-dict="$dict")
  echo "== $name: ${seconds}s on $(find "$corpus" -type f | wc -l) seeds"
  start=$(date +%s)
  if "$exe" "${args[@]}" "$corpus" >"$work/$name/log.txt" 2>&1; then
    grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" "$work/$name/log.txt" | tr '\n' ' ' || true
    echo "($(( $(date +%s) - start )) s)"
  else
    tail -n 60 "$work/$name/log.txt"
    for a in "$artifacts"/*; do
      [[ -e "$a" ]] && echo "run.sh: $name: reproducer $a (replay: $exe $a)"
    done
    failed+=("$name")
  fi
  ran=$((ran + 1))
done <"$manifest"

((ran > 0)) || { echo "run.sh: no harness matched" >&2; exit 2; }
if ((${#failed[@]} > 0)); then
  echo "run.sh: findings in: ${failed[*]} (logs and reproducers under $work)" >&2
  exit 1
fi
[[ "${FUZZ_KEEP:-0}" == 1 ]] || rm -rf "$work"
echo "run.sh: $ran harnesses, no findings"
