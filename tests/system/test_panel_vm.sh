#!/bin/sh
# tests/system/test_panel_vm.sh - the panel backend on real kernel lines: boots
# Debian's 6.1 kernel under QEMU with gpio-sim and spi-gpio + spidev on its
# lines (tools/gpio-vm/, built by `make gpio-vm`) and runs
# tests/system/panel_vm_guest.sh there against a snapshot of build/host_sim.
# About 15-20 s (TCG). Fails, never skips, when the VM cannot run, saying
# why.
set -u
cd "$(dirname "$0")/../.."
BUILD=${BUILD:-build}
VM=${GPIO_VM:-$BUILD/gpio-vm}
fail() { echo "test_panel_vm: FAIL: $*"; exit 1; }

[ -f "$VM/ok" ] || fail "$VM not built: run tools/install-deps.sh, then make gpio-vm"
[ -x "$BUILD/host_sim" ] || fail "$BUILD/host_sim missing: run make"
T=$(mktemp -d /tmp/fixlight-panel-vm.XXXXXX) || fail "mktemp"
trap 'rm -rf "$T"' EXIT
# a snapshot: a concurrent rebuild must not change the binary under ldd/cpio
cp "$BUILD/host_sim" "$T/host_sim" || fail "cannot copy $BUILD/host_sim"
ldd "$T/host_sim" >/dev/null 2>&1 || fail "ldd $BUILD/host_sim failed (libraries for the guest)"
ldd "$T/host_sim" | grep -q 'not found' && fail "host_sim has unresolved libraries: $(ldd "$T/host_sim" | grep 'not found')"
grep -q panel-test "$T/host_sim" || fail "$BUILD/host_sim has no panel-test mode"

t0=$(date +%s%N)
GPIO_VM=$(cd "$VM" && pwd) bash tools/gpio-vm/run.sh --spi --timeout 300 --add "$T/host_sim" \
	--add tests/system/panel_vm_guest.sh -c 'sh ./panel_vm_guest.sh' > "$T/log" 2>&1
rc=$?
t1=$(date +%s%N)
grep -E '^(ok|FAIL|  |panel|st7789|ili9341|sysfs|traced|run:)' "$T/log"
ms=$(( (t1 - t0) / 1000000 ))
echo "test_panel_vm: VM test took $((ms / 1000)).$(printf %03d $((ms % 1000))) s"
case $rc in
0) exit 0 ;;
1) fail "checks failed in the VM (above)" ;;
*) echo "--- console:"; tail -40 "$T/log"; fail "the VM harness failed (exit $rc): see the console above" ;;
esac
