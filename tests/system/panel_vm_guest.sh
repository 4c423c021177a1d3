#!/bin/sh
# tests/system/panel_vm_guest.sh - runs INSIDE the gpio-vm guest (tools/gpio-vm/
# run.sh --spi, started by tests/system/test_panel_vm.sh) next to a copy of
# host_sim: `host_sim panel-test` on real kernel GPIO lines (gpio-sim:
# DC = line 0, reset = 1, backlight = 2) and a real /dev/spidev0.0
# (spi-gpio on lines 4..7), checked through the gpio:gpio_value trace
# (tools/gpio-vm/guest-tools/gpio-trace) and gpio-sim's sysfs wire levels.
# Prints "ok: ..." / "FAIL: ..." per check; exit 1 if any failed.
fails=0
ok() { echo "ok: $*"; }
bad() { echo "FAIL: $*"; fails=$((fails + 1)); }
HS=./host_sim
PT="$HS panel-test --spi $SPI_DEV --gpiochip $GPIO_CHIP --dc 0 --reset 1 --backlight 2"
export TFT_DC_OFFSET=0 TFT_RST_OFFSET=1 TFT_BL_OFFSET=2
W=$GPIO_SIM_SYSFS

# The 4x2 "bars" frame: white, cyan, magenta, blue on both rows, pixels
# high byte first, after the address window 0..3 x 0..1.
FRAME="C2A | D00 D00 D00 D03 | C2B | D00 D00 D00 D01 | C2C | DFF DFF D07 DFF DF8 D1F D00 D1F DFF DFF D07 DFF DF8 D1F D00 D1F |"
# Request: reset high, backlight low (DC high, not a token); the pulse
# R1 R0 R1; the init (one transfer per command and per parameter block);
# backlight on; the frame.
ST7789="R1 B0 R1 R0 R1 C01 | C11 | C3A | D55 | C36 | D00 | C21 | C13 | C29 | B1 $FRAME"
ILI9341="R1 B0 R1 R0 R1 C01 | CCF | D00 DC1 D30 | CED | D64 D03 D12 D81 | CE8 | D85 D00 D78 |\
 CCB | D39 D2C D00 D34 D02 | CF7 | D20 | CEA | D00 D00 | CC0 | D23 | CC1 | D10 | CC5 | D3E D28 |\
 CC7 | D86 | C3A | D55 | C36 | D48 | CB1 | D00 D1B | CF2 | D00 | C26 | D01 |\
 CE0 | D0F D31 D2B D0C D0E D08 D4E DF1 D37 D07 D10 D03 D0E D09 D00 |\
 CE1 | D00 D0E D14 D03 D11 D07 D31 DC1 D48 D08 D0F D0C D31 D36 D0F |\
 CB7 | D07 | CB6 | D08 D82 D27 D00 | C11 | C13 | C29 | B1 $FRAME"

traced() { # $1 panel, $2 expected tokens
	gpio-trace start
	out=$($PT --panel "$1" --width 4 --height 2 --pattern bars 2>&1); rc=$?
	gpio-trace decode > "$1.tl"
	echo "$out"
	[ $rc -eq 0 ] && ok "$1: panel-test 4x2 exit 0" || bad "$1: panel-test exit $rc: $out"
	got=$(cut -d' ' -f2 "$1.tl" | tr '\n' ' ')
	if [ "$(echo $got)" = "$(echo $2)" ]; then
		ok "$1: wire stream (DC level of every byte, init, window, 16 pixel bytes) as expected"
	else
		bad "$1: wire stream"; echo "  got:  $(echo $got)"; echo "  want: $(echo $2)"
	fi
	# Reset pulse timing from the trace timestamps (microseconds): the low
	# phase >= 10 us, >= 120 ms from the rising edge to the first byte, and
	# the backlight high only after the last init byte (DISPON).
	awk -v p="$1" '
		$2 == "R0" { low = $1 } $2 == "R1" && low { high = $1 }
		$2 ~ /^[CD]/ && !first { first = $1 } $2 == "C29" { dispon = $1 }
		$2 == "B1" { bl = $1 }
		END {
			printf "%s: reset low %d us, reset high to first byte %d us, DISPON to backlight %d us\n",
				p, high - low, first - high, bl - dispon
			if (!low || !high || high - low < 10) { print "FAIL: " p ": reset low phase < 10 us"; exit 1 }
			if (first - high < 120000) { print "FAIL: " p ": first byte < 120 ms after reset"; exit 1 }
			if (!bl || bl < dispon) { print "FAIL: " p ": backlight not after DISPON"; exit 1 }
			print "ok: " p ": reset pulse and backlight timing"
		}' "$1.tl" || fails=$((fails + 1))
}
t0=$(date +%s)
traced st7789 "$ST7789"
traced ili9341 "$ILI9341"
echo "traced runs: $(( $(date +%s) - t0 )) s"

# A 128x48 frame in bands of 24 lines (6144 bytes a flush: more than
# spidev's 4096-byte bufsiz, so the transport must split it; a whole
# 240x240 frame takes 13 s bit-banged under TCG), while sampling gpio-sim's
# sysfs wire levels: the backlight must be seen off (during the reset and
# init waits) and then on, never off again, with reset high meanwhile.
$PT --panel st7789 --pattern gradient --width 128 --height 48 --band 24 > full.out 2>&1 &
pid=$!
: > samples
while kill -0 $pid 2>/dev/null; do
	echo "$(cat $W/sim_gpio1/value) $(cat $W/sim_gpio2/value)" >> samples
done
wait $pid; rc=$?
cat full.out
[ $rc -eq 0 ] && ok "st7789 128x48 gradient frame in 6144-byte flushes: exit 0" || bad "128x48 frame exit $rc: $(cat full.out)"
# "RST BL" per sample. Before the request and after the release (at exit)
# gpio-sim shows the pull-downs: "0 0". In between, reset is high with the
# backlight off until the init is done ("1 0"; at most one "0 0" if a
# sample hits the reset pulse), then "1 1" to the end. The two lines are
# read one after the other, so one sample at the release may be mixed.
seq=$(tr '\n' , < samples)
echo "sysfs samples (RST BL): $seq"
if echo "$seq" | grep -Eq '^(0 0,)*(1 0,)*(0 0,)?(1 0,)+(1 1,)+([01] [01],)?(0 0,)*$'; then
	ok "sysfs wire levels: reset high, backlight off during init then on, both released at exit"
else
	bad "sysfs wire levels: want (0 0)* (1 0)+ (1 1)+ (0 0)*"
fi
used=$(gpioinfo "$GPIO_CHIP" | grep -c fixlight)
[ "$used" = 0 ] && ok "lines released after exit" || bad "$used lines still held by fixlight"

expect_err() { # $1 what, $2 expected message part, rest: args
	what=$1 want=$2; shift 2
	msg=$("$@" 2>&1); rc=$?
	echo "  $msg"
	if [ $rc -eq 2 ] && echo "$msg" | grep -qF "$want"; then ok "$what: exit 2, names it"
	else bad "$what: exit $rc, message '$msg', want '$want'"; fi
}
expect_err "missing chip" "GPIO chip 'gpiochip9': cannot open: missing: No such file or directory" \
	$HS panel-test --panel st7789 --spi $SPI_DEV --gpiochip gpiochip9 --dc 0 --reset 1 --backlight 2
expect_err "missing line" "GPIO line 40 (DC) on $GPIO_CHIP: missing: the chip has lines 0..7 only" \
	$HS panel-test --panel st7789 --spi $SPI_DEV --gpiochip $GPIO_CHIP --dc 40 --reset 1 --backlight 2
expect_err "missing spidev" "SPI device /dev/spidev9.9: cannot open: missing: No such file or directory" \
	$HS panel-test --panel st7789 --spi /dev/spidev9.9 --gpiochip $GPIO_CHIP --dc 0 --reset 1 --backlight 2
gpioset --mode=signal "$GPIO_CHIP" 0=1 &
gs=$!
i=0; while ! gpioinfo "$GPIO_CHIP" | grep -q '"gpioset"' && [ $i -lt 50 ]; do sleep 0.1; i=$((i + 1)); done
expect_err "DC held by gpioset" \
	"GPIO line 0 (DC) on $GPIO_CHIP: busy: held by another process or driver (consumer \"gpioset\")" $PT --panel st7789
kill $gs; wait $gs 2>/dev/null
gpioset --mode=signal "$GPIO_CHIP" 2=0 &
gs=$!
i=0; while ! gpioinfo "$GPIO_CHIP" | grep -q '"gpioset"' && [ $i -lt 50 ]; do sleep 0.1; i=$((i + 1)); done
expect_err "backlight held by gpioset" \
	"GPIO line 2 (backlight) on $GPIO_CHIP: busy: held by another process or driver (consumer \"gpioset\")" $PT --panel st7789
kill $gs; wait $gs 2>/dev/null
expect_err "DC on the SPI clock line (held by spi-gpio)" \
	"GPIO line 4 (DC) on $GPIO_CHIP: busy: held by another process or driver (consumer \"sck\")" \
	$HS panel-test --panel st7789 --spi $SPI_DEV --gpiochip $GPIO_CHIP --dc 4 --reset 1 --backlight 2
# Permission: as an unprivileged user (devtmpfs makes the nodes root 0600).
echo 'nobody:x:65534:65534:nobody:/tmp:/bin/sh' > /etc/passwd
echo 'nogroup:x:65534:' > /etc/group
chmod 755 . ./host_sim
expect_err "chip without permission" \
	"GPIO chip '$GPIO_CHIP': cannot open: permission denied: Permission denied" \
	su nobody -c "$PT --panel st7789"
chmod 666 /dev/$GPIO_CHIP
chmod 600 $SPI_DEV
expect_err "spidev without permission" \
	"SPI device $SPI_DEV: cannot open: permission denied: Permission denied (add the user to the spi group)" \
	su nobody -c "$PT --panel st7789"
chmod 600 /dev/$GPIO_CHIP
used=$(gpioinfo "$GPIO_CHIP" | grep -c fixlight)
[ "$used" = 0 ] && ok "no line left held after the failed opens" || bad "$used lines still held by fixlight"

[ $fails -eq 0 ] && echo "panel vm: all checks passed" || echo "panel vm: $fails checks failed"
[ $fails -eq 0 ]
