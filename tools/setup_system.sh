#!/usr/bin/env bash
# The system tools the checks of `make test` need, beside the venv: installed when missing
# and the machine can (Debian/Ubuntu apt, as root or with password-less sudo), else one
# clear line naming what to install and how, and a non-zero exit.
#
#   tools/setup_system.sh [browser] [pdf]      (both when no step is named)
#
#   browser  Chromium (Debian's chromium) for the headless-browser checks (make
#            book-browser), and a CJK font (fonts-wqy-zenhei) for their screenshots
#   pdf      TeX Live for the PDF book (make pdf): texlive-xetex, texlive-latex-extra
#            (Sphinx's LaTeX packages), texlive-fonts-recommended (hyperref's link font),
#            latexmk, the DejaVu fonts (text and math); poppler-utils (pdftotext,
#            pdfimages) for its check (make book-pdf); the CJK font (WenQuanYi Zen Hei,
#            which book/latex/urr2rru-book.sty names) for the Chinese text
#
# Environment:
#   URR2RRU_SKIP_BROWSER=1, URR2RRU_SKIP_PDF=1   opt out of a step on purpose: nothing is
#       checked or installed for it, one line says what is skipped, and the Makefile does
#       not run that step's checks (make test's last line repeats it)
#   URR2RRU_REQUIRE_BROWSER=1, URR2RRU_REQUIRE_PDF=1 (set by .ci/run)   a skip of that
#       step is refused
#   URR2RRU_NO_INSTALL=1   never install, only check (tests/test_setup_system.py)
#   URR2RRU_SETUP_LOG      apt-get's output (default: build/setup_system.log)
#
# Everything is looked up on PATH (a test hides Chromium by running this with a PATH
# without it). Exit status: 0 ready (or skipped on purpose), 1 something missing that
# could not be installed, 2 bad usage or a skip that is also required.
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
say() { echo "setup: $*"; }
fail() { echo "setup: $1" >&2; exit "${2:-1}"; }

steps=("$@")
[ ${#steps[@]} -gt 0 ] || steps=(browser pdf)
for step in "${steps[@]}"; do
    case $step in browser|pdf) ;; *) fail "unknown step '$step' (browser, pdf)" 2 ;; esac
done

# --- the probes: one per package, on PATH (commands), kpsewhich (TeX files), fc-list (fonts)
have() { command -v "$1" >/dev/null 2>&1; }
have_all() { local c; for c in "$@"; do have "$c" || return 1; done; }
tex_files() {
    have kpsewhich || return 1
    local f; for f in "$@"; do [ -n "$(kpsewhich "$f" 2>/dev/null)" ] || return 1; done
}
font() { have fc-list && [ -n "$(fc-list "$1" family 2>/dev/null)" ]; }

probe() {  # probe PACKAGE: is what this project needs from PACKAGE there?
    case $1 in
        chromium) have chromium || have chromium-browser ;;
        texlive-xetex) have xelatex ;;
        latexmk) have latexmk ;;
        texlive-latex-extra) tex_files fncychap.sty tabulary.sty capt-of.sty needspace.sty \
            wrapfig.sty newunicodechar.sty ;;
        texlive-fonts-recommended) tex_files phvr7t.tfm pcrr8t.tfm ptmr8t.tfm ;;
        fonts-dejavu-core) font "DejaVu Sans" && font "DejaVu Serif" && font "DejaVu Sans Mono" ;;
        fonts-dejavu-extra) font "DejaVu Math TeX Gyre" ;;
        poppler-utils) have_all pdftotext pdfimages ;;
        fonts-wqy-zenhei) font "WenQuanYi Zen Hei" ;;
        *) return 1 ;;
    esac
}

# The four things, each installed with one line saying so: "label|packages".
GROUPS_browser=("Chromium|chromium" "the CJK font|fonts-wqy-zenhei")
GROUPS_pdf=("TeX Live|texlive-xetex texlive-latex-extra texlive-fonts-recommended latexmk fonts-dejavu-core fonts-dejavu-extra"
            "poppler|poppler-utils" "the CJK font|fonts-wqy-zenhei")
SKIPPED_browser="the headless-Chromium checks (make book-browser: every page, the explorer, the interactive figures)"
SKIPPED_pdf="the PDF book (make pdf) and its check (make book-pdf)"

declare -A seen=()
checked=() labels=() missing=() skips=()
for step in "${steps[@]}"; do
    upper=${step^^}
    skip_var=URR2RRU_SKIP_$upper require_var=URR2RRU_REQUIRE_$upper
    if [ "${!skip_var:-}" = 1 ]; then
        [ "${!require_var:-}" = 1 ] && fail "$skip_var=1 and $require_var=1: a required step cannot be skipped" 2
        skipped=SKIPPED_$step
        say "$skip_var=1: skipping ${!skipped}"
        continue
    fi
    groups=GROUPS_$step[@] short=0
    for group in "${!groups}"; do
        label=${group%%|*} want=()
        for pkg in ${group#*|}; do
            probe "$pkg" && continue
            short=1
            [ -n "${seen[$pkg]:-}" ] || want+=("$pkg")
            seen[$pkg]=1
        done
        [[ " ${checked[*]} " == *" $label "* ]] || checked+=("$label")
        if [ ${#want[@]} -gt 0 ]; then labels+=("$label (${want[*]})"); missing+=("${want[@]}"); fi
    done
    [ $short = 0 ] || skips+=("$skip_var=1")
done
[ ${#checked[@]} -gt 0 ] || exit 0
list() {  # list SEPARATOR ITEM...: "a, b and c"
    local sep=$1; shift
    local out=$1; shift
    while [ $# -gt 1 ]; do out+=", $1"; shift; done
    [ $# -eq 0 ] || out+=" $sep $1"
    echo "$out"
}
if [ ${#missing[@]} -eq 0 ]; then
    say "present: $(list and "${checked[@]}")"
    exit 0
fi

# Can this machine install? apt-get, and root or password-less sudo (never a prompt).
why_not=""
sudo=()
if [ "${URR2RRU_NO_INSTALL:-}" = 1 ]; then why_not="installing is off (URR2RRU_NO_INSTALL=1)"
elif ! have apt-get; then why_not="no apt-get here (install the equivalents with your package manager)"
elif [ "$EUID" -ne 0 ]; then
    if have sudo && sudo -n true 2>/dev/null; then sudo=(sudo)
    else why_not="not root and no password-less sudo"; fi
fi
if [ -n "$why_not" ]; then
    fail "missing $(list and "${labels[@]}"), and $why_not: install them as root with \`apt-get install --no-install-recommends ${missing[*]}\`, or set $(list or "${skips[@]}") to skip those checks"
fi

log=${URR2RRU_SETUP_LOG:-build/setup_system.log}
mkdir -p "$(dirname "$log")"
for label in "${labels[@]}"; do say "installing $label with ${sudo[*]:+sudo }apt-get"; done
apt=("${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=600 -y -qq)
start=$SECONDS
# A fresh image has no package lists: update once and retry when the install fails.
if ! { "${apt[@]}" install --no-install-recommends "${missing[@]}" \
        || { "${apt[@]}" update && "${apt[@]}" install --no-install-recommends "${missing[@]}"; }; } \
        >"$log" 2>&1; then
    fail "apt-get install ${missing[*]} failed ($log: $(tail -n 1 "$log"))"
fi
still=()
for pkg in "${missing[@]}"; do probe "$pkg" || still+=("$pkg"); done
[ ${#still[@]} -eq 0 ] || fail "installed, but what the checks need from ${still[*]} is still missing ($log)"
say "installed ${missing[*]} in $((SECONDS - start)) s"
