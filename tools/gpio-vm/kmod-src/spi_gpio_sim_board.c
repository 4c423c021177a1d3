// SPDX-License-Identifier: GPL-2.0
/*
 * "Board file" for the test VM: puts a bit-banged SPI controller (spi-gpio)
 * on lines of the gpio-sim chip and a spidev device on it, so that a test
 * can open /dev/spidevB.0 and the bits appear on simulated GPIO lines
 * (readable with the gpio:gpio_value trace event).
 *
 * insmod spi_gpio_sim_board.ko chip=gpio-sim-tft sck=4 mosi=5 cs=6 miso=7
 *
 * Taken unchanged from the gpio-sim test VM recipe tools/gpio-vm/ is
 * built on (GPL-2.0, as the kernel modules it loads beside).
 */
#include <linux/module.h>
#include <linux/platform_device.h>
#include <linux/gpio/machine.h>
#include <linux/spi/spi.h>
#include <linux/spi/spi_gpio.h>
#include <linux/slab.h>

static char *chip = "gpio-sim-tft";	/* gpio_chip label */
static int sck = 4, mosi = 5, cs = 6, miso = 7, bus = 0;
static int max_hz = 10000000;
module_param(chip, charp, 0444);
module_param(sck, int, 0444);
module_param(mosi, int, 0444);
module_param(cs, int, 0444);
module_param(miso, int, 0444);	/* -1: no MISO */
module_param(bus, int, 0444);
module_param(max_hz, int, 0444);

static struct gpiod_lookup_table *lut;
static struct platform_device *pdev;
static struct spi_device *spi;

static int match_any(struct device *dev, void *data) { return 1; }

static int __init board_init(void)
{
	struct spi_gpio_platform_data pdata = { .num_chipselect = 1 };
	struct spi_controller *ctlr;
	struct device *cdev;
	int n = 0, ret;

	lut = kzalloc(struct_size(lut, table, 5), GFP_KERNEL);
	if (!lut)
		return -ENOMEM;
	lut->dev_id = kasprintf(GFP_KERNEL, "spi_gpio.%d", bus);
	lut->table[n++] = (struct gpiod_lookup)GPIO_LOOKUP(chip, sck, "sck", GPIO_ACTIVE_HIGH);
	lut->table[n++] = (struct gpiod_lookup)GPIO_LOOKUP(chip, mosi, "mosi", GPIO_ACTIVE_HIGH);
	if (miso >= 0)
		lut->table[n++] = (struct gpiod_lookup)GPIO_LOOKUP(chip, miso, "miso", GPIO_ACTIVE_HIGH);
	/* spi-gpio drives CS itself; the SPI core handles active-low */
	lut->table[n++] = (struct gpiod_lookup)GPIO_LOOKUP_IDX(chip, cs, "cs", 0, GPIO_ACTIVE_HIGH);
	gpiod_add_lookup_table(lut);

	/* spi-gpio.ko must be loaded already: probe runs synchronously here */
	pdev = platform_device_register_data(NULL, "spi_gpio", bus, &pdata, sizeof(pdata));
	if (IS_ERR(pdev)) {
		ret = PTR_ERR(pdev);
		goto err_lut;
	}
	cdev = device_find_child(&pdev->dev, NULL, match_any);
	if (!cdev) {
		pr_err("spi_gpio_sim_board: spi_gpio.%d did not probe (gpio lines?)\n", bus);
		ret = -ENODEV;
		goto err_pdev;
	}
	ctlr = container_of(cdev, struct spi_controller, dev);

	spi = spi_alloc_device(ctlr);
	put_device(cdev);
	if (!spi) {
		ret = -ENOMEM;
		goto err_pdev;
	}
	spi->chip_select = 0;
	spi->max_speed_hz = max_hz;
	spi->mode = SPI_MODE_0;
	strscpy(spi->modalias, "spidev", sizeof(spi->modalias));
	spi->driver_override = kstrdup("spidev", GFP_KERNEL);
	ret = spi_add_device(spi);
	if (ret) {
		spi_dev_put(spi);
		goto err_pdev;
	}
	pr_info("spi_gpio_sim_board: %s on %s sck=%d mosi=%d miso=%d cs=%d\n",
		dev_name(&spi->dev), chip, sck, mosi, miso, cs);
	return 0;

err_pdev:
	platform_device_unregister(pdev);
err_lut:
	gpiod_remove_lookup_table(lut);
	kfree(lut->dev_id);
	kfree(lut);
	return ret;
}

static void __exit board_exit(void)
{
	spi_unregister_device(spi);
	platform_device_unregister(pdev);
	gpiod_remove_lookup_table(lut);
	kfree(lut->dev_id);
	kfree(lut);
}

module_init(board_init);
module_exit(board_exit);
MODULE_LICENSE("GPL");
MODULE_DESCRIPTION("spi-gpio + spidev on gpio-sim lines (test VM board file)");
