#!/usr/bin/env bash
# Re-creates vendor/naga: the naga crate exactly as crates.io publishes it, then halfway's
# patches (vendor/patches/naga/NNNN-*.diff, in order; vendor/README.md says what each fixes).
# The `.crate` file comes from Cargo's cache (or the path given) and must have the sha256
# that crates.io's index records for it, so no network is needed and nothing else can come in.
# It also rewrites vendor/patches/naga/upstream.sha256, the hash of every upstream file, which
# the `vendored_naga` test holds vendor/naga to (reverse-applying the patches).
# To bump naga: set VERSION and CHECKSUM (the `checksum` of naga in a Cargo.lock resolved
# without the `[patch.crates-io]`, or crates.io's index), rerun, and refresh any patch that
# no longer applies (`patch` reports which hunk).
# Usage: scripts/vendor-naga.sh [PATH/TO/naga-VERSION.crate]
set -euo pipefail
cd "$(dirname "$0")/.."
VERSION=30.0.2
CHECKSUM=fd0dd362bf26c0ffdd143df6da66a25d287e196eff482f117771010b207ad163
crate="${1:-}"
if [ -z "$crate" ]; then
    crate=$(ls "${CARGO_HOME:-$HOME/.cargo}"/registry/cache/*/naga-$VERSION.crate 2>/dev/null | head -n 1 || true)
fi
[ -n "$crate" ] && [ -f "$crate" ] || {
    echo "no naga-$VERSION.crate in Cargo's cache: download https://static.crates.io/crates/naga/naga-$VERSION.crate and pass its path" >&2
    exit 1
}
actual=$(sha256sum "$crate" | cut -d' ' -f1)
[ "$actual" = "$CHECKSUM" ] || { echo "$crate: sha256 $actual, crates.io publishes $CHECKSUM" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
tar -xzf "$crate" -C "$work"
upstream="$work/naga-$VERSION"
(cd "$upstream" && find . -type f | LC_ALL=C sort | sed 's|^\./||' | xargs sha256sum) > vendor/patches/naga/upstream.sha256
rm -rf vendor/naga
cp -a "$upstream" vendor/naga
for p in vendor/patches/naga/[0-9][0-9][0-9][0-9]-*.diff; do
    echo "applying $p"
    patch -d vendor/naga -p1 --quiet --forward --no-backup-if-mismatch -i "$PWD/$p"
done
echo "vendor/naga: naga $VERSION and $(ls vendor/patches/naga/[0-9][0-9][0-9][0-9]-*.diff | wc -l) patches"
