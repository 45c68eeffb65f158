#!/usr/bin/env bash
# run_fuzz.sh TARGET SEEDS WORK [libFuzzer options...]: one libFuzzer run of TARGET that
# starts from every input in SEEDS (the committed corpus: seeds and regression cases, never
# written to) and keeps what it finds in WORK (made empty first). Exit 0 when nothing
# crashed; a crash leaves its input in WORK/crash-* (copy it to SEEDS once fixed).
set -euo pipefail
target="$1"; seeds="$2"; work="$3"; shift 3
rm -rf "$work"; mkdir -p "$work" "$seeds"
cd "$work"
# -rss_limit_mb: a loader that believes a length field and allocates gigabytes is a finding.
exec "$target" -rss_limit_mb=2048 -timeout=20 -print_final_stats=1 -artifact_prefix="$work/" \
  "$@" "$work" "$seeds"
