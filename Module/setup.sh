#!/bin/sh
# Command 1 of the README: install the dependencies, build and install vtkRAP
# (to /usr/local: the rap-illusion program, the libraries, the CMake package
# and the vtkrap Python package), then render the built-in model to
# illusion.png in the current folder. Safe to run again.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
sh "$here/Module/deps.sh"
cmake -S "$here" -B "$here/build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$here/build" -j2
cmake --install "$here/build"
ldconfig
# Rendering needs an X display: use the one we have, or a virtual one.
if [ -n "${DISPLAY:-}" ]; then
  rap-illusion -o illusion.png
else
  xvfb-run -a -s "-screen 0 1920x1080x24" rap-illusion -o illusion.png
fi
