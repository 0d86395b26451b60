#!/usr/bin/env bash
# Installs every Debian 12 package RotorTwin needs to build, test and run.
# Does nothing when they are all present. Uses sudo when not root.
set -euo pipefail

packages=(
  # toolchain
  cmake g++ pkg-config ninja-build ccache clang clang-format libclang-rt-14-dev
  # numerics
  libeigen3-dev libspectra-dev libfftw3-dev nlohmann-json3-dev libcli11-dev
  # rig-log formats
  libmatio-dev libsndfile1-dev libhdf5-dev
  # live streams: MQTT client library and the broker the tests start on loopback
  libmosquitto-dev mosquitto
  # GUI
  qt6-base-dev qt6-charts-dev libqt6opengl6-dev libqt6svg6-dev qt6-tools-dev
  qt6-tools-dev-tools qt6-l10n-tools libvtk9-dev libgl1-mesa-dev
  # sound-card input of the Live panel
  qt6-multimedia-dev
  # headless GUI tests and screenshots
  xvfb xauth libgl1-mesa-dri poppler-utils
  # the first-paint guard: a window manager, window search and screenshots
  openbox xdotool imagemagick
  # the Debian package and its test (tests/package): dpkg-shlibdeps, checks of the menu entry,
  # file types and man pages, a look at the installed window
  dpkg-dev desktop-file-utils shared-mime-info man-db lintian x11-utils
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  sudo_cmd=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
