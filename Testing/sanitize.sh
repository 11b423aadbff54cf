#!/bin/sh
# The whole test suite built with AddressSanitizer and UndefinedBehaviorSanitizer
# (gcc, -fsanitize=address,undefined) in its own build folder, build-asan/, so
# that it never mixes with build/. Any memory error, undefined behaviour or
# leak in our code fails the test that ran into it; Testing/lsan.supp holds
# the only leaks allowed: VTK's, Mesa's, libpng's and Python's own. Too slow
# for every CI run (see README), so a separate command. Extra arguments go to
# ctest (e.g. -R TestRAPMapper). Safe to run again.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build="$here/build-asan"
sh "$here/Module/deps.sh"
# The ParaView plugin stays out: pvpython and pvbatch are not instrumented.
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBUILD_TESTING=ON \
  -DRAP_SANITIZE=ON -DRAP_PARAVIEW_PLUGIN=OFF
cmake --build "$build" -j2
# detect_leaks at exit; halt at the first report; the reports name the frames.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
export LSAN_OPTIONS="suppressions=$here/Testing/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
cd "$build"
xvfb-run -a -s "-screen 0 1920x1080x24" ctest --output-on-failure "$@"
