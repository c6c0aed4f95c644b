#!/usr/bin/env bash
# The bash completion (packaging/geofig.bash-completion) completes commands and
# each command's options from geofig's own --help.
set -euo pipefail
build=$(cd "${1:?usage: completion.sh BUILD_DIR SOURCE_DIR}" && pwd)
source_dir=$(cd "${2:?}" && pwd)
export PATH=$build:$PATH
complete() { :; }  # the script registers itself; only the function is tested
compopt() { :; }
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
echo "completion: ok"
