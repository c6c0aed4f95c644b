#!/usr/bin/env bash
# geofig_add_golden_tests (cmake/GeofigGolden.cmake) on a project of its own:
# every scene registered, .yaml and .yml alike, named as geofig names its
# golden; a golden whose scene is gone reported at configure time by name; two
# scenes of one name refused; the summary page's test after them. Configures only: the tests it registers are
# listed, not run (GEOFIG is a stand-in).
set -euo pipefail
source_dir=$(cd "${1:?usage: golden_function.sh SOURCE_DIR WORK_DIR}" && pwd)
work=${2:?}
rm -rf "$work"
mkdir -p "$work/project/figures" "$work/project/golden"
fail() { echo "golden_function: FAIL: $*"; exit 1; }
# The configure log as one line: CMake wraps a warning's words.
said() { tr -s ' \n' ' ' <configure.log | grep -o "$1" | wc -l; }
cd "$work/project"
cat >CMakeLists.txt <<CMAKE
cmake_minimum_required(VERSION 3.25)
project(golden_function LANGUAGES NONE)
include($source_dir/cmake/GeofigGolden.cmake)
enable_testing()
geofig_add_golden_tests(DIR \${CMAKE_SOURCE_DIR}/figures GOLDEN \${CMAKE_SOURCE_DIR}/golden GEOFIG /bin/true
                        OTHER_GOLDENS sheet)
CMAKE
for f in figures/frame.yaml figures/helix.yml figures/fig.3.1.yaml; do echo "draw: []" >"$f"; done
for g in frame frame.ids helix gone gone.ids sheet; do : >"golden/$g.png"; done

cmake -S . -B build >configure.log 2>&1 || { cat configure.log; fail "the project did not configure"; }
(cd build && ctest -N) >tests.log
for t in golden.frame golden.helix golden.fig.3.1; do
  grep -q "Test *#[0-9]*: $t\$" tests.log || { cat tests.log; fail "$t is not registered"; }
done
[ "$(grep -c 'Test *#[0-9]*: golden\.' tests.log)" = 3 ] || { cat tests.log; fail "not one test per scene"; }
# After them, one page for the run: its test is the cleanup of a fixture each requires.
grep -q "Test *#[0-9]*: golden-summary\$" tests.log || { cat tests.log; fail "golden-summary is not registered"; }
[ "$(grep -c 'Test *#' tests.log)" = 4 ] || { cat tests.log; fail "more than the scenes and the summary"; }
(cd build && ctest -N -R '^golden\.frame$') >one.log
grep -q "golden-summary" one.log || { cat one.log; fail "a test run alone does not bring the summary along"; }
[ "$(said 'golden/gone.png has no scene')" = 1 ] || { cat configure.log; fail "the orphan golden gone.png is not reported"; }
[ "$(said 'has no scene')" = 1 ] ||
  { cat configure.log; fail "a golden with a scene, an object map or one of OTHER_GOLDENS was reported"; }

# A golden's scene back: no warning. Two scenes of one name: refused.
echo "draw: []" >figures/gone.yml
cmake -S . -B build >configure.log 2>&1 || { cat configure.log; fail "the project did not configure"; }
[ "$(said 'has no scene')" = 0 ] || { cat configure.log; fail "a golden with its scene was reported"; }
echo "draw: []" >figures/gone.yaml
if cmake -S . -B build >configure.log 2>&1; then fail "two scenes named gone were accepted"; fi
[ "$(said 'two scenes in [^ ]* are named gone')" = 1 ] || { cat configure.log; fail "the clash is not explained"; }
echo "golden_function: ok"
