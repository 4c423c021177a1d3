#!/bin/sh
# tools/gpio-vm/build.sh - build the panel test VM's kernel pieces into
# $OUT (default build/gpio-vm): run by `make gpio-vm` (mk/panel.mk), which
# caches the result. Needs tools/gpio-vm/install.sh's packages; no network.
#
# Why out of tree: Debian
# 12's kernel has CONFIG_GPIO_SIM, CONFIG_IRQ_SIM and CONFIG_SPI_GPIO off,
# so gpio-sim, irq_sim and spi-gpio are built out of tree from Debian's own
# linux-source-6.1 against the matching linux-headers, plus the small board
# module kmod-src/spi_gpio_sim_board.c (spi-gpio + spidev on gpio-sim lines).
#
# Output: vmlinux (uncompressed ELF, booted by qemu through its PVH entry,
# which skips the xz decompression that costs ~3 s under TCG) or vmlinuz,
# KVER, modules/{configfs,spi-bitbang,irq_sim,gpio-sim,spi-gpio,
# spi_gpio_sim_board}.ko, and the stamp file `ok` last.
set -eu
HERE=$(cd "$(dirname "$0")" && pwd)
OUT=${OUT:-build/gpio-vm}
CACHE=${GPIO_VM_CACHE:-/var/cache/fixlight-gpio-vm}
fail() { echo "gpio-vm build: $*" >&2; exit 1; }

[ -f "$CACHE/KVER" ] || fail "$CACHE/KVER missing: run tools/install-deps.sh (or tools/gpio-vm/install.sh) first"
KVER=$(cat "$CACHE/KVER")
SRCPKG=linux-source-${KVER%%.0-*}
IMG=$(ls "$CACHE"/linux-image-"$KVER"_*.deb 2>/dev/null | sort -V | tail -1)
[ -n "$IMG" ] || fail "no linux-image-$KVER .deb in $CACHE: run tools/install-deps.sh"
HDR=/usr/src/linux-headers-$KVER
[ -f "$HDR/Makefile" ] || fail "$HDR missing: apt-get install linux-headers-$KVER (tools/install-deps.sh)"
TARBALL=/usr/src/$SRCPKG.tar.xz
[ -f "$TARBALL" ] || fail "$TARBALL missing: apt-get install $SRCPKG (tools/install-deps.sh)"
IMGVER=$(dpkg-deb -f "$IMG" Version)
SRCVER=$(dpkg-query -W -f='${Version}' "$SRCPKG")
HDRVER=$(dpkg-query -W -f='${Version}' "linux-headers-$KVER")
[ "$IMGVER" = "$SRCVER" ] && [ "$IMGVER" = "$HDRVER" ] ||
	fail "version mismatch: linux-image $IMGVER, $SRCPKG $SRCVER, linux-headers $HDRVER (modules must match the kernel): rerun tools/install-deps.sh"
for t in qemu-system-x86_64 cpio busybox xz readelf make gcc; do
	command -v $t >/dev/null || fail "$t not found: run tools/install-deps.sh"
done

t0=$(date +%s)
rm -rf "$OUT" && mkdir -p "$OUT/modules"
T=$OUT/tmp && mkdir -p "$T"

# Kernel image and the two stock modules we need, from the .deb (not installed).
dpkg-deb --fsys-tarfile "$IMG" | tar -x -C "$T" ./boot/vmlinuz-"$KVER" \
	./lib/modules/"$KVER"/kernel/fs/configfs/configfs.ko \
	./lib/modules/"$KVER"/kernel/drivers/spi/spi-bitbang.ko
cp "$T/boot/vmlinuz-$KVER" "$OUT/vmlinuz"
cp "$T/lib/modules/$KVER/kernel/fs/configfs/configfs.ko" \
	"$T/lib/modules/$KVER/kernel/drivers/spi/spi-bitbang.ko" "$OUT/modules/"
off=$(grep -abo "$(printf '\3757zXZ')" "$OUT/vmlinuz" | head -1 | cut -d: -f1)
if [ -n "$off" ]; then
	tail -c +$((off + 1)) "$OUT/vmlinuz" | xz -dc 2>/dev/null > "$OUT/vmlinux" || true
fi
readelf -n "$OUT/vmlinux" 2>/dev/null | grep -q Xen ||
	{ echo "gpio-vm build: no PVH entry in vmlinux, run.sh will boot the bzImage (slower)"; rm -f "$OUT/vmlinux"; }

# The few source files out of Debian's source tarball.
FILES="drivers/gpio/gpio-sim.c drivers/gpio/gpiolib.h kernel/irq/irq_sim.c
	drivers/spi/spi-gpio.c drivers/spi/spi-bitbang-txrx.h"
xz -dc "$TARBALL" | tar -x -C "$T" $(for f in $FILES; do echo "$SRCPKG/$f"; done)

K=$(cd "$OUT" && pwd)/kmod
mkdir -p "$K"
for f in $FILES; do cp "$T/$SRCPKG/$f" "$K"/; done
cp "$HERE"/kmod-src/spi_gpio_sim_board.c "$K"/
# irq_sim.c is normally built in (CONFIG_IRQ_SIM); as a module it must not
# use the unexported irq_to_desc() (the example's patch, unchanged).
sed -i -e '1a #include <linux/module.h>' \
	-e 's/handle_simple_irq(irq_to_desc(irqnum));/generic_handle_irq(irqnum);/' "$K"/irq_sim.c
grep -q 'generic_handle_irq(irqnum)' "$K"/irq_sim.c || fail "irq_sim.c patch failed (source changed?)"
echo 'MODULE_LICENSE("GPL");' >> "$K"/irq_sim.c
echo 'obj-m := irq_sim.o gpio-sim.o spi-gpio.o spi_gpio_sim_board.o' > "$K"/Kbuild
# kbuild must not inherit the project's make variables (CC=clang, CFLAGS
# with sanitizers from `make sanitize`): the kernel's own compiler builds it
MAKEFLAGS= MFLAGS= make -s -C "$HDR" M="$K" modules
for m in irq_sim gpio-sim spi-gpio spi_gpio_sim_board; do
	strip --strip-debug -o "$OUT/modules/$m.ko" "$K/$m.ko"
done
rm -rf "$T" "$K"
echo "$KVER" > "$OUT/KVER"
touch "$OUT/ok"
echo "gpio-vm build: $KVER done in $(( $(date +%s) - t0 ))s -> $OUT"
