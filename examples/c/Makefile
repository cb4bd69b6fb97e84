# The firmware example against the header and the Rust staticlib.
#
#   cargo build --release -p rho3-ffi      # target/release/librho3_trafo.a
#   make -C examples/c                     # target/c-example/t35_demo
#   make -C examples/c run                 # runs it from the repository root
#
# The link line is the whole recipe: the header's directory, the staticlib, and the system
# libraries the Rust standard library needs (-lm -lpthread -ldl; on glibc >= 2.34 the last two
# are part of libc and harmless).
ROOT   ?= ../..
CFLAGS ?= -std=c99 -Wall -Wextra -Werror -pedantic -O2
LIB    ?= $(ROOT)/target/release/librho3_trafo.a
BUILD  ?= $(ROOT)/target/c-example
LDLIBS ?= -lm -lpthread -ldl

.PHONY: all run clean

all: $(BUILD)/t35_demo

$(BUILD)/t35_demo: t35_demo.c $(ROOT)/include/rho3_trafo.h $(LIB)
	mkdir -p $(BUILD)
	$(CC) $(CFLAGS) -I$(ROOT)/include t35_demo.c $(LIB) $(LDLIBS) -o $@

run: $(BUILD)/t35_demo
	cd $(ROOT) && $(abspath $(BUILD))/t35_demo $(MD)

clean:
	rm -f $(BUILD)/t35_demo
