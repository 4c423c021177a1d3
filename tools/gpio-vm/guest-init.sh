#!/bin/sh
# /init of the gpio-vm test initramfs (busybox). Loads gpio-sim, creates one
# simulated chip via configfs, runs the test command, prints a result line
# on the serial console and powers off.
# Reads /gpiotest.conf (written by run.sh): GPIO_SIM_LINES, GPIO_SIM_NUM_LINES,
# GPIO_SIM_LABEL, TEST_CMD, GPIOTEST_SPI.
export PATH=/bin:/sbin:/usr/bin:/usr/sbin
mount -t proc proc /proc
mount -t sysfs sysfs /sys
mount -t devtmpfs devtmpfs /dev
mount -t tmpfs tmpfs /tmp
mount -t debugfs debugfs /sys/kernel/debug 2>/dev/null
. /gpiotest.conf

result() { echo "GPIOTEST-RESULT: $1 rc=$2"; sync; poweroff -f; sleep 10; }

for m in configfs irq_sim gpio-sim; do
	insmod /modules/$m.ko || result FAIL-SETUP 98
done
mount -t configfs configfs /sys/kernel/config || result FAIL-SETUP 98

# --- gpio-sim chip: one bank, named lines --------------------------------
D=/sys/kernel/config/gpio-sim/gpiotest
mkdir $D $D/bank0
echo "${GPIO_SIM_NUM_LINES:-8}" > $D/bank0/num_lines
echo "${GPIO_SIM_LABEL:-gpio-sim-tft}" > $D/bank0/label
i=0
for n in $GPIO_SIM_LINES; do
	mkdir $D/bank0/line$i
	echo "$n" > $D/bank0/line$i/name
	i=$((i + 1))
done
echo 1 > $D/live || result FAIL-SETUP 98
export GPIO_CHIP=$(cat $D/bank0/chip_name)
export GPIO_SIM_DEV=$(cat $D/dev_name)
export GPIO_SIM_SYSFS=/sys/devices/platform/$GPIO_SIM_DEV/$GPIO_CHIP
for c in /sys/class/gpio/gpiochip*; do
	[ "$(cat $c/label)" = "${GPIO_SIM_LABEL:-gpio-sim-tft}" ] && export GPIO_BASE=$(cat $c/base)
done
echo "gpiotest: $GPIO_SIM_DEV -> /dev/$GPIO_CHIP (base $GPIO_BASE), sysfs $GPIO_SIM_SYSFS"

# optional: spi-gpio controller on gpio-sim lines + spidev -> /dev/spidev0.0
if [ -n "$GPIOTEST_SPI" ]; then
	export SPI_SCK=${SPI_SCK:-4} SPI_MOSI=${SPI_MOSI:-5} SPI_CS=${SPI_CS:-6} SPI_MISO=${SPI_MISO:-7}
	insmod /modules/spi-bitbang.ko && insmod /modules/spi-gpio.ko &&
	insmod /modules/spi_gpio_sim_board.ko chip="${GPIO_SIM_LABEL:-gpio-sim-tft}" \
		sck=$SPI_SCK mosi=$SPI_MOSI cs=$SPI_CS miso=$SPI_MISO || result FAIL-SETUP 98
	export SPI_DEV=/dev/spidev0.0
	i=0; while [ ! -e $SPI_DEV ] && [ $i -lt 50 ]; do sleep 0.1; i=$((i + 1)); done
	[ -e $SPI_DEV ] || result FAIL-SETUP 98
	echo "gpiotest: $SPI_DEV on gpio-sim lines sck=$SPI_SCK mosi=$SPI_MOSI cs=$SPI_CS miso=$SPI_MISO"
fi


[ -n "$GPIOTEST_VERBOSE" ] && gpioinfo

cd /test
sh -c "$TEST_CMD"
rc=$?
[ -n "$GPIOTEST_VERBOSE" ] && cat /sys/kernel/debug/gpio
if [ $rc -eq 0 ]; then result PASS 0; else result FAIL $rc; fi
