#!/usr/bin/env bash
# run_fuzz.sh TARGET SEEDS WORK [libFuzzer options...]: one libFuzzer run of TARGET that
# starts from every input in SEEDS (the committed corpus: seeds and regression cases, never
# written to) and keeps what it finds in WORK (made empty first). Exit 0 when nothing
# crashed; a crash leaves its input in WORK/crash-* (copy it to SEEDS once fixed).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
target="$(realpath "$1")"; seeds="$(realpath -m "$2")"; work="$(realpath -m "$3")"; shift 3
rm -rf "$work"; mkdir -p "$work" "$seeds"
cd "$work"
# FuzzyLite's own leaks, each with its reason: test/fuzz/lsan.supp.
export LSAN_OPTIONS="suppressions=$here/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
# -rss_limit_mb: a loader that believes a length field and allocates gigabytes is a finding.
exec "$target" -rss_limit_mb=2048 -timeout=20 -print_final_stats=1 -artifact_prefix="$work/" \
  "$@" "$work" "$seeds"
