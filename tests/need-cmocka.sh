#!/bin/sh
# SPDX-License-Identifier: ISC
# Stands in for the unit tests when configure did not find cmocka.
echo "cmocka was not found at configure time: the unit tests cannot run (Debian: apt-get install libcmocka-dev, then re-run configure)" >&2
exit 1
