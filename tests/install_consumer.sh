#!/usr/bin/env bash
# Installs skelhex into a fresh prefix and uses it from outside the tree: the consumer project
# (tests/consumer, whose source is the README's library example) is configured with
# find_package(skelhex CONFIG REQUIRED), built and run on the shipped example, and must fail
# cleanly without its input; the installed command line and Python module (when built) run;
# add_subdirectory(skelhex) must bring the library alone.
# Usage: install_consumer.sh CMAKE GENERATOR CXX BUILD_TYPE sanitize|plain SOURCE BUILD WORK [PYTHON PYTHON_DIR]
set -euo pipefail
cmake=$1 generator=$2 cxx=$3 build_type=$4 mode=$5 source=$6 build=$7 work=$8
python=${9:-} python_dir=${10:-}
fail() { echo "FAIL: $*" >&2; exit 1; }

rm -rf "$work"
mkdir -p "$work/run" "$work/empty"
prefix=$work/prefix
"$cmake" --install "$build" --prefix "$prefix" >/dev/null

for f in lib/cmake/skelhex/skelhexConfig.cmake include/skelhex/pipeline.h include/skelhex/core/error.h bin/skelhex; do
  [ -e "$prefix/$f" ] || fail "cmake --install did not install $f"
done
! grep -rqs -e "$source" -e "$build" "$prefix/lib/cmake/skelhex" || fail "the installed package refers to the source or build tree"

flags=()
if [ "$mode" = sanitize ]; then
  flags=(-DCMAKE_CXX_FLAGS=-fsanitize=address,undefined -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined)
fi
"$cmake" -S "$source/tests/consumer" -B "$work/build" -G "$generator" -DCMAKE_CXX_COMPILER="$cxx" \
  -DCMAKE_BUILD_TYPE="$build_type" -DCMAKE_PREFIX_PATH="$prefix" "${flags[@]}" >"$work/configure.log" ||
  { cat "$work/configure.log"; fail "find_package(skelhex CONFIG REQUIRED) failed"; }
"$cmake" --build "$work/build" >"$work/build.log" || { cat "$work/build.log"; fail "the README example does not build"; }

cp "$source/examples/bent_tube.obj" "$work/run/shape.obj"
cp "$source/examples/bent_tube.skel" "$work/run/shape.skel"
out=$(cd "$work/run" && "$work/build/consumer") || fail "the README example failed on the shipped example"
echo "$out"
[[ $out =~ ^[0-9]+\ hexes,\ min\ SJ\ 0\.[0-9]+$ ]] || fail "unexpected output: $out"
[ -s "$work/run/shape.vtu" ] || fail "no shape.vtu written"
"$prefix/bin/skelhex" -q quality "$work/run/shape.vtu" --min-sj 0.5 >/dev/null || fail "the installed command line cannot read the mesh"

set +e
error=$(cd "$work/empty" && "$work/build/consumer" 2>&1 >/dev/null)
code=$?
set -e
[ $code -eq 2 ] || fail "without input the example should exit 2, got $code"
[[ $error == *shape.obj* && $(wc -l <<<"$error") -eq 1 ]] || fail "expected one line naming shape.obj: $error"

if [ -n "$python" ]; then
  PYTHONPATH="$prefix/$python_dir" "$python" -c "
import skelhex, sys
assert skelhex.__file__.startswith('$prefix/'), skelhex.__file__
print('installed module', skelhex.__version__, skelhex.quality('$work/run/shape.vtu')['min_sj'])" ||
    fail "the installed Python module does not load from $prefix/$python_dir"
fi

"$cmake" -S "$source/tests/consumer" -B "$work/subdirectory" -G "$generator" -DCMAKE_CXX_COMPILER="$cxx" \
  -DSKELHEX_SOURCE_DIR="$source" >"$work/subdirectory.log" ||
  { cat "$work/subdirectory.log"; fail "add_subdirectory(skelhex) failed"; }
echo "installed, found, built and run"
