#!/usr/bin/env bash
# Installs the Debian packages FisheyeLens needs to build, run and test: on Debian 12 bookworm
# (ParaView 5.11, Qt 5) or Debian 13 trixie (ParaView 5.13, Qt 6), from /etc/os-release.
# Idempotent: when every package is already installed it only checks and returns (seconds).
# Never installs python3-vtk9 or libvtk9-dev: they conflict with python3-paraview and break pvpython.
set -euo pipefail

# paraview-dev's own dependencies are incomplete: find_package(ParaView) also needs the -dev
# packages of what its CMake files look for (<ParaView_DIR>/*-vtk-module-find-packages.cmake).
packages=(
  paraview paraview-dev python3-paraview
  libutfcpp-dev
  libhdf5-dev libnetcdf-dev libopenmpi-dev libxml2-dev liblzma-dev liblz4-dev libjpeg-dev
  libtiff-dev libpng-dev zlib1g-dev libtheora-dev libglew-dev libgl2ps-dev
  libfreetype-dev libeigen3-dev
  libexpat1-dev libboost-dev libdouble-conversion-dev libx11-dev libgl-dev libxt-dev
  python3-dev python3-mpi4py python3-numpy
  xvfb xauth xdotool
  cmake g++ make
)

codename="$(. /etc/os-release 2>/dev/null && echo "${VERSION_CODENAME:-}")"
case "$codename" in
  bookworm)
    # ParaView 5.11 with Qt 5 (its CMake files also look for GDAL and FFMPEG); PyQt5 lets the
    # GUI tests read the panel (the same libQt5 as ParaView).
    packages+=(
      qtbase5-dev libqt5svg5-dev qttools5-dev libqt5x11extras5-dev qtxmlpatterns5-dev-tools
      libqt5opengl5-dev
      libgdal-dev libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
      python3-pyqt5
    )
    ;;
  trixie)
    # ParaView 5.13 with Qt 6: Qt6 Core, Gui, Widgets, Network, OpenGL, OpenGLWidgets (base),
    # Svg, Help (tools), Core5Compat; and Gmsh. PyQt6 for the GUI tests (the same libQt6).
    # qt6-svg-plugins: ParaView 5.13's icons are SVG and Qt 6 reads them only with this plugin
    # package, which trixie's paraview does not depend on (it depends on libqt6svg6 alone): without
    # it every toolbar shows text instead of icons ("QPixmap::scaled: Pixmap is a null pixmap").
    packages+=(qt6-base-dev qt6-svg-dev qt6-tools-dev qt6-5compat-dev libgmsh-dev python3-pyqt6
      qt6-svg-plugins)
    ;;
  *)
    echo "setup-deps: Debian release '${codename:-unknown}' is not one this script knows" \
      "(bookworm, trixie); install ParaView's development files by hand (README.md," \
      "\"Supported versions\")" >&2
    exit 1
    ;;
esac

# ParaView's client-server connections need this machine's hostname to resolve: pvserver announces
# "Accepting connection(s): <hostname>:<port>" and smTestDriver's pvcs.* tests connect there
# (pvserver's --hostname does not change that line). A fresh container's /etc/hosts often lacks
# the name; add it for the loopback address then.
host="$(hostname 2>/dev/null || true)"
if [ -n "$host" ] && ! getent hosts "$host" >/dev/null 2>&1; then
  if [ "$(id -u)" -eq 0 ] && [ -w /etc/hosts ]; then
    echo "127.0.1.1 $host" >>/etc/hosts
    echo "setup-deps: added '$host' to /etc/hosts (ParaView's client-server tests connect to it)"
  else
    echo "setup-deps: warning: the hostname '$host' does not resolve; add it to /etc/hosts," \
      "else the pvcs.* tests cannot connect" >&2
  fi
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "setup-deps: missing packages: ${missing[*]}" >&2
  echo "setup-deps: run as root (or install them with sudo apt-get install)" >&2
  exit 1
fi

echo "setup-deps: installing ${#missing[@]} Debian packages for $codename (a few minutes the first time)"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -q --no-install-recommends "${missing[@]}" >/tmp/fisheyelens-apt.log 2>&1 || {
  tail -40 /tmp/fisheyelens-apt.log >&2
  exit 1
}
# Guard against the package that silently removes pvpython.
if ! command -v pvpython >/dev/null 2>&1; then
  echo "setup-deps: pvpython is missing after install (python3-vtk9 conflict?)" >&2
  exit 1
fi
echo "setup-deps: done"
