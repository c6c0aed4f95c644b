#!/usr/bin/env bash
# Installs the Debian packages geofig needs, in two sets:
#   scripts/setup.sh render   what building geofig and rendering figures need
#                             (scripts/figures.sh)
#   scripts/setup.sh test     the render set and what the test suite, fuzzing,
#   scripts/setup.sh          packaging and the vector checks need (scripts/test.sh)
# Idempotent: packages already installed are skipped, and `apt-get update`
# runs only when something is missing. Works as root on a fresh Debian 12
# machine (or through sudo where the user is not root).
set -euo pipefail

set_name=${1:-test}
render=(
  # toolchain
  g++ cmake make pkg-config
  # geometry core
  libeigen3-dev
  # rendering: OSMesa and EGL (surfaceless) on Mesa's llvmpipe
  libosmesa6-dev libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri
  # PNG out: stb_image_write with libdeflate as its deflate
  libstb-dev libdeflate-dev
  # labels: FreeType and the Latin Modern fonts (Latin Modern Math has the MATH table); the
  # fonts a style's `font:` chooses: TeX Gyre's math fonts, their text fonts, DejaVu Serif
  libfreetype-dev fonts-lmodern fonts-texgyre-math fonts-texgyre fonts-dejavu-core
  # vector output (PDF, SVG) through Cairo
  libcairo2-dev
  # scenes and meshes
  libyaml-cpp-dev libassimp-dev
  # robots read from URDF files (`robot: {urdf: FILE}`)
  liburdfdom-dev
  # `geofig serve`: cpp-httplib, the HTTP server of its local page (Debian builds it as a library)
  libcpp-httplib-dev
)
test=(
  # the suite
  libgtest-dev
  # fuzzing (scripts/fuzz.sh): clang with libFuzzer and its sanitizer runtimes
  clang libclang-rt-14-dev
  # the vector checks rasterize PDF and SVG with poppler's pdftocairo and
  # librsvg's rsvg-convert
  poppler-utils librsvg2-bin
  # the typesetter is compared with real TeX (tests/typeset/tex_comparison_test.cpp)
  texlive-latex-base
  # animation: `geofig animate --video` joins frames with ffmpeg (and its test needs it)
  ffmpeg
  # the test that compiles `animate --format pdf`'s frames with LaTeX's animate
  # package (in texlive-latex-extra) by pdflatex
  texlive-latex-base texlive-latex-recommended texlive-latex-extra
  # the test of `geofig check`'s HTML report opens it in a real headless browser,
  # and the test of `geofig serve` drives it with puppeteer-core (npm, below)
  chromium
  # the README's distributed lines, run for real by tests/distributed: a
  # single-node Slurm (with munge) and GNU parallel
  slurm-wlm munge parallel
  # install and package: the man page from the help (help2man), the .deb's
  # library dependencies (dpkg-shlibdeps, in dpkg-dev) and Debian's own check
  # of the package (lintian, run by tests/install/deb.sh)
  help2man dpkg-dev lintian
)
case $set_name in
  render) packages=("${render[@]}") ;;
  test) packages=("${render[@]}" "${test[@]}") ;;
  *) echo "geofig setup: error: unknown package set '$set_name' (render or test)" >&2; exit 2 ;;
esac

browser_test=$(cd "$(dirname "$0")/.." && pwd)/tests/browser
install_browser_test() {
  # The browser test of `geofig serve` drives Chromium with puppeteer-core
  # from npm, pinned by tests/browser/package-lock.json, into that folder only.
  # Node and npm come from the machine (Debian's nodejs and npm, or another
  # Node.js): without them the test skips, saying so.
  [ "$set_name" = test ] || return 0
  if ! command -v npm >/dev/null; then
    echo "setup: no npm: the browser test of serve will skip (apt install nodejs npm to run it)"
  elif [ ! -d "$browser_test/node_modules/puppeteer-core" ]; then
    echo "setup: npm ci in tests/browser (puppeteer-core, for the browser test of serve)"
    (cd "$browser_test" && npm ci --no-audit --no-fund --silent)
  fi
}

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q '^install ok installed$'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages of the $set_name set present"
  install_browser_test
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "setup: need root (or sudo) to install: ${missing[*]}" >&2; exit 2; }
  sudo="sudo"
fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
install_browser_test
echo "setup: done"
