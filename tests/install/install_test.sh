#!/usr/bin/env bash
# The installed package as an outside project sees it: `cmake --install` into a temporary
# prefix; what it holds (the public headers only, libgraspsim with its soname, the CMake package,
# the bundled data); the installed program running a bundled scenario away from the source tree;
# examples/embed configured and built against the prefix with find_package(graspsim), run on a
# bundled scenario from PREFIX/share/graspsim, its result.json the program's for the same seed.
#
#   tests/install/install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
fail() { echo "install_test: FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$prefix" >/dev/null
for f in bin/graspsim lib/cmake/graspsim/graspsimConfig.cmake lib/cmake/graspsim/graspsimConfigVersion.cmake \
         lib/cmake/graspsim/graspsimTargets.cmake include/graspsim/graspsim.h include/graspsim/version.h \
         share/graspsim/scenarios/pick_cylinder.yaml share/graspsim/models/ur5e_gripper.xml \
         share/graspsim/suites/regression.yaml share/graspsim/suites/baselines/regression.json; do
  [ -e "$prefix/$f" ] || fail "$f is not installed"
done
# The public headers and nothing internal.
headers=$(cd "$prefix/include" && find . -type f | sort | tr '\n' ' ')
[ "$headers" = "./graspsim/episode.h ./graspsim/errors.h ./graspsim/graspsim.h ./graspsim/observer.h ./graspsim/perception.h ./graspsim/plugin.h ./graspsim/registry.h ./graspsim/scenario.h ./graspsim/stage.h ./graspsim/version.h " ] ||
  fail "installed headers: $headers"
version=$(sed -n 's/^project(graspsim VERSION \([0-9]*\.[0-9]*\)\..*/\1/p' "$src/CMakeLists.txt")
soname=$(objdump -p "$prefix/lib/libgraspsim.so" | awk '/SONAME/ {print $2}')
[ "$soname" = "libgraspsim.so.$version" ] || fail "soname $soname, expected libgraspsim.so.$version"
linked=$(ldd "$prefix/bin/graspsim" | awk '/libgraspsim/ {print $3}')
[ -n "$linked" ] && [ "$(realpath "$linked")" = "$(realpath "$prefix/lib/libgraspsim.so.$version")" ] ||
  fail "the installed program does not link the installed library: $linked"

# The installed program, from a directory outside the source tree.
cd "$tmp"
scenario=$prefix/share/graspsim/scenarios/pick_cylinder.yaml
"$prefix/bin/graspsim" run "$scenario" --seed 2 --out program >/dev/null || fail "graspsim run exited $?"

# The outside project.
cmake -S "$src/examples/embed" -B embed -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" > cmake.txt 2>&1 || fail "configuring examples/embed: $(cat cmake.txt)"
cmake --build embed >/dev/null
embed/run_seeds pick_cylinder 1-2 > run_seeds.txt || fail "run_seeds exited $?: $(cat run_seeds.txt)"
grep -q "data $prefix/share/graspsim$" run_seeds.txt || fail "data directory: $(head -1 run_seeds.txt)"
grep -q "^pick_cylinder seed 1: success, lift" run_seeds.txt || fail "seed 1: $(cat run_seeds.txt)"
grep -q "^pick_cylinder seed 2: success, lift" run_seeds.txt || fail "seed 2: $(cat run_seeds.txt)"
python3 - program/result.json out/pick_cylinder/result.json <<'PY' || fail "the API's result.json differs from the program's"
import json, sys
def strip(v):  # less what depends on the wall clock
    if isinstance(v, dict):
        return {k: strip(x) for k, x in v.items() if k not in ("wall_time_s", "timings_ms", "time_ms")}
    if isinstance(v, list):
        return [strip(x) for x in v]
    return v
a, b = (strip(json.load(open(f))) for f in sys.argv[1:])
if a != b:
    print({k: (a.get(k), b.get(k)) for k in set(a) | set(b) if a.get(k) != b.get(k)}, file=sys.stderr)
    sys.exit(1)
PY
# The outside project's plugin: its generator, which wraps the built-in one, picked by a
# scenario of the user's (the bundled one with its models found in the prefix).
sed "s|\.\./models/|$prefix/share/graspsim/models/|" "$scenario" > mine.yaml
printf '\nperception:\n  grasp_generator: reach_first\n' >> mine.yaml
embed/run_seeds mine.yaml 1-2 --plugin embed/libreach_first.so > plugin.txt || fail "run_seeds --plugin exited $?: $(cat plugin.txt)"
grep -q "^plugin .*libreach_first.so: grasp generator 'reach_first'$" plugin.txt || fail "plugin: $(cat plugin.txt)"
grep -q "^pick_cylinder seed 1: success, lift" plugin.txt || fail "plugin seed 1: $(cat plugin.txt)"
grep -q "^plugin .*libreach_first.so: stage type 'wrist_shake'$" plugin.txt || fail "plugin: $(cat plugin.txt)"
# Its stage type after the lift of the bundled custom tree and its observer, run by the installed
# program: the shake is executed, the object stays held, and the observer's metrics are there.
sed "s|\.\./models/|$prefix/share/graspsim/models/|" "$prefix/share/graspsim/scenarios/custom_pick.yaml" |
  sed "s|^success:|    - {type: wrist_shake, name: shake, angle: 0.5, times: 2}\n\nsuccess:|" > shake.yaml
printf '\nobservers: [tcp_speed]\n' >> shake.yaml
"$prefix/bin/graspsim" run shake.yaml --seed 1 --plugin embed/libreach_first.so --out shake >/dev/null ||
  fail "graspsim run shake.yaml exited $?"
python3 - shake/result.json <<'PY' || fail "the shake stage: $(cat shake/result.json)"
import json, sys
r = json.load(open(sys.argv[1]))
shake = [s for s in r["stages"] if s["name"] == "shake"]
speed = r.get("plugins", {}).get("tcp_speed", {})
sys.exit(0 if r["outcome"] == "success" and shake and shake[0]["ok"] and shake[0]["end_s"] > shake[0]["start_s"]
         and 0 < speed.get("top_speed_mps", 0) < 3 else 1)
PY
# The installed program loads it too; without it the scenario's name is exit 2 at its line.
"$prefix/bin/graspsim" run mine.yaml --seed 2 --plugin embed/libreach_first.so --out plugin_run >/dev/null ||
  fail "graspsim run --plugin exited $?"
set +e
"$prefix/bin/graspsim" run mine.yaml --seed 2 2> unregistered.txt
code=$?
set -e
[ "$code" = 2 ] || fail "an unregistered generator exited $code"
grep -q "mine.yaml:[0-9]*:[0-9]*: error: 'perception.grasp_generator': no grasp generator is registered as 'reach_first'" \
  unregistered.txt || fail "message: $(cat unregistered.txt)"

# Bad input: an unknown bundled scenario is exit 2, naming what is bundled.
set +e
embed/run_seeds no_such_scenario 1 2> bad.txt
code=$?
set -e
[ "$code" = 2 ] || fail "an unknown scenario exited $code"
grep -q "no bundled scenario 'no_such_scenario'; bundled are: .*pick_cylinder" bad.txt || fail "message: $(cat bad.txt)"
echo "install_test: ok ($prefix)"
