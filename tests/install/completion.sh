#!/usr/bin/env bash
# The bash completion (packaging/geofig.bash-completion) completes commands and
# each command's options from geofig's own --help.
set -euo pipefail
build=$(cd "${1:?usage: completion.sh BUILD_DIR SOURCE_DIR}" && pwd)
source_dir=$(cd "${2:?}" && pwd)
export PATH=$build:$PATH
complete() { :; }  # the script registers itself; only the function is tested
compopt() { :; }
shopt -s extglob  # as bash-completion sets it: the scene filter is an extended glob
# shellcheck source=/dev/null
source "$source_dir/packaging/geofig.bash-completion"
try() {  # try WORD... : complete the last word
  COMP_WORDS=("$@")
  COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
  COMPREPLY=()
  _geofig
  echo "${COMPREPLY[*]}"
}
fail() { echo "completion: FAIL: $*"; exit 1; }
[[ " $(try geofig re) " == *" render "* ]] || fail "geofig re<TAB> does not offer render"
[[ " $(try geofig ac) " == " accept " ]] || fail "geofig ac<TAB>: $(try geofig ac)"
[[ " $(try geofig animate --fr) " == *" --frames "* ]] || fail "animate --fr<TAB>: $(try geofig animate --fr)"
[[ " $(try geofig accept --a) " == *" --all "* ]] || fail "accept --a<TAB>: $(try geofig accept --a)"
[[ " $(try geofig render x.yaml --backend e) " == " egl " ]] || fail "--backend e<TAB>"
# Option values are words, not file names: run where a file starting p, s
# exists, so a completion of files would show.
cd "$(mktemp -d)"
touch pdf-notes.txt svg.yaml png
[[ " $(try geofig render x.yaml --format '') " == " png pdf svg " ]] || fail "--format <TAB>: $(try geofig render x.yaml --format '')"
[[ " $(try geofig render x.yaml --format p) " == " png pdf " ]] || fail "--format p<TAB>: $(try geofig render x.yaml --format p)"
[[ " $(try geofig check x.yaml --format png,s) " == " png,svg " ]] || fail "--format png,s<TAB>: $(try geofig check x.yaml --format png,s)"
[[ " $(try geofig render x.yaml --format = s) " == " svg " ]] || fail "--format=s<TAB>: $(try geofig render x.yaml --format = s)"
[[ " $(try geofig render x.yaml --backend = o) " == " osmesa " ]] || fail "--backend=o<TAB>"
[[ " $(try geofig sheet --backend '') " == " osmesa egl " ]] || fail "--backend <TAB>: $(try geofig sheet --backend '')"
[[ -z "$(try geofig render x.yaml --dpi '')" ]] || fail "--dpi <TAB> offers $(try geofig render x.yaml --dpi '')"
[[ " $(try geofig render -o p) " == *" pdf-notes.txt "* ]] || fail "-o p<TAB> offers no file: $(try geofig render -o p)"
[[ " $(try geofig render s) " == " svg.yaml " ]] || fail "a scene: $(try geofig render s)"
echo "completion: ok"
