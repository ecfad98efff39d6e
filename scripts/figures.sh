#!/usr/bin/env bash
# Every table and figure the documentation quotes, regenerated into docs/figures/ (one file
# per table, each with its commands, the device and the date; the pictures as PNG), and
# copied into the documentation's `<!-- figure: NAME -->` blocks.
#
#   scripts/figures.sh                  every figure, written (an hour or more on 2 idle
#                                       cores: the bench, the cost runs, bench-cli.sh, tune, the
#                                       statement growth, the corpora, the fresh clone's builds
#                                       and CI, the long fuzz runs)
#   scripts/figures.sh --only JOB ...   those jobs only, written (scripts/figures.py lists them)
#   scripts/figures.sh --quick          CI: the quick, deterministic jobs rerun into a
#                                       temporary folder and compared cell by cell with the
#                                       committed files, and every quoted block with its
#                                       file; exit 1 naming each number that moved. Writes
#                                       nothing (a minute or two on 2 cores)
#   scripts/figures.sh --quick --write  the quick jobs written (after a change that moves them)
#   scripts/figures.sh --sync           no job: every quoted block copied from its file again
#
# The timing jobs (bench, bench-axes, stability-cost*, specialize-gpu, bench-cli, gl-times,
# tune, cpu-time, cargo-bench, statement-growth, build-times and ci-time, which time a fresh
# clone of HEAD) must be run on an idle machine to
# be quoted; fuzz-long is deterministic but minutes long, so --quick leaves it out too; the
# corpus jobs need the corpora, expected at $HALFWAY_ESSL_CORPUS (default /work/corpus/essl)
# and $HALFWAY_HLSL_CORPUS (default /work/corpus/hlsl), and fail when a corpus is missing,
# empty or not the pinned one (docs/figures/corpus/README.md). Needs python3 and what
# scripts/setup.sh installs; bench-cli also naga-cli 30.0.1 and hyperfine, cpu-time perf and
# naga-cli.
set -euo pipefail
cd "$(dirname "$0")/.."
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
command -v python3 >/dev/null || { echo "figures: python3 is missing (apt-get install python3)" >&2; exit 2; }

mode=write
args=()
while (($#)); do
    case $1 in
        --quick) args+=(--quick); [[ $mode == write && ${explicit_write:-} != 1 ]] && mode=check ;;
        --write) mode=write; explicit_write=1 ;;
        --sync) mode=sync ;;
        --only) args+=(--only "${2:?--only takes a job name}"); shift ;;
        -h|--help) sed -n '2,27p' "$0"; exit 0 ;;
        *) echo "figures: unknown argument $1 (--quick, --write, --only JOB)" >&2; exit 2 ;;
    esac
    shift
done

[[ $mode == sync ]] || cargo build -q --bin halfway
exec python3 -B scripts/figures.py "$mode" "${args[@]}"
