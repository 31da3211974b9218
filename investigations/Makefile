# SPDX-License-Identifier: GPL-3.0-or-later
# The investigation programs of FINDINGS.md, built against this worktree's
# library build (../build, made by the README's cmake commands). Not part of
# the test suite. `make` builds them all; `make BUILD=../other-build` picks
# another build directory.
BUILD ?= ../build
CC ?= cc
CFLAGS ?= -O2 -std=c99 -Wall -Wextra -Werror
CPPFLAGS += -I../include -I$(BUILD)/include
LDFLAGS += -L$(BUILD) -Wl,-rpath,$(abspath $(BUILD))
LDLIBS += -lgranulargas -lm

PROGRAMS = inv_policy inv_tg inv_relax inv_structure inv_tracers inv_correl

all: $(PROGRAMS)

%: %.c inv_common.h $(BUILD)/libgranulargas.so
	$(CC) $(CPPFLAGS) $(CFLAGS) $< -o $@ $(LDFLAGS) $(LDLIBS)

clean:
	rm -f $(PROGRAMS)

.PHONY: all clean
