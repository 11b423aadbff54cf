#!/bin/sh
# Installs what vtkRAP needs from Debian 12's archive (as root). Safe to run
# again: packages already present are left alone and apt is not even called.
set -eu
# clang-14 and libclang-rt-14-dev: the suite's fuzz test (libFuzzer) of the
# program's input path.
# paraview, paraview-dev, openmpi-bin: the ParaView plugin (Plugin/) and its
# pvpython / pvbatch tests (mpiexec). python3-numpy: those tests decode
# screenshots with it. xdotool: the suite's test of rap-illusion --interactive
# (mouse and key events through the X server).
packages="cmake make g++ libvtk9-dev python3-vtk9 libeigen3-dev libopencv-dev libpng-dev \
libgtest-dev xvfb xauth xdotool clang-14 libclang-rt-14-dev \
paraview paraview-dev openmpi-bin python3-numpy"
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

# pvpython, pvbatch's Python modules and ParaView's wrap hierarchy files are
# in python3-paraview, which Debian 12 declares in conflict with python3-vtk9
# (both own /usr/lib/python3/dist-packages/vtkmodules): installing it removes
# python3-vtk9 and libvtk9-dev. It is unpacked into a prefix of its own
# instead, where pvpython finds its own modules next to itself (pvbatch gets
# them through PYTHONPATH, see Testing/ParaView/). Plugin/SubBuild.cmake
# knows this prefix.
pvpython_prefix=/opt/vtkrap-pvpython
pvpython_version=$(dpkg-query -W -f='${Version}' paraview)
if [ "$(cat "$pvpython_prefix/.version" 2>/dev/null)" != "$pvpython_version" ]; then
  echo "vtkRAP: unpacking python3-paraview $pvpython_version into $pvpython_prefix" >&2
  work=$(mktemp -d)
  chown _apt "$work" 2>/dev/null || true  # apt downloads as _apt
  (cd "$work" && apt-get download "python3-paraview=$pvpython_version" >/dev/null)
  rm -rf "$pvpython_prefix"
  mkdir -p "$pvpython_prefix"
  dpkg-deb -x "$work"/python3-paraview_*.deb "$pvpython_prefix"
  echo "$pvpython_version" > "$pvpython_prefix/.version"
  rm -rf "$work"
fi
