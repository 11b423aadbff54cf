#!/bin/sh
# Installs what vtkRAP needs from Debian 12's archive (as root). Safe to run
# again: packages already present are left alone and apt is not even called.
set -eu
# clang-14 and libclang-rt-14-dev: the suite's fuzz test (libFuzzer) of the
# program's input path.
packages="cmake make g++ libvtk9-dev python3-vtk9 libeigen3-dev libopencv-dev libpng-dev \
libgtest-dev xvfb xauth clang-14 libclang-rt-14-dev"
missing=""
for p in $packages; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $p"
  fi
done
if [ -n "$missing" ]; then
  echo "vtkRAP: installing$missing" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  # shellcheck disable=SC2086
  apt-get install -y -qq --no-install-recommends $missing
fi
