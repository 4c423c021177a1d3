#!/bin/sh
# Installs the Debian packages fixlight's build, tests and tools need, only
# those missing (idempotent). Uses sudo when not root.
set -eu
PKGS="make gcc clang pkg-config libcmocka-dev libosmesa6-dev libgpiod-dev \
gcc-arm-none-eabi libnewlib-arm-none-eabi binutils-arm-none-eabi \
gcc-riscv64-unknown-elf picolibc-riscv64-unknown-elf \
qemu-system-arm qemu-system-misc gnuplot-nox netpbm valgrind"
missing=""
for p in $PKGS; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -z "$missing" ]; then
    echo "install-deps: all packages present"
    exit 0
fi
echo "install-deps: installing$missing"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends $missing
