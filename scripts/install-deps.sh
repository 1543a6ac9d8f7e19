#!/bin/bash
# Installs the Debian 12 packages the workstation needs to build, run and test (as root).
# Idempotent: apt-get skips what is already installed.
set -euo pipefail
PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  qt6-base-dev qt6-multimedia-dev libqt6opengl6-dev qt6-charts-dev
  libvtk9-dev libinsighttoolkit5-dev libdcmtk-dev libglm-dev libhidapi-dev libusb-1.0-0-dev
  libhdf5-dev libyaml-cpp-dev libpng-dev nlohmann-json3-dev libopenjp2-7-dev zlib1g-dev libdeflate-dev liblz4-dev libbz2-dev libssl-dev hdf5-filter-plugin
  xvfb xauth libgl1-mesa-dri mesa-utils clang libclang-rt-14-dev
  python3 python3-numpy python3-pil python3-h5py
  dcm2niix dcmtk orthanc libqt6sql6-sqlite
  libzmq3-dev cppzmq-dev libmsgpack-cxx-dev python3-zmq python3-msgpack
  slurmctld slurmd slurm-client munge poppler-utils libfftw3-dev
)
if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
