#!/usr/bin/env bash
# Installs what orbvp needs from Debian's packages, only what is missing, and says what it does.
# Run as root (or with sudo available). Safe to run again.
set -euo pipefail
packages=(
  build-essential cmake pkgconf        # compiler, CMake >= 3.25, pkg-config for SystemC
  libsystemc-dev                        # SystemC 2.3.4 with TLM-2.0 and tlm_utils
  libopencv-dev                         # the OpenCV ORB the validation tests and the benchmark compare against
  libspng-dev                           # PNG decoding in orbvp (small and fast to load, unlike OpenCV's imgcodecs)
  libjpeg62-turbo-dev                   # JPEG decoding in orbvp
  zlib1g-dev                            # CRC32 of PNG frames, checked before the simulation
  libeigen3-dev                         # homographies in the matching tests
  libboost-test-dev                     # Boost.Test
  libyaml-cpp-dev                       # scenario and technology files
  libcli11-dev                          # command line
  nlohmann-json3-dev                    # report.json
  gnuplot-nox                           # the word-length plot
  slurm-wlm                             # orbvp sweep --backend slurm (the test starts a one-node cluster)
  munge                                 # Slurm's authentication
  verilator                             # the blocks' RTL Verilated into the platform and its tests
  yosys                                 # the blocks' RTL synthesized for Intel ALMs (target synth)
  clang                                 # the sanitizer build and the fuzz targets (.ci/sanitize)
  libclang-rt-14-dev                    # clang's ASan, UBSan and libFuzzer runtimes
  clang-format                          # the code's formatting (.clang-format), checked by .ci/format-check
  libunicorn-dev                        # Unicorn 2: the Cortex-A9 instruction-set simulator of cpu.model=iss
  gcc-arm-none-eabi                     # the ARM cross compiler of the firmware (sw/firmware; optional: built when found)
  libnewlib-arm-none-eabi               # the firmware's C library (newlib)
  libstdc++-arm-none-eabi-newlib        # the firmware's C++ library: sw/'s driver and frame task as they are
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "bootstrap: all ${#packages[@]} packages already installed"
  exit 0
fi
echo "bootstrap: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "bootstrap: done"
