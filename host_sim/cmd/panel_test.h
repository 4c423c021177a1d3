/*
 * panel_test.h - `host_sim panel-test`: open a real SPI panel (panel.h) and
 * draw a test pattern through panel_flush, band by band.
 */
#ifndef HOST_SIM_PANEL_TEST_H
#define HOST_SIM_PANEL_TEST_H

int panel_test_main(const char *prog, int argc, char **argv);

#endif
