#!/bin/bash
# tools/gpio-vm/run.sh - run a command inside a throwaway QEMU VM (Debian
# 12's 6.1 kernel + gpio-sim, optionally spi-gpio + spidev on its lines)
# and report its result. Needs `make gpio-vm` (build/gpio-vm) once.
#
# QEMU: TCG (no KVM needed), q35, PVH boot of the uncompressed vmlinux, so
# no bootloader or disk image is involved.
#
#   run.sh [options] -c 'SHELL COMMAND'        (run in the guest's /test, busybox sh)
#   run.sh [options] TEST_BINARY [ARGS...]
# options:
#   --lines "A B C"    names of gpio-sim lines 0.. (default: TFT_DC TFT_RST TFT_BL TFT_TE
#                      SPI_SCK SPI_MOSI SPI_CS SPI_MISO)
#   --num-lines N      lines in the bank (default 8)
#   --spi              spi-gpio controller on lines 4-7 + spidev: /dev/spidev0.0
#   --add PATH         copy a file or directory into the guest's /test (repeatable);
#                      dynamic executables get their shared libraries (ldd) copied too
#   --env NAME=VALUE   export to the test command (repeatable)
#   --timeout S        give up after S seconds (default 120)
#   --machine M        qemu machine (default q35; microvm hangs ~1 boot in 3 under TCG)
#   --kvm              -enable-kvm (hangs on PVM hosts; for other hosts)
#   -v|--verbose       gpioinfo before, /sys/kernel/debug/gpio after the test
#   --keep             keep the temporary initramfs dir
# environment: GPIO_VM (default <repo>/build/gpio-vm)
# exit: 0 PASS, 1 FAIL (test failed), 2 harness error (no result line / timeout)
# The guest exports GPIO_CHIP (gpiochipN), GPIO_SIM_DEV (gpio-sim.N),
# GPIO_SIM_SYSFS (/sys/devices/platform/gpio-sim.N/gpiochipN), GPIO_BASE and,
# with --spi, SPI_DEV SPI_SCK SPI_MOSI SPI_CS SPI_MISO to the test.
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
BUILD=${GPIO_VM:-$HERE/../../build/gpio-vm}
LINES="TFT_DC TFT_RST TFT_BL TFT_TE SPI_SCK SPI_MOSI SPI_CS SPI_MISO"; NUM=8; TIMEOUT=120
ACCEL="-accel tcg"; MACHINE=q35; SPI=""; VERBOSE=""; KEEP=""; ADD=(); ENVS=(); CMD=""

while [ $# -gt 0 ]; do
	case "$1" in
	--lines) LINES=$2; shift 2 ;;
	--num-lines) NUM=$2; shift 2 ;;
	--spi) SPI=1; shift ;;
	--add) [ -e "$2" ] || { echo "run: --add $2: no such file" >&2; exit 2; }
		ADD+=("$(readlink -f "$2")"); shift 2 ;;
	--env) ENVS+=("$2"); shift 2 ;;
	--timeout) TIMEOUT=$2; shift 2 ;;
	--machine) MACHINE=$2; shift 2 ;;
	--kvm) ACCEL="-enable-kvm -cpu host"; shift ;;
	-v|--verbose) VERBOSE=1; shift ;;
	--keep) KEEP=1; shift ;;
	-c) CMD=$2; shift 2 ;;
	-h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d'; exit 0 ;;
	*) break ;;
	esac
done
[ -f "$BUILD/ok" ] || { echo "run: $BUILD is not built: run 'make gpio-vm' (after tools/install-deps.sh)" >&2; exit 2; }
KERNEL=$BUILD/vmlinux; [ -f "$KERNEL" ] || KERNEL=$BUILD/vmlinuz
command -v qemu-system-x86_64 >/dev/null || { echo "run: qemu-system-x86_64 missing: tools/install-deps.sh" >&2; exit 2; }
BUSYBOX=$(command -v busybox || true)
[ -n "$BUSYBOX" ] && { ldd "$BUSYBOX" 2>&1 || true; } | grep -q 'not a dynamic' ||
	{ echo "run: a static busybox is needed (busybox-static): tools/install-deps.sh" >&2; exit 2; }
if [ -z "$CMD" ]; then
	[ $# -ge 1 ] || { echo "usage: run.sh [options] TEST_BINARY [ARGS...] | -c CMD" >&2; exit 2; }
	BIN=$(readlink -f "$1"); shift
	ADD+=("$BIN")
	CMD="./$(basename "$BIN")"
	for a in "$@"; do CMD+=" $(printf '%q' "$a")"; done
fi

t0=$(date +%s%N)
R=$(mktemp -d /tmp/fixlight-gpio-vm.XXXXXX)
trap '[ -n "$KEEP" ] && echo "run: kept $R" || rm -rf "$R"' EXIT
mkdir -p "$R"/root/{bin,sbin,usr/bin,proc,sys,dev,tmp,test,modules,etc}
cd "$R/root"

cp "$BUSYBOX" bin/busybox
for a in $(bin/busybox --list); do [ -e bin/$a ] || ln -s busybox bin/$a; done
cp "$BUILD"/modules/*.ko modules/
cp "$HERE/guest-init.sh" init && chmod 755 init
cp "$HERE"/guest-tools/* usr/bin/ && chmod 755 usr/bin/*

# copy a file plus (if it is a dynamic ELF) its shared libraries, same paths
copy_libs() { # $1 = host path of an executable
	ldd "$1" 2>/dev/null | grep -o '/[^ ]*' | while read -r lib; do
		[ -e ".$lib" ] || { mkdir -p "$(dirname ".$lib")"; cp -L "$lib" ".$lib"; }
	done || true
}
copy_with_libs() { # $1 = source, $2 = destination inside root
	mkdir -p "$(dirname ".$2")"; cp -a "$1" ".$2"
	[ -f "$1" ] && [ -x "$1" ] && copy_libs "$1"
	return 0
}
for t in gpiodetect gpioinfo gpioget gpioset gpiomon gpiofind; do
	p=$(command -v $t) && copy_with_libs "$p" /usr/bin/$t
done
for f in "${ADD[@]}"; do
	if [ -d "$f" ]; then
		cp -a "$f" test/
		while read -r x; do copy_libs "$x"; done < <(find "$f" -type f -perm -u+x)
	else copy_with_libs "$(readlink -f "$f")" "/test/$(basename "$f")"; fi
done

{
	printf 'GPIO_SIM_LINES=%q\n' "$LINES"
	printf 'GPIO_SIM_NUM_LINES=%q\n' "$NUM"
	printf 'GPIOTEST_VERBOSE=%q\n' "$VERBOSE"
	printf 'GPIOTEST_SPI=%q\n' "$SPI"
	printf 'TEST_CMD=%q\n' "$CMD"
	for e in "${ENVS[@]}"; do printf 'export %s=%q\n' "${e%%=*}" "${e#*=}"; done
} > gpiotest.conf

find . | cpio -o -H newc --quiet > "$R/initrd.cpio"

# shellcheck disable=SC2086
timeout "$TIMEOUT" qemu-system-x86_64 $ACCEL -M "$MACHINE" -m 256 -smp 1 -nodefaults -no-reboot \
	-display none -monitor none -serial stdio \
	-kernel "$KERNEL" -initrd "$R/initrd.cpio" \
	-append "console=ttyS0 quiet loglevel=4 panic=-1 rdinit=/init $( [ "$MACHINE" = microvm ] && echo pci=off )" \
	</dev/null 2>&1 | tr -d '\r' | tee "$R/console.log" || true

t1=$(date +%s%N)
res=$(sed -n 's/^GPIOTEST-RESULT: \([A-Z-]*\) rc=\([0-9]*\).*/\1 \2/p' "$R/console.log" | tail -1)
ms=$(( (t1 - t0) / 1000000 )); printf 'run: wall %d.%03ds\n' $((ms / 1000)) $((ms % 1000))
case "$res" in
	"PASS 0") echo "run: PASS"; exit 0 ;;
	FAIL-SETUP*) echo "run: harness setup failed in guest" >&2; exit 2 ;;
	FAIL*) echo "run: FAIL (test rc=${res#* })"; exit 1 ;;
	*) echo "run: no result from guest (timeout ${TIMEOUT}s or crash)" >&2; exit 2 ;;
esac
