#!/usr/bin/env bash
# Fetch the MathJax 3 files the book serves itself (no CDN at view time).
#
#   tools/fetch_assets.sh DEST_DIR
#
# Takes the pinned tarball from the npm registry with `npm pack`, checks its
# sha256, and copies into DEST_DIR (e.g. book/_vendor/mathjax) the combined
# component tex-chtml.js plus what it loads at run time, relative to its own
# URL: the CHTML woff fonts, the TeX extensions that \require / autoload pull
# in, and the menu / accessibility components (with speech-rule-engine data).
set -euo pipefail

MATHJAX_VERSION=3.2.2
MATHJAX_SHA256=1b9c0a1c44df864e915690558e72adb9cc5203360daefd385084ced3b6c64c09

dest=${1:?usage: $0 DEST_DIR}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

(cd "$tmp" && npm pack --silent "mathjax@${MATHJAX_VERSION}" >/dev/null)
tarball="$tmp/mathjax-${MATHJAX_VERSION}.tgz"
echo "${MATHJAX_SHA256}  ${tarball}" | sha256sum --check --quiet -
tar -xzf "$tarball" -C "$tmp"

src="$tmp/package/es5"
rm -rf "$dest"
mkdir -p "$dest/input/tex" "$dest/output/chtml/fonts"
cp "$src/tex-chtml.js" "$dest/"
cp -R "$src/input/tex/extensions" "$dest/input/tex/"
cp -R "$src/output/chtml/fonts/woff-v2" "$dest/output/chtml/fonts/"
cp -R "$src/ui" "$src/a11y" "$src/sre" "$dest/"
cp "$tmp/package/LICENSE" "$dest/LICENSE"
echo "$MATHJAX_VERSION" > "$dest/VERSION"
echo "MathJax ${MATHJAX_VERSION} -> ${dest}"
