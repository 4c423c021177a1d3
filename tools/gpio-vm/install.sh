#!/bin/sh
# tools/gpio-vm/install.sh - fetch the Debian packages the panel VM test
# needs (Debian 12 amd64, root or sudo). Fetches packages only; the module
# build is `make gpio-vm` (tools/gpio-vm/build.sh, cached under build/).
#
# The kernel, its headers and its source must be of the same upload (the
# modules are built against them); fetching packages (here) is kept apart
# from building modules (build.sh), so a build needs no network.
#
# Installs: qemu-system-x86 cpio busybox-static gpiod libgpiod-dev xz-utils
#   gcc make libc6-dev binutils, linux-headers-$KVER and linux-source-6.1 of
#   the same upload as linux-image-$KVER (the out-of-tree gpio-sim build needs
#   the very struct layouts of the kernel it loads into).
# Downloads (not installs: installing would run initramfs/bootloader hooks on
#   this machine for nothing) linux-image-$KVER's .deb into $GPIO_VM_CACHE
#   (default /var/cache/fixlight-gpio-vm) and writes $GPIO_VM_CACHE/KVER.
# KVER: the ABI name of bookworm's current kernel (linux-image-amd64's
#   dependency, e.g. 6.1.0-58-amd64) unless set in the environment.
set -eu
CACHE=${GPIO_VM_CACHE:-/var/cache/fixlight-gpio-vm}
export DEBIAN_FRONTEND=noninteractive
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo

[ -n "$(ls /var/lib/apt/lists/*_Packages* 2>/dev/null)" ] || $SUDO apt-get update -q
KVER=${KVER:-$(apt-cache depends linux-image-amd64 | sed -n 's/.*Depends: linux-image-\(.*\)$/\1/p' | head -1)}
[ -n "$KVER" ] || { echo "gpio-vm install: cannot find linux-image-amd64's kernel in apt (apt-get update?)" >&2; exit 1; }
# Version of the upload (e.g. 6.1.194-1): headers and source must match it.
KPKGVER=$(apt-cache show "linux-image-$KVER" | sed -n 's/^Version: //p' | sort -V | tail -1)
SRCPKG=linux-source-${KVER%%.0-*}                  # linux-source-6.1
echo "gpio-vm install: kernel $KVER ($KPKGVER), $SRCPKG=$KPKGVER"

PKGS="qemu-system-x86 cpio busybox-static gpiod libgpiod-dev xz-utils gcc make libc6-dev binutils linux-headers-$KVER"
missing=""
for p in $PKGS; do
	dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
[ "$(dpkg-query -W -f='${Version}' "$SRCPKG" 2>/dev/null)" = "$KPKGVER" ] || missing="$missing $SRCPKG=$KPKGVER"
if [ -n "$missing" ]; then
	echo "gpio-vm install: installing$missing"
	$SUDO apt-get install -y -q --no-install-recommends -o DPkg::Lock::Timeout=600 $missing
fi

$SUDO mkdir -p "$CACHE"
if [ -z "$(ls "$CACHE"/linux-image-"$KVER"_"$KPKGVER"_*.deb 2>/dev/null)" ]; then
	echo "gpio-vm install: downloading linux-image-$KVER=$KPKGVER into $CACHE"
	# apt-get download writes to the current directory; _apt must be able to write it
	(cd "$CACHE" && $SUDO apt-get download -q "linux-image-$KVER=$KPKGVER")
fi
# rewritten only when it changes: `make gpio-vm` rebuilds when it does
if [ "$(cat "$CACHE/KVER" 2>/dev/null)" != "$KVER" ]; then
	echo "$KVER" | $SUDO tee "$CACHE/KVER.tmp" >/dev/null
	$SUDO mv "$CACHE/KVER.tmp" "$CACHE/KVER"
fi
echo "gpio-vm install: done ($CACHE)"
