#!/bin/sh
# make test runs the no-float proof of tools/check_nofloat.sh, with its
# self-test (float code must be reported).
set -e
sh tools/check_nofloat.sh
sh tools/check_nofloat.sh --selftest
