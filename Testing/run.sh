#!/bin/sh
# Command 2 of the README (and what CI runs): install the dependencies, build
# vtkRAP with its tests, and run the whole suite under a virtual X display
# (Xvfb), which the rendering tests need. Safe to run again.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
sh "$here/Module/deps.sh"
cmake -S "$here" -B "$here/build" -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=ON
cmake --build "$here/build" -j2
cd "$here/build"
xvfb-run -a -s "-screen 0 1920x1080x24" ctest --output-on-failure "$@"
