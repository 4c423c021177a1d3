#!/bin/sh
# Installs the Debian packages fixlight's build, tests and tools need, only
# those missing (idempotent). Uses sudo when not root.
set -eu
PKGS="make gcc clang libclang-rt-14-dev pkg-config libcmocka-dev libosmesa6-dev libgpiod-dev \
gcc-arm-none-eabi libnewlib-arm-none-eabi binutils-arm-none-eabi \
gcc-riscv64-unknown-elf picolibc-riscv64-unknown-elf \
qemu-system-arm qemu-system-misc gnuplot-nox netpbm doxygen valgrind \
qemu-system-x86 cpio busybox-static gpiod xz-utils"
missing=""
for p in $PKGS; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
if [ -z "$missing" ]; then
    echo "install-deps: all packages present"
else
    echo "install-deps: installing$missing"
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends $missing
fi
# The panel VM test (mk/panel.mk, docs/panel.md): linux-headers-KVER and
# linux-source-6.1 of the same upload as linux-image-KVER (downloaded, not
# installed, into /var/cache/fixlight-gpio-vm). Idempotent.
sh "$(dirname "$0")/gpio-vm/install.sh"
