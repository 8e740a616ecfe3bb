#!/usr/bin/env bash
# Copy the plotly.js bundle the book serves itself (no CDN at view time).
#
#   tools/fetch_plotly.sh PYTHON DEST_DIR
#
# Takes plotly.min.js from the plotly Python package installed in PYTHON's
# environment (pinned and hash-checked by environment.lock), so that the browser
# library is the version the Python API writes figure specs for; checks the
# file's sha256 and version banner, and copies it into DEST_DIR (e.g.
# book/_vendor/plotly, served as _static/plotly/). Pages load it through
# book/explorer/plotly-loader.mjs, once per page.
set -euo pipefail

PLOTLY_PY_VERSION=7.2.0
PLOTLY_JS_VERSION=4.1.1
PLOTLY_JS_SHA256=3b6e15d45dbb7fca5bd2094291e961ddc5472cd887009e6009a56dab668d721f

python=${1:?usage: $0 PYTHON DEST_DIR}
dest=${2:?usage: $0 PYTHON DEST_DIR}

read -r version package < <("$python" -c \
    "import pathlib, plotly; print(plotly.__version__, pathlib.Path(plotly.__file__).parent)")
if [ "$version" != "$PLOTLY_PY_VERSION" ]; then
    echo "$0: plotly $version installed, expected $PLOTLY_PY_VERSION (update the pins here)" >&2
    exit 1
fi
src="$package/package_data/plotly.min.js"
echo "${PLOTLY_JS_SHA256}  ${src}" | sha256sum --check --quiet -
head -c 200 "$src" | grep -q "plotly.js v${PLOTLY_JS_VERSION}\b" \
    || { echo "$0: $src is not plotly.js v${PLOTLY_JS_VERSION}" >&2; exit 1; }

rm -rf "$dest"
mkdir -p "$dest"
cp "$src" "$dest/plotly.min.js"
license=$(ls "$package"/../plotly-"$PLOTLY_PY_VERSION".dist-info/licenses/LICENSE* \
    "$package"/../plotly-"$PLOTLY_PY_VERSION".dist-info/LICENSE* 2>/dev/null | head -1 || true)
if [ -n "$license" ]; then cp "$license" "$dest/LICENSE"; fi
echo "$PLOTLY_JS_VERSION" > "$dest/VERSION"
echo "plotly.js ${PLOTLY_JS_VERSION} (plotly ${PLOTLY_PY_VERSION}) -> ${dest}"
